#pragma once
// Shared helpers of the render tests: the garden scenario and hand-made snapshots.

#include <string>
#include <utility>

#include "poplar/garden/scenario.h"
#include "poplar/garden/snapshot.h"
#include "poplar/render/frame_renderer.h"

namespace poplar::test {

inline sim::Scenario gardenScenario() {
    return sim::loadScenario(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.yaml");
}

/// A resting snapshot with the bee and bird at cell centres, `step` steps in (one simulated second each).
inline sim::Snapshot snapshotAt(const sim::Scenario& scenario, sim::Cell bee, sim::Cell bird, int step) {
    sim::Snapshot s;
    const double size = scenario.sim.cellSize;
    s.bee = {(bee.x + 0.5) * size, (bee.y + 0.5) * size};
    s.birds = {{(bird.x + 0.5) * size, (bird.y + 0.5) * size}};
    s.beeRadius = 0.15 * size;
    s.birdRadius = 0.25 * size;
    s.cellSize = size;
    s.width = scenario.width;
    s.height = scenario.height;
    s.time = step * scenario.sim.stepSeconds;
    s.step = step;
    s.battery = scenario.battery - step;
    s.pdfaState = "q0";
    s.className = "p4";
    s.actionName = step == 0 ? "" : "N";
    return s;
}

/// The pixel at the centre of a cell, computed from the layout's grid rectangle (north up).
inline std::pair<int, int> cellCentrePixel(const render::FrameLayout& layout, int heightCells, sim::Cell c) {
    const int n = layout.cellPixels;
    return {layout.grid.x + c.x * n + n / 2, layout.grid.y + (heightCells - 1 - c.y) * n + n / 2};
}

}  // namespace poplar::test
