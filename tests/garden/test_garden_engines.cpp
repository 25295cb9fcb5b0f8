// The garden's engines by name (GardenEngines): each made engine rolls out exactly as the engine made directly.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "../rollout/rollout_checks.h"
#include "planned_garden.h"
#include "poplar/base/errors.h"
#include "poplar/garden/garden_engines.h"
#include "poplar/garden/physics_executor.h"
#include "poplar/rollout/model_sampler.h"
#include "poplar/rollout/rollout_policy.h"

using poplar::sim::GardenEngines;
using poplar::sim::RolloutPolicy;
using poplar::sim::RolloutSummary;
using poplar::test::PlannedGarden;
using poplar::test::rolloutOptions;

namespace {

RolloutSummary run(const poplar::sim::RolloutEngine& engine, const PlannedGarden& g) {
    auto o = rolloutOptions(300, 2, 64);
    o.keepRecords = true;
    return poplar::sim::runRollouts(engine, g.objectives, o);
}

}  // namespace

TEST_CASE("The garden's engines by name roll out as the engines made directly", "[engines]") {
    const PlannedGarden& g = PlannedGarden::stochastic();
    const RolloutPolicy rp(g.product, g.equalWeights.policy);
    const poplar::sim::ExecutorOptions options{.slots = 3, .flight = {}};
    const GardenEngines engines(g.scenario, g.garden, options);
    CHECK(engines.engineNames() == std::vector<std::string>{"physics", "model"});
    const poplar::sim::PhysicsExecutor physics(g.scenario, g.garden, g.product, g.pdfa, rp, options);
    CHECK(run(*engines.makeEngine("physics", g.product, g.pdfa, rp), g).records == run(physics, g).records);
    const poplar::sim::ModelSampler model(g.product, rp);
    CHECK(run(*engines.makeEngine("model", g.product, g.pdfa, rp), g).records == run(model, g).records);
    CHECK_THROWS_MATCHES(engines.makeEngine("warp", g.product, g.pdfa, rp), poplar::base::InputError,
                         Catch::Message("unknown rollout engine 'warp' (this model has: physics, model)"));
}
