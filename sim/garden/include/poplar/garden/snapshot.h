#pragma once
/// \file
/// What a renderer needs to draw one instant of one rollout: plain data, no physics-engine types.
/// GardenWorld::fillSnapshot writes the geometry; the executor writes the abstract bookkeeping.

#include <string>
#include <vector>

#include "poplar/garden/vec2.h"

namespace poplar::sim {

struct Snapshot {
    // Geometry (GardenWorld::fillSnapshot).
    Vec2 bee;                 ///< bee centre, metres from the garden's south-west corner
    Vec2 beeVelocity;         ///< metres per second
    std::vector<Vec2> birds;  ///< bird centres, metres, in the scenario's order
    double beeRadius = 0;     ///< metres
    double birdRadius = 0;    ///< metres
    double cellSize = 1;      ///< metres per cell
    int width = 0;            ///< cells
    int height = 0;           ///< cells
    double time = 0;          ///< simulated seconds since the slot was reset

    // Abstract bookkeeping (the executor).
    int step = 0;     ///< decision steps taken
    int battery = 0;  ///< steps left
    bool raining = false;
    std::string pdfaState;   ///< name of the preference automaton's state
    std::string className;   ///< name of that state's preference class
    std::string actionName;  ///< the action being executed ("" before the first)
    bool hidden = false;     ///< the bee hides from a bird (same cell)
    bool failed = false;     ///< the step failed and ended the run (bee.failure): the bee fell
};

}  // namespace poplar::sim
