// Pixel probes on rendered garden frames built from hand-made snapshots.

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/garden/scenario.h"
#include "poplar/render/frame_renderer.h"
#include "render_fixtures.h"

using namespace poplar;
using poplar::draw::Image;
using poplar::draw::Rgb;
using poplar::test::cellCentrePixel;
using poplar::test::gardenScenario;
using poplar::test::snapshotAt;

namespace {

render::RenderOptions gardenOptions() {
    render::RenderOptions o;
    o.classNames = {"p1", "p2", "p3", "p4"};
    o.subtitle = "hand-made snapshots";
    return o;
}

/// Mean of (blue - green) over the interior of a cell (a border of a quarter cell left out).
double blueExcess(const Image& image, const render::FrameLayout& layout, int heightCells, sim::Cell c) {
    const int n = layout.cellPixels;
    const int x0 = layout.grid.x + c.x * n + n / 4, y0 = layout.grid.y + (heightCells - 1 - c.y) * n + n / 4;
    double sum = 0;
    int count = 0;
    for (int y = y0; y < y0 + n / 2; ++y)
        for (int x = x0; x < x0 + n / 2; ++x) {
            const Rgb p = image.at(x, y);
            sum += static_cast<double>(p.b) - p.g;
            ++count;
        }
    return sum / count;
}

int countColour(const Image& image, Rgb colour) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += image.at(x, y) == colour;
    return n;
}

/// Pixels of a cell that have exactly `colour`, as a mask over the cell's pixels.
std::vector<bool> cellMask(const Image& image, const render::FrameLayout& layout, int heightCells, sim::Cell c,
                           Rgb colour) {
    const int n = layout.cellPixels;
    const int x0 = layout.grid.x + c.x * n, y0 = layout.grid.y + (heightCells - 1 - c.y) * n;
    std::vector<bool> mask;
    for (int y = y0; y < y0 + n; ++y)
        for (int x = x0; x < x0 + n; ++x) mask.push_back(image.at(x, y) == colour);
    return mask;
}

double overlap(const std::vector<bool>& a, const std::vector<bool>& b) {
    int both = 0, either = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    return either == 0 ? 1.0 : static_cast<double>(both) / either;
}

/// Mean colour over the interior of a cell (a border of a quarter cell left out).
std::array<double, 3> meanColour(const Image& image, const render::FrameLayout& layout, int heightCells, sim::Cell c) {
    const int n = layout.cellPixels;
    const int x0 = layout.grid.x + c.x * n + n / 4, y0 = layout.grid.y + (heightCells - 1 - c.y) * n + n / 4;
    std::array<double, 3> sum{};
    for (int y = y0; y < y0 + n / 2; ++y)
        for (int x = x0; x < x0 + n / 2; ++x) {
            const Rgb p = image.at(x, y);
            sum[0] += p.r, sum[1] += p.g, sum[2] += p.b;
        }
    for (double& v : sum) v /= (n / 2) * (n / 2);
    return sum;
}

}  // namespace

TEST_CASE("each flower kind is drawn in its own colour at its cells' centres", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const sim::Snapshot snap = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, 0);
    const Image frame = renderer.draw({&snap, 1});
    REQUIRE(frame.width == 1280);
    REQUIRE(frame.height == 720);
    const render::Style& style = renderer.options().style;

    REQUIRE(scenario.flowers.size() == 3);
    std::vector<std::vector<bool>> masks;
    for (std::size_t k = 0; k < scenario.flowers.size(); ++k) {
        for (const sim::Cell& c : scenario.flowers[k].cells) {
            const auto [x, y] = cellCentrePixel(renderer.layout(), scenario.height, c);
            CHECK(frame.at(x, y) == style.flowerColour(k));
        }
        // The mark's footprint, normalised to the kind's colour, for the shape comparison below.
        masks.push_back(
            cellMask(frame, renderer.layout(), scenario.height, scenario.flowers[k].cells[0], style.flowerColour(k)));
    }
    // Distinct colours and distinct shapes: no two marks cover mostly the same pixels of their cells.
    for (std::size_t a = 0; a < masks.size(); ++a)
        for (std::size_t b = a + 1; b < masks.size(); ++b) {
            CHECK_FALSE(style.flowerColour(a) == style.flowerColour(b));
            CHECK(overlap(masks[a], masks[b]) < 0.8);
        }
    // An empty cell shows plain grass at its centre: (2, 3) has x + y odd.
    const auto [gx, gy] = cellCentrePixel(renderer.layout(), scenario.height, {2, 3});
    CHECK(frame.at(gx, gy) == style.cellOdd);
}

