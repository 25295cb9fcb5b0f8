#pragma once
/// \file
/// The garden as a continuous physical system (Box2D, behind a pimpl): zero gravity, square cells of
/// sim.cell_size metres, static walls around the grid, one static box per obstacle cell, one static sensor square
/// per flower cell. The world holds a batch of independent slots, each with its own bee (dynamic circle, collides
/// with the walls and obstacles only) and birds (kinematic bodies without fixture: they collide with nothing; their
/// radius is FlightParams::birdRadius); one step() advances all slots, and a slot's trajectory is bit-identical
/// whatever the other slots do (docs/simulator.md).
/// Abstract bookkeeping (battery, weather, automaton, the stochastic actuation) is the caller's.

#include <cstddef>
#include <memory>
#include <vector>

#include "poplar/garden/flight_controller.h"
#include "poplar/garden/move.h"
#include "poplar/garden/scenario.h"
#include "poplar/garden/snapshot.h"
#include "poplar/garden/vec2.h"
#include "poplar/model/labeled_mdp.h"

namespace poplar::sim {

/// The physical state of one slot.
struct SlotPose {
    Vec2 bee;                 ///< bee centre, metres
    Vec2 beeVelocity;         ///< metres per second
    std::vector<Vec2> birds;  ///< bird centres, metres, in the scenario's order
};

/// Slots per world that step fastest per slot on one thread (tools/bench/bench_world, docs/simulator.md).
inline constexpr int kDefaultSlots = 16;

class GardenWorld {
  public:
    /// Slots are created at the scenario's start cells, hovering. Throws InputError when sim.step_seconds x
    /// sim.physics_hz is not a whole number of physics steps or a size is not positive.
    explicit GardenWorld(const Scenario& scenario, int slots = kDefaultSlots, const FlightParams& params = {});
    ~GardenWorld();
    GardenWorld(GardenWorld&&) noexcept;
    GardenWorld& operator=(GardenWorld&&) noexcept;

    int slots() const;
    /// Physics steps per decision step (sim.step_seconds x sim.physics_hz).
    int physicsStepsPerDecision() const;
    const FlightController& controller() const;

    /// Teleports the slot's bee and birds (one cell per bird of the scenario) to the centres of the given cells at
    /// rest, hovering there; clears its wall-contact count. Cheap: no body is created.
    void resetSlot(int slot, Cell bee, const std::vector<Cell>& birds);
    /// Starts a decision step for the slot: the bee flies from the centre of its current cell (cellOf of its
    /// position) to the neighbour in direction `move` (into a wall or an obstacle and back when the neighbour is
    /// outside the grid or an obstacle), each bird from the centre of its cell to the centre of its target (one per
    /// bird); `wind` (newtons) pushes the bee at every physics
    /// step until the next command. The flight lasts physicsStepsPerDecision() steps, then both hover.
    void command(int slot, Move move, const std::vector<Cell>& birdTargets, Vec2 wind = {});
    /// One physics step of 1/sim.physics_hz seconds for every slot (the controllers run first).
    void step();

    SlotPose pose(int slot) const;
    /// The cell containing a point: floor of position / cell size, clamped into the grid.
    Cell cellOf(Vec2 position) const;
    Cell beeCell(int slot) const;
    Cell birdCell(int slot, std::size_t bird) const;
    /// Birds per slot (the scenario's).
    std::size_t birds() const;
    /// Centre of a cell, metres.
    Vec2 centre(Cell c) const;
    /// Flower kinds (bit i = scenario.flowers[i]) whose sensor square contains the bee's centre.
    planner::Label flowersAt(int slot) const;
    /// Flower kinds whose sensor square contains the point.
    planner::Label flowersAt(Vec2 point) const;
    /// Contacts between the slot's bee and a wall or an obstacle that began since the slot was reset.
    int wallContacts(int slot) const;
    /// Writes the geometric part of a snapshot of the slot (positions, radii, grid, time).
    void fillSnapshot(int slot, Snapshot& snapshot) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace poplar::sim
