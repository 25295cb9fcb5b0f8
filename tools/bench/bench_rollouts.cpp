// Rollout throughput of the garden's equal-weight policy: the physics executor (Box2D, kDefaultSlots slots per
// world) and the model engine (the product MDP), on 1 and 2 threads, for the deterministic and the stochastic
// garden. Each iteration is one runRollouts call with a fresh seed; rollouts_per_s is over wall-clock time.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/physics_executor.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/rollout/model_sampler.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/solve/product_solver.h"

namespace {

using namespace poplar;

/// A scenario planned once: its product and the compiled equal-weight policy.
struct Planned {
    sim::Scenario scenario;
    sim::GardenMdp garden;
    planner::Pdfa pdfa;
    planner::ProductSolver planned;
    planner::Policy policy;
    sim::RolloutPolicy rolloutPolicy;

    explicit Planned(const std::string& file)
        : scenario(sim::loadScenario(std::string(POPLAR_SOURCE_DIR) + "/scenarios/" + file)),
          garden(scenario),
          pdfa(planner::loadPreferences(scenario.preferences)),
          planned(garden.mdp(), pdfa),
          policy(planned.solver.solve(std::vector<double>(pdfa.numClasses(), 1.0 / pdfa.numClasses())).policy),
          rolloutPolicy(planned.product, policy) {}
};

const Planned& planned(std::int64_t stochastic) {
    static const Planned deterministic("garden.yaml"), random("garden-stochastic.yaml");
    return stochastic ? random : deterministic;
}

void runEngine(benchmark::State& state, const sim::RolloutEngine& engine, const planner::Objectives& objectives,
               std::uint64_t rolloutsPerIteration) {
    sim::RolloutOptions options;
    options.rollouts = rolloutsPerIteration;
    options.threads = static_cast<int>(state.range(1));
    std::uint64_t steps = 0;
    for (auto _ : state) {
        const sim::RolloutSummary s = sim::runRollouts(engine, objectives, options);
        steps += s.totalSteps;
        ++options.seed;
    }
    const double rollouts = static_cast<double>(state.iterations()) * double(rolloutsPerIteration);
    state.SetItemsProcessed(static_cast<std::int64_t>(rollouts));
    state.counters["rollouts_per_s"] = benchmark::Counter(rollouts, benchmark::Counter::kIsRate);
    state.counters["steps_per_rollout"] = double(steps) / rollouts;
}

void physicsRollouts(benchmark::State& state) {
    const Planned& p = planned(state.range(0));
    const sim::PhysicsExecutor executor(p.scenario, p.garden, p.planned.product, p.pdfa, p.rolloutPolicy);
    runEngine(state, executor, p.planned.objectives, 2'000);
}

void modelRollouts(benchmark::State& state) {
    const Planned& p = planned(state.range(0));
    const sim::ModelSampler sampler(p.planned.product, p.rolloutPolicy);
    runEngine(state, sampler, p.planned.objectives, 1'000'000);
}

BENCHMARK(physicsRollouts)
    ->ArgNames({"stochastic", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(modelRollouts)
    ->ArgNames({"stochastic", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
