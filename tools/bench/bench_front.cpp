// The exact front on the implicit product (docs/benchmarks.md, "Scale (issue 17)"): the garden generated on demand
// (GardenRows), its implicit product and solver built once, then computeFront per iteration on 1 and 2 threads.
// garden_16 is `poplar plan scenarios/garden-16.yaml --front --epsilon 1e-4` without the MDP, product and set-up;
// garden_stochastic is the 5 x 4 garden at the default epsilon. Counters: the core's size, the front's vertices
// and solves, and peak_MB (run one benchmark per process, with --benchmark_filter, to attribute it).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>
#include <string>

#include "poplar/garden/garden_rows.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/product/orders.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/solver.h"

namespace {

using namespace poplar;

planner::ProductOptions productOptions(std::size_t threads) {
    planner::ProductOptions o;
    o.threads = threads;
    return o;
}

/// A garden's implicit product and its solver on `threads` threads.
struct ImplicitGarden {
    sim::Scenario scenario;
    planner::Pdfa pdfa;
    sim::GardenRows rows;
    planner::ProductSpace space;
    planner::Objectives objectives;
    planner::WeightedSolver solver;

    ImplicitGarden(const std::string& path, std::size_t threads)
        : scenario(sim::loadScenario(path)),
          pdfa(planner::loadPreferences(scenario.preferences)),
          rows(scenario),
          space(rows, pdfa, productOptions(threads)),
          objectives(planner::makeObjectives(pdfa)),
          solver(space, objectives, planner::SolverOptions{.threads = threads}) {}
};

double peakMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

void implicitFront(benchmark::State& state, const char* scenario, double epsilon) {
    const std::size_t threads = static_cast<std::size_t>(state.range(0));
    const ImplicitGarden g(std::string(POPLAR_SOURCE_DIR "/scenarios/") + scenario, threads);
    planner::FrontOptions options;
    options.epsilon = epsilon;
    planner::Front front;
    for (auto _ : state) front = planner::computeFront(g.solver, options);
    const planner::SweepSize core = g.solver.sweepSize();
    state.counters["product_states"] = static_cast<double>(g.space.numStates());
    state.counters["core_states"] = static_cast<double>(core.states);
    state.counters["core_entries"] = static_cast<double>(core.entries);
    state.counters["vertices"] = static_cast<double>(front.vertices.size());
    state.counters["solves"] = static_cast<double>(front.solves);
    state.counters["peak_MB"] = peakMb();
}

BENCHMARK_CAPTURE(implicitFront, garden_stochastic, "garden-stochastic.yaml", 1e-6)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(implicitFront, garden_16, "garden-16.yaml", 1e-4)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
