// Cyclic gardens against acyclic ones (docs/benchmarks.md, "Cyclic gardens"): one weighted solve (equal weights)
// and the front at epsilon 1e-3 on the charger garden (interval iteration) and on acyclic gardens of similar
// size (one backward sweep), and how the interval iteration's cost grows with 1 / bee.failure. Counters: model
// sizes, interval-iteration sweeps, vertices and solves of the front.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "poplar/garden/garden.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/product_solver.h"

namespace {

using namespace poplar;

/// A scenario of scenarios/ with its garden MDP, product and a one-thread solver; `failure` < 0 keeps the file's.
struct Solved {
    sim::Garden world;
    planner::Pdfa pdfa;
    planner::ProductSolver planned;

    Solved(const std::string& file, double failure)
        : world(withFailure(sim::loadScenario(POPLAR_SOURCE_DIR "/scenarios/" + file), failure)),
          pdfa(planner::loadPreferences(world.preferences())),
          planned(world.mdp(), pdfa, planner::StochasticOrder::weak, planner::SolverOptions{.threads = 1}) {}

    static sim::Scenario withFailure(sim::Scenario s, double failure) {
        if (failure >= 0) s.failure = failure;
        return s;
    }
};

void sizeCounters(benchmark::State& state, const Solved& s) {
    state.counters["product_states"] = s.planned.product.model.numStates();
    state.counters["product_transitions"] = static_cast<double>(s.planned.product.model.numTransitions());
    state.counters["cyclic"] = s.planned.solver.acyclic() ? 0 : 1;
}

/// One equal-weight solve; the argument, in thousandths, sets bee.failure (0: the file's).
void weightedSolve(benchmark::State& state, const std::string& file) {
    const double failure = state.range(0) > 0 ? static_cast<double>(state.range(0)) / 1000.0 : -1.0;
    const Solved s(file, failure);
    const std::vector<double> equal(s.planned.objectives.size(),
                                    1.0 / static_cast<double>(s.planned.objectives.size()));
    planner::WeightedResult r;
    for (auto _ : state) r = s.planned.solver.solve(equal);
    sizeCounters(state, s);
    state.counters["failure"] = s.world.scenario().failure;
    state.counters["sweeps"] = static_cast<double>(r.iterations);
}

/// The front at epsilon 1e-3 with the given solver.
void front(benchmark::State& state, const std::string& file) {
    const Solved s(file, -1.0);
    planner::FrontOptions options;
    options.epsilon = 1e-3;
    planner::Front f;
    for (auto _ : state) f = planner::computeFront(s.planned.solver, options);
    sizeCounters(state, s);
    state.counters["vertices"] = static_cast<double>(f.vertices.size());
    state.counters["solves"] = static_cast<double>(f.solves);
}

BENCHMARK_CAPTURE(weightedSolve, charger, std::string("garden-charger.yaml"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, charger_failure, std::string("garden-charger.yaml"))
    ->Arg(100)
    ->Arg(50)
    ->Arg(20)
    ->Arg(10)
    ->Arg(5)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, world, std::string("garden-world.yaml"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, hedge_acyclic, std::string("garden-hedge.yaml"))
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(weightedSolve, paper_acyclic, std::string("garden.yaml"))->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(front, charger, std::string("garden-charger.yaml"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(front, world, std::string("garden-world.yaml"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(front, hedge_acyclic, std::string("garden-hedge.yaml"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(front, paper_acyclic, std::string("garden.yaml"))->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
