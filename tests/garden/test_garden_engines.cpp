// The garden's engines by name (GardenEngines) and the garden as the regression runner's World (Garden,
// gardenFormat): each made engine rolls out exactly as the engine made directly; the World's MDP is the
// scenario's GardenMdp.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "../rollout/rollout_checks.h"
#include "planned_garden.h"
#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/garden/garden.h"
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

TEST_CASE("gardenFormat reads a garden scenario file as a World with the scenario's MDP", "[engines]") {
    const poplar::sim::WorldFormat format = poplar::sim::gardenFormat();
    CHECK(format.topLevelKey == "garden");
    const std::string file = std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.yaml";
    const auto world = format.read(poplar::base::readTextFile(file), file);
    const PlannedGarden& g = PlannedGarden::deterministic();
    CHECK(world->name() == g.scenario.name);
    CHECK(world->preferences() == g.scenario.preferences);
    CHECK(world->mdp().numStates() == g.garden.mdp().numStates());
    CHECK(world->mdp().model().numTransitions() == g.garden.mdp().model().numTransitions());
    CHECK(world->engineNames() == std::vector<std::string>{"physics", "model"});
    // Its physics engine flies this scenario: the same rollouts as the directly made executor.
    const RolloutPolicy rp(g.product, g.equalWeights.policy);
    const poplar::sim::PhysicsExecutor physics(g.scenario, g.garden, g.product, g.pdfa, rp);
    CHECK(run(*world->makeEngine("physics", g.product, g.pdfa, rp), g).records == run(physics, g).records);
    CHECK_THROWS_AS(format.read("garden: [", file), poplar::base::InputError);
}
