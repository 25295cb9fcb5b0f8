// The physics executor's rollouts through the generic rollout engine: determinism for any thread count, slot
// count and block size; replays; the garden's rules step by step; agreement with the planner's exact predictions;
// off-model handling.

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

#include "../rollout/rollout_checks.h"
#include "planned_garden.h"
#include "poplar/garden/garden_trace.h"
#include "poplar/garden/move.h"
#include "poplar/garden/physics_executor.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/solve/policy.h"

using poplar::planner::Policy;
using poplar::planner::StateId;
using poplar::sim::GardenState;
using poplar::sim::GardenTrace;
using poplar::sim::kUnknownState;
using poplar::sim::PhysicsExecutor;
using poplar::sim::RolloutOptions;
using poplar::sim::RolloutPolicy;
using poplar::sim::RolloutRecord;
using poplar::sim::RolloutSummary;
using poplar::sim::Snapshot;
using poplar::sim::Trajectory;
using poplar::test::differences;
using poplar::test::PlannedGarden;
using poplar::test::requireFrequencies;
using poplar::test::rolloutOptions;
using poplar::test::uniformPolicy;

namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// Everything of two snapshots, positions and times bit for bit (a velocity zero may differ in sign only, see
/// docs/simulator.md, so velocities compare by value).
bool sameSnapshot(const Snapshot& a, const Snapshot& b) {
    bool birds = a.birds.size() == b.birds.size();
    for (std::size_t k = 0; birds && k < a.birds.size(); ++k)
        birds = sameBits(a.birds[k].x, b.birds[k].x) && sameBits(a.birds[k].y, b.birds[k].y);
    return sameBits(a.bee.x, b.bee.x) && sameBits(a.bee.y, b.bee.y) && birds && a.beeVelocity == b.beeVelocity &&
           sameBits(a.time, b.time) && a.beeRadius == b.beeRadius && a.birdRadius == b.birdRadius &&
           a.cellSize == b.cellSize && a.width == b.width && a.height == b.height && a.step == b.step &&
           a.battery == b.battery && a.raining == b.raining && a.pdfaState == b.pdfaState &&
           a.className == b.className && a.actionName == b.actionName && a.hidden == b.hidden;
}

/// The garden part of a trajectory; an empty one for a trajectory of the model engine.
GardenTrace garden(const Trajectory& t) {
    const GardenTrace* trace = poplar::sim::gardenTrace(t);
    return trace ? *trace : GardenTrace{};
}

/// The trajectories and their garden parts (states and every pose) are equal.
bool sameGardenTrajectory(const Trajectory& a, const Trajectory& b) {
    const GardenTrace ga = garden(a), gb = garden(b);
    if (!poplar::test::sameTrajectory(a, b) || ga.states != gb.states || ga.poses.size() != gb.poses.size())
        return false;
    for (std::size_t k = 0; k < ga.poses.size(); ++k)
        if (!sameSnapshot(ga.poses[k], gb.poses[k])) return false;
    return true;
}

/// The spec's label of an abstract state, through the PDFA's propositions (matched by name).
std::uint32_t pdfaSymbol(const PlannedGarden& g, const GardenState& s) {
    const poplar::planner::Label label = poplar::sim::GardenMdp::labelOf(g.scenario, s);
    std::uint32_t symbol = 0;
    for (std::size_t i = 0; i < g.scenario.flowers.size(); ++i) {
        if (!((label >> i) & 1u)) continue;
        const auto& ap = g.pdfa.propositions();
        symbol |= 1u << (std::find(ap.begin(), ap.end(), g.scenario.flowers[i].name) - ap.begin());
    }
    return symbol;
}

}  // namespace

TEST_CASE("Physics rollouts are bit-identical for any thread count, slot count and block size", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const RolloutPolicy rp(g.product, g.equalWeights.policy);
    auto run = [&](int slots, int threads, std::uint64_t block, std::uint64_t rollouts, bool poses) {
        const PhysicsExecutor executor(g.scenario, g.garden, g.product, g.pdfa, rp, {.slots = slots, .flight = {}});
        RolloutOptions o = rolloutOptions(rollouts, threads, block);
        o.keepRecords = true;
        o.record.poses = poses;
        return poplar::sim::runRollouts(executor, g.objectives, o);
    };
    SECTION("records, trajectories and every physics pose") {
        const RolloutSummary base = run(16, 1, 512, 64, true);
        REQUIRE(base.trajectories.size() == 64);
        for (auto [slots, threads, block] :
             {std::tuple{1, 1, 64}, std::tuple{3, 2, 10}, std::tuple{16, 4, 7}, std::tuple{5, 2, 64}}) {
            INFO(slots << " slots, " << threads << " threads, blocks of " << block);
            const RolloutSummary other = run(slots, threads, block, 64, true);
            CHECK(other.classCounts == base.classCounts);
            CHECK(differences(base, other, sameGardenTrajectory) == 0);
        }
    }
    SECTION("counts of many rollouts") {
        const RolloutSummary base = run(16, 1, 512, 1500, false);
        for (auto [slots, threads, block] : {std::tuple{16, 2, 512}, std::tuple{7, 4, 100}}) {
            INFO(slots << " slots, " << threads << " threads, blocks of " << block);
            const RolloutSummary other = run(slots, threads, block, 1500, false);
            CHECK(other.classCounts == base.classCounts);
            CHECK(other.totalSteps == base.totalSteps);
            CHECK(other.records == base.records);
        }
    }
}

