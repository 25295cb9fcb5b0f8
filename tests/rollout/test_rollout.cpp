// The generic rollout machinery, run on the garden's products (tests/garden/planned_garden.h): the compiled
// rollout policy, the model engine and the parallel runner (determinism for any thread count, block size and order;
// replays; agreement with the planner's exact predictions). The physics executor's rollouts are tested in
// tests/garden/test_physics_rollouts.cpp.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "../garden/planned_garden.h"
#include "poplar/base/random.h"
#include "poplar/rollout/model_sampler.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/solve/policy.h"
#include "rollout_checks.h"

using poplar::base::CounterRng;
using poplar::planner::Policy;
using poplar::planner::StateId;
using poplar::sim::ModelSampler;
using poplar::sim::RolloutOptions;
using poplar::sim::RolloutPolicy;
using poplar::sim::RolloutRecord;
using poplar::sim::RolloutSummary;
using poplar::sim::Trajectory;
using poplar::test::differences;
using poplar::test::PlannedGarden;
using poplar::test::requireFrequencies;
using poplar::test::rolloutOptions;
using poplar::test::sameTrajectory;
using poplar::test::uniformPolicy;

TEST_CASE("A deterministic rollout policy plays the chosen row and draws nothing", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::deterministic();
    const Policy& policy = g.equalWeights.policy;
    const RolloutPolicy rp(g.product, policy);
    REQUIRE(rp.numComponents() == 1);
    CHECK_FALSE(rp.randomises());
    CounterRng rng(3, 4), fresh(3, 4);
    CHECK(rp.drawComponent(rng) == 0);
    std::size_t mismatches = 0;
    for (StateId x = 0; x < g.product.model.numStates(); ++x) {
        if (g.product.isGoal(x)) {
            CHECK(rp.choices(0, x).empty());
            continue;
        }
        mismatches += rp.choose(0, x, rng) != policy.chosenRow(x);
    }
    CHECK(mismatches == 0);
    CHECK(rng.next() == fresh.next());  // no draw was made
}

TEST_CASE("A stochastic rollout policy samples its rows with their probabilities", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::deterministic();
    const Policy uniform = uniformPolicy(g.product);
    const RolloutPolicy rp(g.product, uniform);
    CHECK(rp.randomises());
    const StateId x0 = g.product.model.initial();
    const auto choices = rp.choices(0, x0);
    REQUIRE(choices.size() == 6);  // N, S, E, W, T, stop at the start
    CHECK(choices.back().cumulative == 1.0);
    std::vector<std::uint64_t> counts(6, 0);
    CounterRng rng(11, 0);
    constexpr int kDraws = 60'000;
    for (int k = 0; k < kDraws; ++k) ++counts[rp.choose(0, x0, rng) - g.product.model.rowBegin(x0)];
    requireFrequencies(counts, std::vector<double>(6, 1.0 / 6), 4);
}

TEST_CASE("A mixture draws its components with their weights and drops zero weights", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::deterministic();
    const Policy uniform = uniformPolicy(g.product);
    const Policy* policies[] = {&g.equalWeights.policy, &uniform, &g.equalWeights.policy};
    const double weights[] = {1.0, 0.0, 3.0};  // normalised to 1/4, 0, 3/4
    const RolloutPolicy rp(g.product, policies, weights);
    REQUIRE(rp.numComponents() == 2);
    CHECK(rp.componentWeight(0) == Approx(0.25));
    CHECK(rp.componentWeight(1) == Approx(0.75));
    CHECK_FALSE(rp.randomises());  // the uniform component was dropped
    std::vector<std::uint64_t> counts(2, 0);
    for (std::uint64_t i = 0; i < 40'000; ++i) {
        CounterRng rng(5, i);
        ++counts[rp.drawComponent(rng)];
    }
    requireFrequencies(counts, {0.25, 0.75}, 4);
}

