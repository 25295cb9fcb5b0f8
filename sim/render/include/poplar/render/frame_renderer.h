#pragma once
/// \file
/// Draws one instant of a garden rollout from plain snapshots: the grid, flowers (one shape and colour per kind,
/// with a legend), obstacles (hedges), chargers, the birds' regions, the birds, the bee with a fading trail (glowing
/// while it charges, crossed out when its step failed), rain, the hiding marker, and a HUD (step, battery, weather,
/// action, automaton state, outcome class). No physics-engine or imaging-library types.

#include <span>
#include <string>
#include <vector>

#include "poplar/draw/image.h"
#include "poplar/garden/scenario.h"
#include "poplar/garden/snapshot.h"
#include "poplar/garden/vec2.h"
#include "poplar/render/style.h"

namespace poplar::render {

struct RenderOptions {
    int width = 1280;  ///< frame size in pixels (at least 320 x 180)
    int height = 720;
    std::vector<std::string> classNames;  ///< the automaton's classes in order: class i is coloured classColour(i)
    std::string title;                    ///< HUD heading ("" = the scenario's name)
    std::string subtitle;                 ///< e.g. the policy and the rollout's seed and index
    Style style;
};

/// Where the parts of a frame lie. The garden's cells tile `grid` exactly: cell (cx, cy) spans columns
/// [grid.x + cx * cellPixels, grid.x + (cx + 1) * cellPixels) and, north up, rows counted from the grid's bottom.
struct FrameLayout {
    draw::PixelRect grid;
    draw::PixelRect panel;  ///< the HUD and legend
    int cellPixels = 0;
    double unit = 1;  ///< scale of text and strokes: 1 at 1280 x 720
};

/// What the last frame of a rollout reports.
struct OutcomeCard {
    std::string className;             ///< the outcome class reached
    double predicted = -1;             ///< the policy's predicted probability of that class (< 0: unknown)
    int steps = 0;                     ///< decision steps taken
    std::vector<std::string> details;  ///< further lines (seed, rollout index, policy)
};

class FrameRenderer {
  public:
    /// Throws InputError when the frame is smaller than 320 x 180 or the scenario's grid is empty.
    FrameRenderer(const sim::Scenario& scenario, RenderOptions options);

    const FrameLayout& layout() const { return layout_; }
    const RenderOptions& options() const { return options_; }
    const sim::Scenario& scenario() const { return scenario_; }
    /// Pixel coordinates (column, row; fractional) of a point in metres; the y axis points north.
    sim::Vec2 toPixel(sim::Vec2 metres) const;

    /// The frame of history.back(); earlier snapshots (oldest first) give the bee's trail and the bird's heading.
    /// history must not be empty.
    draw::Image draw(std::span<const sim::Snapshot> history) const;
    /// The last frame with the rollout's summary laid over the garden: outcome class and predicted probability.
    draw::Image drawSummary(std::span<const sim::Snapshot> history, const OutcomeCard& summary) const;

  private:
    sim::Scenario scenario_;
    RenderOptions options_;
    FrameLayout layout_;
};

}  // namespace poplar::render
