#pragma once
/// \file
/// The policy executor: runs a product policy on the Box2D garden, the "real system". It never reads the
/// planner's transition tables: it samples the bee's actuation, the birds, the weather and the wind from the
/// scenario's primitive parameters (sim.intended / bee.intended, birds' regions, rain arrays, sim.wind), reads the
/// bee's and the birds' cells and the flower under the bee off the physics, and uses the planner's model only to
/// name the observed abstract state (GardenMdp::find and the product's (s, q) -> x map) and ask the policy.
///
/// One rollout (index i, all randomness from CounterRng(seed, i), in this order):
/// 1. Reset a world slot (bee and birds at their start cells, dry for 0 steps, full battery); the mixture
///    component is drawn (RolloutPolicy::drawComponent); the start label is read off the physics and
///    q = delta(initial, L(s0)).
/// 2. Each decision: the observed state (cells off the physics, weather and battery from the bookkeeping) is
///    looked up as a product state (s, q). Unknown (off-model): the rollout ends there with the class of q and
///    the off-model flag, as if the bee landed. Otherwise the policy picks a row (RolloutPolicy::choose). `stop`
///    ends the rollout with the class of q. Any other action first draws whether the step fails (one uniform,
///    only when bee.failure > 0): a failed step ends the rollout there with the class of q (the bee falls; the
///    planner's s_bot). Otherwise it costs one battery step (C instead refills the battery to bee.battery, the
///    bee staying) and draws, in order: the
///    realised move (N/S/E/W only: one uniform; intended with p = scenario.simIntended(), each perpendicular move
///    and staying (1 - p)/3; T always stays), each bird's next cell in order (one draw per bird, uniform over
///    staying and the 4-neighbours inside its region), the weather (one uniform: from Dk rain starts with
///    rain.start[k], else D(k+1); from Rj it stops with rain.stop[j], else R(j+1); counters saturate at the arrays'
///    last index), the wind (WindField::sample: one uniform when sim.wind is on). The world flies the step; then the
///    cells are read off the physics, the label is the flowers under the bee's centre when dry and no bird is in the
///    bee's cell, and q = delta(q, label).
///
/// A worker owns one GardenWorld of `slots` slots and runs up to that many rollouts in lockstep, refilling a slot
/// with the next index when its rollout ends. Slots are physically independent (docs/simulator.md), so a
/// rollout's result and trajectory depend only on (seed, i): not on the slot count, the thread count or the order.

#include <cstdint>
#include <memory>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/garden/flight_controller.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/garden/wind.h"
#include "poplar/garden/world.h"
#include "poplar/product/product.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"

namespace poplar::sim {

struct ExecutorOptions {
    int slots = kDefaultSlots;  ///< rollouts per world, in lockstep
    FlightParams flight;
};

class PhysicsExecutor final : public RolloutEngine {
  public:
    /// `scenario` is the simulated system; `garden` the planner's abstract model (normally of the same scenario;
    /// only its state encoding is used), `product` the product of garden.mdp() with `pdfa`, and `policy` a policy
    /// on `product`. All must outlive the executor. Throws InputError when the scenario cannot be simulated
    /// (see GardenWorld).
    PhysicsExecutor(const Scenario& scenario, const GardenMdp& garden, const planner::Product& product,
                    const planner::Pdfa& pdfa, const RolloutPolicy& policy, ExecutorOptions options = {});
    ~PhysicsExecutor() override;

    std::unique_ptr<RolloutWorker> makeWorker() const override;
    std::uint32_t numClasses() const override;

    /// Rollout `index` of `seed` alone in a fresh one-slot world, with its trajectory (and poses if asked); the
    /// trajectory's world part is a GardenTrace (gardenTrace()).
    ReplayedRollout replay(std::uint64_t seed, std::uint64_t index, bool recordPoses) const;

    struct Model;  // the constant description shared by the workers

  private:
    std::unique_ptr<Model> model_;
    ExecutorOptions options_;
};

}  // namespace poplar::sim
