#pragma once
/// \file
/// The colours and shapes of a rendered garden frame. Defaults are chosen for print and projectors; tests read
/// them to probe pixels.

#include <cstddef>
#include <vector>

#include "poplar/draw/image.h"

namespace poplar::render {

/// The outline of a flower kind's mark; kind i gets shape i modulo the number of shapes.
enum class FlowerShape { Blossom, Star, Diamond, Triangle, Square, Hexagon };

struct Style {
    draw::Rgb paper{250, 248, 243};     ///< frame and HUD background
    draw::Rgb cellEven{170, 207, 132};  ///< grass of cell (x, y) with x + y even
    draw::Rgb cellOdd{156, 196, 118};   ///< grass of the other cells
    draw::Rgb gridLine{112, 150, 86};
    draw::Rgb birdRegion{178, 64, 52};  ///< hatching and outline of the bird's region
    double birdRegionAlpha = 0.10;      ///< tint of the region's cells
    draw::Rgb hedge{66, 112, 58};       ///< obstacle cells, drawn as a hedge
    draw::Rgb charger{236, 178, 20};    ///< charging pads and the glow round a charging bee
    draw::Rgb failure{204, 36, 36};     ///< the cross over a bee whose step failed, and the HUD's note
    draw::Rgb bee{250, 190, 30};        ///< bee body (its centre pixel has exactly this colour)
    draw::Rgb beeStripe{44, 36, 32};
    draw::Rgb wing{214, 232, 248};
    draw::Rgb bird{62, 72, 92};
    draw::Rgb beak{236, 140, 40};
    draw::Rgb trail{232, 120, 20};  ///< the bee's fading trail
    double trailSeconds = 4.0;      ///< trail length in simulated seconds
    draw::Rgb rain{72, 96, 140};    ///< tint over the garden while it rains
    double rainAlpha = 0.32;
    draw::Rgb raindrop{226, 236, 250};
    draw::Rgb hiding{0, 170, 200};  ///< ring marking the bee hiding under the bird
    draw::Rgb text{40, 40, 46};
    draw::Rgb mutedText{118, 118, 128};
    draw::Rgb batteryFull{70, 160, 80};
    draw::Rgb batteryLow{210, 70, 50};
    /// Flower kind i has flowerColours[i % size]; a kind's mark is filled with exactly this colour.
    std::vector<draw::Rgb> flowerColours{{214, 39, 70},  {142, 68, 173}, {250, 250, 250},
                                         {31, 119, 180}, {255, 127, 14}, {227, 119, 194}};
    /// Outcome class i (in the automaton's class order) has classColours[i % size].
    std::vector<draw::Rgb> classColours{{44, 160, 44},   {31, 119, 180},  {255, 127, 14},
                                        {127, 127, 127}, {148, 103, 189}, {140, 86, 75}};

    draw::Rgb flowerColour(std::size_t kind) const { return flowerColours[kind % flowerColours.size()]; }
    draw::Rgb classColour(std::size_t cls) const { return classColours[cls % classColours.size()]; }
    static FlowerShape flowerShape(std::size_t kind) { return static_cast<FlowerShape>(kind % 6); }
};

}  // namespace poplar::render
