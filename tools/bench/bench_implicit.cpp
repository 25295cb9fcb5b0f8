// The implicit product on gardens of growing size (docs/benchmarks.md, "Scale"): discovering the garden MDP's
// states (GardenRows: rows generated on demand, never stored), exploring the product (ProductSpace) and the
// solver's set-up (the dominance reduction, reading every product row once from the generated MDP rows), each on 1
// and 2 threads, and one weighted solve. Counters: model sizes, rates and peak_MB (the process's peak resident set
// so far; run one benchmark per process, with --benchmark_filter, to attribute it).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>
#include <vector>

#include "poplar/garden/garden_rows.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/product/orders.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/solver.h"

namespace {

using namespace poplar;

double peakMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

/// A scenario of scenarios/ with its generated MDP, PDFA and objectives.
struct GeneratedGarden {
    sim::Scenario scenario;
    sim::GardenRows rows;
    planner::Pdfa pdfa;
    planner::Objectives objectives;

    explicit GeneratedGarden(const std::string& file)
        : scenario(sim::loadScenario(POPLAR_SOURCE_DIR "/scenarios/" + file)),
          rows(scenario),
          pdfa(planner::loadPreferences(scenario.preferences)),
          objectives(planner::makeObjectives(pdfa)) {}

    planner::ProductSpace space(std::size_t threads) const {
        planner::ProductOptions options;
        options.threads = threads;
        return planner::ProductSpace(rows, pdfa, options);
    }
};

void sizeCounters(benchmark::State& state, const planner::ProductSpace& space) {
    state.counters["mdp_states"] = static_cast<double>(space.reachableMdp().states);
    state.counters["mdp_transitions"] = static_cast<double>(space.reachableMdp().transitions);
    state.counters["product_states"] = space.numStates();
    state.counters["product_transitions"] = static_cast<double>(space.numTransitions());
    state.counters["peak_MB"] = peakMb();
}

/// Product transitions per second of wall-clock time.
benchmark::Counter transitionRate(const planner::ProductSpace& space) {
    return benchmark::Counter(static_cast<double>(space.numTransitions()),
                              benchmark::Counter::kIsIterationInvariantRate);
}

/// The garden MDP's reachable states, discovered (no rows stored) on range(0) threads.
void gardenRows(benchmark::State& state, const std::string& file) {
    const sim::Scenario scenario = sim::loadScenario(POPLAR_SOURCE_DIR "/scenarios/" + file);
    const auto threads = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(sim::GardenRows(scenario, UINT64_MAX, threads).numStates());
    state.counters["peak_MB"] = peakMb();
}

/// The product's reachable states explored level by level on range(0) threads.
void productSpace(benchmark::State& state, const std::string& file) {
    const GeneratedGarden g(file);
    const auto threads = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(g.space(threads).numStates());
    const planner::ProductSpace space = g.space(1);
    sizeCounters(state, space);
    state.counters["transitions_per_s"] = transitionRate(space);
}

/// The weighted solver's set-up on the implicit product (the dominance reduction) on range(0) threads.
void solverSetup(benchmark::State& state, const std::string& file) {
    const GeneratedGarden g(file);
    const planner::ProductSpace space = g.space(2);
    planner::SolverOptions options;
    options.threads = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(planner::WeightedSolver(space, g.objectives, options).sweepSize());
    sizeCounters(state, space);
    state.counters["transitions_per_s"] = transitionRate(space);
}

/// One equal-weight solve after the set-up.
void weightedSolve(benchmark::State& state, const std::string& file) {
    const GeneratedGarden g(file);
    const planner::ProductSpace space = g.space(2);
    const planner::WeightedSolver solver(space, g.objectives);
    const std::vector<double> equal(g.objectives.size(), 1.0 / static_cast<double>(g.objectives.size()));
    for (auto _ : state) benchmark::DoNotOptimize(solver.solve(equal));
    sizeCounters(state, space);
}

const std::string kStochastic = "garden-stochastic.yaml", k16 = "garden-16.yaml", k32 = "garden-32.yaml";

BENCHMARK_CAPTURE(gardenRows, garden_stochastic, kStochastic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(gardenRows, garden_16, k16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(gardenRows, garden_32, k32)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(productSpace, garden_stochastic, kStochastic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(productSpace, garden_16, k16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(productSpace, garden_32, k32)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(solverSetup, garden_stochastic, kStochastic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(solverSetup, garden_16, k16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(solverSetup, garden_32, k32)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(weightedSolve, garden_stochastic, kStochastic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, garden_16, k16)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, garden_32, k32)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
