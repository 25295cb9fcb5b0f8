// The physics against the abstract semantics: every abstract transition (s, a, s') observed in the Box2D garden
// must have positive probability in the garden MDP, and for frequently visited (s, a) the observed successor
// frequencies must fit the MDP's probabilities (G-test, Holm at alpha = 0.001 across the pairs). The same test
// must notice a simulator that departs from the model: a different actuation probability (frequencies), and a
// wind beyond the bee's thrust limit (impossible transitions).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "planned_garden.h"
#include "poplar/garden/garden_trace.h"
#include "poplar/garden/physics_executor.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/stats/gof.h"
#include "poplar/stats/multiple_testing.h"

using poplar::planner::ActionId;
using poplar::planner::RowId;
using poplar::planner::SparseModel;
using poplar::planner::StateId;
using poplar::test::PlannedGarden;

namespace {

constexpr double kAlpha = 0.001;
constexpr std::uint64_t kMinVisits = 100;  // (s, a) pairs visited at least this often are tested
constexpr double kMinExpected = 5;         // smaller expected counts are pooled (chi-square approximation)

/// Observed abstract transitions of the physics, by MDP state and action.
struct Observations {
    std::map<std::pair<StateId, ActionId>, std::map<StateId, std::uint64_t>> successors;
    std::uint64_t transitions = 0;
    std::uint64_t impossible = 0;  // probability 0 in the MDP, or a successor the MDP does not have
};

/// P(s' | s, a) in the garden MDP's tables.
double probability(const SparseModel& m, StateId s, ActionId a, StateId next) {
    for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
        if (m.action(r) != a) continue;
        for (std::size_t k = 0; k < m.successors(r).size(); ++k)
            if (m.successors(r)[k] == next) return m.probabilities(r)[k];
    }
    return 0;
}

/// Runs the planned garden's equal-weight policy in the simulated scenario (the planner's scenario, possibly
/// with another `sim:` section) and collects every flown decision step.
Observations observe(const PlannedGarden& g, const poplar::sim::Scenario& simulated, std::uint64_t rollouts) {
    const poplar::sim::RolloutPolicy policy(g.product, g.equalWeights.policy);
    const poplar::sim::PhysicsExecutor executor(simulated, g.garden, g.product, g.pdfa, policy);
    poplar::sim::RolloutOptions o;
    o.seed = 2024;
    o.rollouts = rollouts;
    o.threads = 2;
    o.record.trajectory = true;
    const poplar::sim::RolloutSummary summary = poplar::sim::runRollouts(executor, g.objectives, o);
    const SparseModel& m = g.garden.mdp().model();
    Observations out;
    for (const poplar::sim::Trajectory& t : summary.trajectories) {
        const std::vector<poplar::sim::GardenState>& states = poplar::sim::gardenTrace(t)->states;
        // Every decision; the last one of a run that ends in the model (stop, or a step that failed) goes to s_bot.
        for (std::size_t k = 0; k < t.actions.size(); ++k) {
            const StateId s = *g.garden.find(states[k]);
            const std::optional<StateId> next =
                k + 1 < states.size() ? g.garden.find(states[k + 1]) : g.garden.mdp().terminal();
            ++out.transitions;
            if (!next || probability(m, s, t.actions[k], *next) <= 0) {
                ++out.impossible;
                continue;
            }
            ++out.successors[{s, t.actions[k]}][*next];
        }
    }
    return out;
}

/// G-test p-value of one pair's successor counts against the MDP row, cells with expected counts below
/// kMinExpected pooled (with the smallest other cell too, if the pool alone stays below it). nullopt when fewer
/// than two cells remain.
std::optional<double> fitPValue(const SparseModel& m, StateId s, ActionId a,
                                const std::map<StateId, std::uint64_t>& counts, std::uint64_t n) {
    RowId row = m.rowBegin(s);
    while (m.action(row) != a) ++row;
    std::vector<std::pair<double, std::uint64_t>> cells;  // (probability, observed), all successors of the row
    for (std::size_t k = 0; k < m.successors(row).size(); ++k) {
        const auto it = counts.find(m.successors(row)[k]);
        cells.emplace_back(m.probabilities(row)[k], it == counts.end() ? 0 : it->second);
    }
    std::sort(cells.begin(), cells.end());
    std::pair<double, std::uint64_t> pool{0, 0};
    std::vector<double> predicted;
    std::vector<std::uint64_t> observed;
    for (const auto& [p, o] : cells) {
        // Ascending order: the pool takes the small cells, then more until its own expected count is large.
        if (p * double(n) < kMinExpected || pool.first * double(n) < kMinExpected) {
            pool.first += p;
            pool.second += o;
        } else {
            predicted.push_back(p);
            observed.push_back(o);
        }
    }
    if (pool.first > 0) {
        predicted.push_back(pool.first);
        observed.push_back(pool.second);
    }
    if (predicted.size() < 2) return std::nullopt;
    return poplar::eval::gTest(observed, predicted).pValue;
}