TEST_CASE("Model rollouts are bit-identical for any thread count and block size, and replayable", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const Policy uniform = uniformPolicy(g.product);  // randomises the choices as well as the transitions
    const RolloutPolicy rp(g.product, uniform);
    const ModelSampler sampler(g.product, rp);
    auto run = [&](int threads, std::uint64_t block) {
        RolloutOptions o = rolloutOptions(4000, threads, block);
        o.keepRecords = true;
        o.record.trajectory = true;
        return poplar::sim::runRollouts(sampler, g.objectives, o);
    };
    const RolloutSummary base = run(1, 4000);
    for (auto [threads, block] : {std::pair{2, 512}, std::pair{4, 37}, std::pair{2, 1}}) {
        INFO(threads << " threads, blocks of " << block);
        const RolloutSummary other = run(threads, block);
        CHECK(other.classCounts == base.classCounts);
        CHECK(other.objectiveCounts == base.objectiveCounts);
        CHECK(other.totalSteps == base.totalSteps);
        CHECK(differences(base, other) == 0);
    }
    for (std::uint64_t i : {0, 1, 1234, 3999}) {
        Trajectory t;
        CHECK(sampler.sample(7, i, &t) == base.records[i]);
        CHECK(sameTrajectory(t, base.trajectories[i]));
    }
    // The records are consistent with the trajectories: steps = actions, the walk follows the product.
    std::size_t broken = 0;
    for (std::size_t i = 0; i < base.records.size(); ++i) {
        const Trajectory& t = base.trajectories[i];
        broken += t.actions.size() != base.records[i].steps || t.productStates.front() != g.product.model.initial();
        for (std::size_t k = 0; k < t.productStates.size(); ++k)
            broken += g.product.pdfaState[t.productStates[k]] != t.pdfaStates[k];
    }
    CHECK(broken == 0);
    // Another seed gives other rollouts.
    RolloutOptions o = rolloutOptions(4000, 2, 512, 8);
    CHECK(poplar::sim::runRollouts(sampler, g.objectives, o).totalSteps != base.totalSteps);
}

TEST_CASE("Model rollouts reproduce the planner's outcome distribution and expected length", "[rollout]") {
    for (const PlannedGarden* g : {&PlannedGarden::deterministic(), &PlannedGarden::stochastic()}) {
        INFO(g->scenario.name);
        const RolloutPolicy rp(g->product, g->equalWeights.policy);
        const ModelSampler sampler(g->product, rp);
        RolloutOptions o = rolloutOptions(20'000, 2, 512);
        o.keepRecords = true;
        const RolloutSummary s = poplar::sim::runRollouts(sampler, g->objectives, o);
        CHECK(s.offModel == 0);
        requireFrequencies(s.classCounts, g->equalWeights.outcomes, 4);
        // Objective counts are sums of class counts over Z_i; Z4 (every class) is always reached.
        const auto value = g->objectives.valueOf(std::vector<double>(s.classCounts.begin(), s.classCounts.end()));
        for (std::size_t i = 0; i < value.size(); ++i) CHECK(s.objectiveCounts[i] == value[i]);
        CHECK(s.objectiveCounts.back() == 20'000);
        // Expected number of actions = expected visits of non-goal states (the occupation measure).
        const std::vector<double> occupation = poplar::planner::occupationMeasure(g->product, g->equalWeights.policy);
        double expected = 0;
        for (StateId x = 0; x < occupation.size(); ++x)
            if (!g->product.isGoal(x)) expected += occupation[x];
        double sum = 0, squares = 0;
        for (const RolloutRecord& r : s.records) {
            sum += r.steps;
            squares += double(r.steps) * r.steps;
        }
        const double mean = sum / 20'000, sd = std::sqrt(squares / 20'000 - mean * mean);
        CHECK(s.totalSteps == sum);
        CHECK(std::abs(mean - expected) <= 4 * sd / std::sqrt(20'000.0) + 1e-9);
    }
}

TEST_CASE("Model rollouts of a mixture reproduce the mixed outcome distribution", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const auto onlyP2 = g.solver.solve({0, 1, 0, 0});
    const auto onlyP3 = g.solver.solve({0, 0, 1, 0});
    const Policy* policies[] = {&onlyP2.policy, &onlyP3.policy};
    const double weights[] = {0.3, 0.7};
    const RolloutPolicy rp(g.product, policies, weights);
    const ModelSampler sampler(g.product, rp);
    const RolloutSummary s = poplar::sim::runRollouts(sampler, g.objectives, rolloutOptions(20'000, 2, 512));
    std::vector<double> mixed(g.pdfa.numClasses());
    for (std::size_t c = 0; c < mixed.size(); ++c) mixed[c] = 0.3 * onlyP2.outcomes[c] + 0.7 * onlyP3.outcomes[c];
    REQUIRE(std::abs(onlyP2.outcomes[1] - onlyP3.outcomes[1]) > 0.2);  // the components really differ
    requireFrequencies(s.classCounts, mixed, 4);
}