TEST_CASE("obstacle cells are drawn as a dark green hedge, and only they", "[render][frame]") {
    sim::Scenario scenario = gardenScenario();
    scenario.obstacles = {{2, 2}, {3, 2}};
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const sim::Snapshot snap = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, 0);
    const Image frame = renderer.draw({&snap, 1});
    const render::Style& style = renderer.options().style;
    const Rgb grass = style.cellEven;  // (2, 2) has x + y even
    for (const sim::Cell c : scenario.obstacles) {
        const auto [r, g, b] = meanColour(frame, renderer.layout(), scenario.height, c);
        CAPTURE(c.x, c.y, r, g, b);
        CHECK(r + g + b < 0.8 * (grass.r + grass.g + grass.b));  // darker than grass
        CHECK(g > r + 20);
        CHECK(g > b + 20);
    }
    // The cell next to the hedge is plain grass, and without obstacles (2, 2) is too.
    const auto [ox, oy] = cellCentrePixel(renderer.layout(), scenario.height, {1, 2});
    CHECK(frame.at(ox, oy) == style.cellOdd);
    const render::FrameRenderer open(gardenScenario(), gardenOptions());
    const auto [gx, gy] = cellCentrePixel(open.layout(), scenario.height, {2, 2});
    CHECK(open.draw({&snap, 1}).at(gx, gy) == grass);
}

TEST_CASE("every bird is drawn in its cell, and the hiding marker sits on the one in the bee's cell",
          "[render][frame]") {
    sim::Scenario scenario = gardenScenario();
    scenario.birds.push_back({{1, 3}, {{1, 3}, {2, 3}}});
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const render::Style& style = renderer.options().style;
    sim::Snapshot s = snapshotAt(scenario, {2, 3}, scenario.birds[0].start, 1);
    s.birds.push_back({2.5, 3.5});  // the second bird in the bee's cell (2, 3)
    const auto birdPixels = [&](const Image& frame, sim::Cell c) {
        const std::vector<bool> mask = cellMask(frame, renderer.layout(), scenario.height, c, style.bird);
        return std::count(mask.begin(), mask.end(), true);
    };
    const Image frame = renderer.draw({&s, 1});
    CHECK(birdPixels(frame, {3, 1}) > 100);
    CHECK(birdPixels(frame, {2, 3}) > 100);
    CHECK(birdPixels(frame, {1, 3}) == 0);
    // Hiding: the marker's ring round the second bird, in (2, 3), and not round the first one, in (3, 1).
    s.hidden = true;
    const Image hidden = renderer.draw({&s, 1});
    const auto hiding = [&](sim::Cell c) {
        const std::vector<bool> mask = cellMask(hidden, renderer.layout(), scenario.height, c, style.hiding);
        return std::count(mask.begin(), mask.end(), true);
    };
    CHECK(hiding({2, 3}) > 100);
    CHECK(hiding({3, 1}) == 0);
}