/// The p-values of every frequently visited pair.
std::vector<double> fitPValues(const PlannedGarden& g, const Observations& obs) {
    std::vector<double> out;
    for (const auto& [pair, counts] : obs.successors) {
        std::uint64_t n = 0;
        for (const auto& [next, c] : counts) n += c;
        if (n < kMinVisits) continue;
        if (const auto p = fitPValue(g.garden.mdp().model(), pair.first, pair.second, counts, n)) out.push_back(*p);
    }
    return out;
}

std::size_t rejections(const std::vector<double>& pValues) {
    const auto holm = poplar::eval::holmBonferroni(pValues, kAlpha);
    return static_cast<std::size_t>(std::count(holm.rejected.begin(), holm.rejected.end(), true));
}

}  // namespace

TEST_CASE("Physics transitions are the garden MDP's, with its probabilities", "[physics-semantics]") {
    for (const PlannedGarden* g : {&PlannedGarden::deterministic(), &PlannedGarden::stochastic()}) {
        INFO(g->scenario.name);
        const Observations obs = observe(*g, g->scenario, 3000);
        CHECK(obs.transitions > 20'000);
        CHECK(obs.impossible == 0);
        const std::vector<double> p = fitPValues(*g, obs);
        INFO(p.size() << " pairs tested");
        CHECK(p.size() >= 10);
        CHECK(rejections(p) == 0);
    }
}

TEST_CASE("Physics transitions with a hedge of Box2D boxes, two birds and a charger are the garden MDP's",
          "[physics-semantics]") {
    for (const char* file :
         {"scenarios/garden-hedge.yaml", "scenarios/garden-two-birds.yaml", "scenarios/garden-charger.yaml"}) {
        INFO(file);
        const PlannedGarden g(poplar::test::repositoryScenario(file));
        const Observations obs = observe(g, g.scenario, 3000);
        CHECK(obs.transitions > 20'000);
        CHECK(obs.impossible == 0);
        const std::vector<double> p = fitPValues(g, obs);
        INFO(p.size() << " pairs tested");
        CHECK(p.size() >= 10);
        CHECK(rejections(p) == 0);
    }
}

TEST_CASE("The frequency test notices a simulator that actuates differently from the model", "[physics-semantics]") {
    const PlannedGarden& g = PlannedGarden::stochastic();  // the planner assumes bee.intended = 0.7
    poplar::sim::Scenario clumsy = g.scenario;
    clumsy.sim.intended = 0.4;  // same support, other probabilities
    const Observations obs = observe(g, clumsy, 3000);
    CHECK(obs.impossible == 0);
    CHECK(rejections(fitPValues(g, obs)) >= 1);
}

TEST_CASE("A wind beyond the thrust limit makes impossible transitions, and only then", "[physics-semantics]") {
    const PlannedGarden& g = PlannedGarden::deterministic();
    auto windy = [&](double newtons) {
        poplar::sim::Scenario s = g.scenario;
        s.sim.wind.enabled = true;
        s.sim.wind.directionDeg = 90;  // north
        s.sim.wind.strength = newtons;
        return s;
    };
    // docs/simulator.md: below ~17 N the bee still reaches every commanded cell; 30 N exceeds its 20 N thrust.
    const Observations mild = observe(g, windy(10), 300);
    CHECK(mild.transitions > 2000);
    CHECK(mild.impossible == 0);
    const Observations strong = observe(g, windy(30), 300);
    CHECK(strong.impossible > 0);
}
