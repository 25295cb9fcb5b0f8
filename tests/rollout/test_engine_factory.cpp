// The engine factory's "model" engine and the default thread count.

#include <algorithm>
#include <catch2/catch.hpp>
#include <thread>

#include "../garden/planned_garden.h"
#include "poplar/base/errors.h"
#include "poplar/rollout/engine_factory.h"
#include "poplar/rollout/model_sampler.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/rollout/threads.h"
#include "rollout_checks.h"

using poplar::sim::EngineFactory;
using poplar::sim::RolloutPolicy;
using poplar::sim::RolloutSummary;
using poplar::test::PlannedGarden;
using poplar::test::rolloutOptions;

TEST_CASE("The engine factory makes the model engine by name and refuses other names", "[rollout]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const RolloutPolicy rp(g.product, g.equalWeights.policy);
    const EngineFactory factory;
    CHECK(factory.engineNames() == std::vector<std::string>{"model"});
    CHECK(factory.hasEngine("model"));
    CHECK_FALSE(factory.hasEngine("physics"));
    // The factory's engine gives the same rollouts as a ModelSampler made directly.
    const auto engine = factory.makeEngine("model", g.product, g.pdfa, rp);
    const poplar::sim::ModelSampler sampler(g.product, rp);
    auto o = rolloutOptions(2000, 2, 128);
    o.keepRecords = true;
    const RolloutSummary a = poplar::sim::runRollouts(*engine, g.objectives, o);
    const RolloutSummary b = poplar::sim::runRollouts(sampler, g.objectives, o);
    CHECK(a.records == b.records);
    CHECK_THROWS_MATCHES(factory.makeEngine("physics", g.product, g.pdfa, rp), poplar::base::InputError,
                         Catch::Message("unknown rollout engine 'physics' (this model has: model)"));
}

TEST_CASE("The default thread count is one per core, at least one", "[rollout]") {
    CHECK(poplar::sim::defaultThreads() == static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    CHECK(poplar::sim::threadsOrDefault(3) == 3);
    CHECK(poplar::sim::threadsOrDefault(0) == poplar::sim::defaultThreads());
}