TEST_CASE("chargers are drawn as pads, a charging bee glows and a failed step crosses the bee out", "[render][frame]") {
    sim::Scenario scenario = gardenScenario();
    scenario.chargers = {{0, 1}};
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const render::Style& style = renderer.options().style;
    const auto yellow = [&](const Image& frame, sim::Cell c) {  // mean of (red + green) / 2 - blue in the cell
        const auto [r, g, b] = meanColour(frame, renderer.layout(), scenario.height, c);
        return (r + g) / 2 - b;
    };
    sim::Snapshot s = snapshotAt(scenario, {0, 0}, scenario.birds[0].start, 2);
    s.actionName = "T";
    const Image plain = renderer.draw({&s, 1});
    // The pad (the charger's colour halfway to white) covers most of its cell, under its outline, its bolt and
    // the grid lines: the cell's mean colour is much nearer to it than the same cell's without a charger (0.66 of
    // the distance).
    const auto padDistance = [&](const Image& frame) {
        const auto mean = meanColour(frame, renderer.layout(), scenario.height, {0, 1});
        const std::array<int, 3> charger{style.charger.r, style.charger.g, style.charger.b};
        double d = 0;
        for (int k = 0; k < 3; ++k) d += std::abs(mean[k] - (charger[k] + 0.55 * (255 - charger[k])));
        return d;
    };
    sim::Scenario noCharger = scenario;
    noCharger.chargers.clear();
    const Image grass = render::FrameRenderer(noCharger, gardenOptions()).draw({&s, 1});
    CHECK(padDistance(plain) < 0.8 * padDistance(grass));
    // Charging at (0, 1): the bee's cell glows in the charger's colour.
    s.bee = {0.5, 1.5};
    const Image resting = renderer.draw({&s, 1});
    s.actionName = "C";
    const Image charging = renderer.draw({&s, 1});
    CHECK(yellow(charging, {0, 1}) > yellow(resting, {0, 1}) + 10);
    // A failed step: a cross in the failure colour over the bee, and a note in the HUD; none before.
    CHECK(countColour(charging, style.failure) == 0);
    s.failed = true;
    const Image failed = renderer.draw({&s, 1});
    const std::vector<bool> cross = cellMask(failed, renderer.layout(), scenario.height, {0, 1}, style.failure);
    CHECK(std::count(cross.begin(), cross.end(), true) > 50);
    CHECK(countColour(failed, style.failure) > std::count(cross.begin(), cross.end(), true));
}

TEST_CASE("frame 0 shows the bee at its start cell", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const render::Style& style = renderer.options().style;
    const sim::Snapshot start = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, 0);
    const Image frame0 = renderer.draw({&start, 1});
    const auto [bx, by] = cellCentrePixel(renderer.layout(), scenario.height, scenario.beeStart);
    CHECK(frame0.at(bx, by) == style.bee);
    const auto [ox, oy] = cellCentrePixel(renderer.layout(), scenario.height, {1, 3});
    CHECK(frame0.at(ox, oy) == style.cellEven);

    // Moved to (1, 3): the bee is there and its start cell is grass again ((0, 0) has x + y even).
    const sim::Snapshot later = snapshotAt(scenario, {1, 3}, scenario.birds[0].start, 4);
    const Image frame = renderer.draw({&later, 1});
    CHECK(frame.at(ox, oy) == style.bee);
    CHECK(frame.at(bx, by) == style.cellEven);
}

TEST_CASE("the rain overlay appears exactly in rainy steps", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const std::vector<bool> raining{false, true, true, false, true, false, false, true};
    std::vector<sim::Snapshot> history;
    const sim::Cell probe{2, 3};  // no flower, not in the bird's region, the bee stays at (0, 0)
    const double dry = [&] {
        const sim::Snapshot s = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, 0);
        return blueExcess(renderer.draw({&s, 1}), renderer.layout(), scenario.height, probe);
    }();
    const render::Style& style = renderer.options().style;
    CHECK(dry == Approx(static_cast<double>(style.cellOdd.b) - style.cellOdd.g));
    for (std::size_t k = 0; k < raining.size(); ++k) {
        sim::Snapshot s = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, static_cast<int>(k));
        s.raining = raining[k];
        history.push_back(s);
        const Image frame = renderer.draw(history);
        const double excess = blueExcess(frame, renderer.layout(), scenario.height, probe);
        INFO("step " << k << ", raining " << raining[k] << ", blue excess " << excess << " (dry " << dry << ")");
        if (raining[k])
            CHECK(excess > dry + 30);
        else
            CHECK(excess == Approx(dry));
    }
}