TEST_CASE("A physics rollout replayed alone equals the original", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const RolloutPolicy rp(g.product, g.equalWeights.policy);
    const PhysicsExecutor executor(g.scenario, g.garden, g.product, g.pdfa, rp);
    RolloutOptions o = rolloutOptions(40, 2, 16, 99);
    o.keepRecords = true;
    o.record.poses = true;
    const RolloutSummary batch = poplar::sim::runRollouts(executor, g.objectives, o);
    for (std::uint64_t i : {0, 17, 39}) {
        INFO("rollout " << i);
        const auto replayed = executor.replay(99, i, true);
        CHECK(replayed.record == batch.records[i]);
        CHECK(sameGardenTrajectory(replayed.trajectory, batch.trajectories[i]));
        const auto withoutPoses = executor.replay(99, i, false);
        CHECK(withoutPoses.record == batch.records[i]);
        CHECK(garden(withoutPoses.trajectory).poses.empty());
        CHECK(garden(withoutPoses.trajectory).states == garden(batch.trajectories[i]).states);
    }
}

TEST_CASE("Physics rollouts follow the garden's rules step by step", "[rollout]") {
    for (const PlannedGarden* g : {&PlannedGarden::deterministic(), &PlannedGarden::stochastic()}) {
        INFO(g->scenario.name);
        const Policy uniform = uniformPolicy(g->product);
        const RolloutPolicy rp(g->product, uniform);
        const PhysicsExecutor executor(g->scenario, g->garden, g->product, g->pdfa, rp);
        RolloutOptions o = rolloutOptions(300, 2, 64);
        o.keepRecords = true;
        o.record.poses = true;
        const RolloutSummary s = poplar::sim::runRollouts(executor, g->objectives, o);
        CHECK(s.offModel == 0);
        const auto perDecision =
            static_cast<std::size_t>(std::lround(g->scenario.sim.stepSeconds * g->scenario.sim.physicsHz));
        const double dt = 1.0 / g->scenario.sim.physicsHz;
        std::size_t broken = 0, moves = 0, deviations = 0;
        for (std::size_t i = 0; i < s.records.size(); ++i) {
            const RolloutRecord& r = s.records[i];
            const Trajectory& t = s.trajectories[i];
            const GardenTrace tr = garden(t);
            const std::size_t n = tr.states.size();
            // One decision per state; the last action is stop; steps count the actions.
            broken += t.actions.size() != n || t.productStates.size() != n || t.labels.size() != n || r.steps != n;
            broken += g->product.model.actionNames()[t.actions.back()] != "stop";
            broken += !(tr.states.front() ==
                        GardenState{g->scenario.beeStart, g->scenario.birdStarts(), {}, g->scenario.battery});
            std::uint32_t q = g->pdfa.initial();
            for (std::size_t k = 0; k < n; ++k) {
                const GardenState& st = tr.states[k];
                // The label read off the physics is the spec's label of the observed state.
                broken += t.labels[k] != poplar::sim::GardenMdp::labelOf(g->scenario, st);
                q = g->pdfa.next(q, pdfaSymbol(*g, st));
                broken += t.pdfaStates[k] != q;
                const StateId x = t.productStates[k];
                broken +=
                    x == kUnknownState || g->product.mdpState[x] != *g->garden.find(st) || g->product.pdfaState[x] != q;
                if (k + 1 == n) continue;
                const GardenState& next = tr.states[k + 1];
                broken += next.battery != st.battery - 1;
                // Each bird moves to a cell of its region at distance at most 1.
                for (std::size_t b = 0; b < next.birds.size(); ++b)
                    broken += !g->scenario.birds[b].roams(next.birds[b]) ||
                              std::abs(next.birds[b].x - st.birds[b].x) + std::abs(next.birds[b].y - st.birds[b].y) > 1;
                // The bee reaches the intended cell (the cell itself for T or a move into a wall) unless the
                // actuation turned it: never with intended = 1, sometimes with 0.7.
                const std::string& a = g->product.model.actionNames()[t.actions[k]];
                const poplar::sim::Move m = a == "N"   ? poplar::sim::Move::North
                                            : a == "S" ? poplar::sim::Move::South
                                            : a == "E" ? poplar::sim::Move::East
                                            : a == "W" ? poplar::sim::Move::West
                                                       : poplar::sim::Move::Stay;
                poplar::sim::Cell target = poplar::sim::neighbour(st.bee, m);
                if (!g->scenario.isOpen(target)) target = st.bee;
                moves += m != poplar::sim::Move::Stay;
                deviations += !(next.bee == target);
                broken += m == poplar::sim::Move::Stay && !(next.bee == st.bee);
            }
            broken += r.finalPdfaState != q || r.finalClass != g->pdfa.classOf(q);
            // Poses: after the reset, 30 per flight (the last one already counting the step), and the landing.
            broken += tr.poses.size() != 1 + perDecision * (n - 1) + 1;
            broken += tr.poses.front().step != 0 || tr.poses.front().actionName != "" || tr.poses.front().time != 0;
            broken += tr.poses.back().actionName != "stop" || tr.poses.back().step != static_cast<int>(n);
            for (std::size_t p = 1; p + 1 < tr.poses.size(); ++p)
                broken +=
                    std::abs(tr.poses[p].time - p * dt) > 1e-9 || tr.poses[p].step != static_cast<int>(p / perDecision);
        }
        CHECK(broken == 0);
        REQUIRE(moves > 500);
        if (g->scenario.intended == 1.0) {
            CHECK(deviations == 0);
        } else {  // each move is turned with probability 0.3 (less the turns into a wall, which stay)
            CHECK(deviations > 0.15 * moves);
            CHECK(deviations < 0.45 * moves);
        }
    }
}

TEST_CASE("Physics rollouts reproduce the planner's outcome distribution", "[rollout]") {
    for (const PlannedGarden* g : {&PlannedGarden::deterministic(), &PlannedGarden::stochastic()}) {
        INFO(g->scenario.name);
        const RolloutPolicy rp(g->product, g->equalWeights.policy);
        const PhysicsExecutor executor(g->scenario, g->garden, g->product, g->pdfa, rp);
        const RolloutSummary s = poplar::sim::runRollouts(executor, g->objectives, rolloutOptions(3000, 2, 256));
        CHECK(s.offModel == 0);
        CHECK(!s.firstOffModel);
        requireFrequencies(s.classCounts, g->equalWeights.outcomes, 4);
    }
}

TEST_CASE("A rollout that reaches a state unknown to the product ends off-model", "[rollout]") {
    // The planner believes it never rains; the simulated garden rains (from D0 with probability 0.2). A raining
    // state is not in the planner's model, so the rollout must end off-model exactly when it first rains.
    const PlannedGarden& sim = PlannedGarden::deterministic();
    poplar::sim::Scenario dry = sim.scenario;
    dry.rainStart.assign(dry.rainStart.size(), 0.0);
    const PlannedGarden planner(dry);
    REQUIRE(planner.equalWeights.outcomes[0] > 0.5);  // a dry garden: tulip first, then another flower
    const RolloutPolicy rp(planner.product, planner.equalWeights.policy);
    const PhysicsExecutor executor(sim.scenario, planner.garden, planner.product, planner.pdfa, rp);
    RolloutOptions o = rolloutOptions(400, 2, 50);
    o.keepRecords = true;
    o.record.trajectory = true;
    const RolloutSummary s = poplar::sim::runRollouts(executor, planner.objectives, o);
    std::uint64_t offModel = 0, broken = 0;
    std::optional<std::uint64_t> first;
    for (std::size_t i = 0; i < s.records.size(); ++i) {
        const RolloutRecord& r = s.records[i];
        const Trajectory& t = s.trajectories[i];
        const GardenTrace tr = garden(t);
        const auto rain =
            std::find_if(tr.states.begin(), tr.states.end(), [](const GardenState& st) { return st.weather.raining; });
        broken += r.offModel != (rain != tr.states.end());
        if (!r.offModel) continue;
        ++offModel;
        if (!first) first = i;
        // It ended at the first raining state, without acting there, with the class of the automaton state.
        broken += rain + 1 != tr.states.end() || t.productStates.back() != kUnknownState;
        broken += t.actions.size() + 1 != tr.states.size() || r.steps != t.actions.size();
        broken += r.finalPdfaState != t.pdfaStates.back() || r.finalClass != planner.pdfa.classOf(r.finalPdfaState);
    }
    CHECK(broken == 0);
    CHECK(offModel > 100);  // it rains within the first 5 steps of every rollout that flies that long
    CHECK(s.offModel == offModel);
    CHECK(s.firstOffModel == first);
    std::uint64_t counted = std::accumulate(s.classCounts.begin(), s.classCounts.end(), std::uint64_t{0});
    CHECK(counted + s.offModel == 400);
}