TEST_CASE("the bee hiding under the bird is marked", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const Rgb hiding = renderer.options().style.hiding;
    sim::Snapshot s = snapshotAt(scenario, {3, 1}, {3, 1}, 3);
    CHECK(countColour(renderer.draw({&s, 1}), hiding) == 0);
    s.hidden = true;
    CHECK(countColour(renderer.draw({&s, 1}), hiding) > 200);
}

TEST_CASE("the HUD colours the current outcome class", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const render::Style& style = renderer.options().style;
    sim::Snapshot s = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, 2);
    for (std::size_t current = 0; current < 4; ++current) {
        s.className = renderer.options().classNames[current];
        const Image frame = renderer.draw({&s, 1});
        for (std::size_t c = 0; c < 4; ++c) {
            INFO("current class p" << current + 1 << ", colour of p" << c + 1);
            // The current class's chip is filled with its colour; the others are only outlined in a faded tint.
            if (c == current)
                CHECK(countColour(frame, style.classColour(c)) > 300);
            else
                CHECK(countColour(frame, style.classColour(c)) < 20);
        }
    }
}

TEST_CASE("the bee's trail follows its recent path and fades", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    const render::Style& style = renderer.options().style;
    // The bee flies east from (0, 0) to (2, 0) at constant speed over two seconds, 30 snapshots a second.
    std::vector<sim::Snapshot> history;
    for (int k = 0; k <= 60; ++k) {
        sim::Snapshot s = snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, k / 30);
        s.bee = {0.5 + k / 30.0, 0.5};
        s.beeVelocity = {1.0, 0};
        s.time = k / 30.0;
        history.push_back(s);
    }
    const Image frame = renderer.draw(history);
    auto pixelAt = [&](double metresX) {
        const sim::Vec2 p = renderer.toPixel({metresX, 0.5});
        return frame.at(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    };
    auto distance = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); };
    // Behind the bee the path is tinted towards the trail colour, more strongly where it is recent.
    const Rgb recent = pixelAt(2.05), old = pixelAt(0.6);  // cells (2, 0) and (0, 0): in and out of the region
    const Rgb oldGrass = style.cellEven;
    CHECK(distance(old, style.trail) < distance(oldGrass, style.trail));
    CHECK(distance(recent, style.trail) < distance(old, style.trail));
    // Outside the path (north of it in the same cell) there is no trail.
    const sim::Vec2 off = renderer.toPixel({0.6, 0.9});
    CHECK(frame.at(static_cast<int>(off.x), static_cast<int>(off.y)) == style.cellEven);
}

TEST_CASE("the summary card differs from the last frame and the renderer rejects tiny frames", "[render][frame]") {
    const sim::Scenario scenario = gardenScenario();
    const render::FrameRenderer renderer(scenario, gardenOptions());
    sim::Snapshot s = snapshotAt(scenario, {4, 3}, scenario.birds[0].start, 9);
    s.className = "p1";
    const Image last = renderer.draw({&s, 1});
    const render::OutcomeCard summary{"p1", 0.842, 9, {"seed 1, rollout 3"}};
    const Image card = renderer.drawSummary({&s, 1}, summary);
    CHECK(card.pixels != last.pixels);
    // The card's class name is printed in p1's colour (more of it than the HUD chip alone).
    const Rgb p1 = renderer.options().style.classColour(0);
    CHECK(countColour(card, p1) > countColour(last, p1));

    render::RenderOptions tiny = gardenOptions();
    tiny.width = 200;
    CHECK_THROWS_AS(render::FrameRenderer(scenario, tiny), base::InputError);
}
