// Planner throughput on one thread (docs/benchmarks.md, "Planner"): garden MDP build, product build, one
// weighted solve, the paper's 100 random-weight policies and the exact convex front, on the garden (both
// variants) and on a random layered model with over a million product transitions. Counters: model sizes,
// rates, and peak_MB, the process's peak resident set so far (getrusage; run one benchmark per process, with
// --benchmark_filter, to attribute it).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "layered_model.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/product/orders.h"
#include "poplar/product/product.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/product_solver.h"
#include "poplar/solve/solver.h"

namespace {

using namespace poplar;

enum class Model { kGarden, kGardenStochastic, kLayered };

const char* scenarioPath(Model m) {
    return m == Model::kGarden ? POPLAR_SOURCE_DIR "/scenarios/garden.yaml"
                               : POPLAR_SOURCE_DIR "/scenarios/garden-stochastic.yaml";
}

/// An MDP and its PDFA; the garden's MDP is owned by its GardenMdp.
struct Problem {
    std::unique_ptr<sim::GardenMdp> garden;
    std::unique_ptr<planner::LabeledMdp> layered;
    std::unique_ptr<planner::Pdfa> pdfa;

    explicit Problem(Model m) {
        if (m == Model::kLayered) {
            layered = std::make_unique<planner::LabeledMdp>(bench::makeLayeredMdp({}));
            pdfa = std::make_unique<planner::Pdfa>(bench::makeLayeredPdfa());
            return;
        }
        const sim::Scenario scenario = sim::loadScenario(scenarioPath(m));
        garden = std::make_unique<sim::GardenMdp>(scenario);
        pdfa = std::make_unique<planner::Pdfa>(planner::loadPreferences(scenario.preferences));
    }
    const planner::LabeledMdp& mdp() const { return garden ? garden->mdp() : *layered; }
};

/// A problem with its product and a one-thread solver.
struct Solved {
    Problem problem;
    planner::ProductSolver planned;

    explicit Solved(Model m)
        : problem(m),
          planned(problem.mdp(), *problem.pdfa, planner::StochasticOrder::weak, planner::SolverOptions{.threads = 1}) {}
};

double peakMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

void sizeCounters(benchmark::State& state, const planner::Product& product) {
    state.counters["product_states"] = product.model.numStates();
    state.counters["product_transitions"] = static_cast<double>(product.model.numTransitions());
    state.counters["peak_MB"] = peakMb();
}

/// Seconds per million product transitions of one iteration (shown as e.g. "3.1m" = 3.1 ms).
benchmark::Counter perMillionTransitions(const benchmark::State& state, const planner::Product& product) {
    return benchmark::Counter(static_cast<double>(state.iterations()) * product.model.numTransitions() / 1e6,
                              benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void mdpBuild(benchmark::State& state, Model m) {
    const sim::Scenario scenario = sim::loadScenario(scenarioPath(m));
    std::size_t transitions = 0;
    for (auto _ : state) {
        const sim::GardenMdp garden(scenario);
        transitions = garden.mdp().model().numTransitions();
        benchmark::DoNotOptimize(transitions);
    }
    state.counters["mdp_transitions"] = static_cast<double>(transitions);
    state.counters["transitions_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * transitions, benchmark::Counter::kIsRate);
    state.counters["peak_MB"] = peakMb();
}

void productBuild(benchmark::State& state, Model m) {
    const Problem problem(m);
    planner::Product product;
    for (auto _ : state) {
        product = planner::buildProduct(problem.mdp(), *problem.pdfa);
        benchmark::DoNotOptimize(product.model.numTransitions());
    }
    sizeCounters(state, product);
    state.counters["mdp_states"] = problem.mdp().numStates();
    state.counters["mdp_transitions"] = static_cast<double>(problem.mdp().model().numTransitions());
    state.counters["transitions_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * product.model.numTransitions(), benchmark::Counter::kIsRate);
}

/// Solver set-up: the topological order and the dominance reduction (the core every later sweep visits).
void solverSetup(benchmark::State& state, Model m) {
    const Solved s(m);
    planner::SweepSize size;
    for (auto _ : state) {
        const planner::WeightedSolver solver(s.planned.product, s.planned.objectives,
                                             planner::SolverOptions{.threads = 1});
        size = solver.sweepSize();
        benchmark::DoNotOptimize(size);
    }
    sizeCounters(state, s.planned.product);
    state.counters["core_states"] = static_cast<double>(size.states);
    state.counters["core_rows"] = static_cast<double>(size.rows);
    state.counters["core_entries"] = static_cast<double>(size.entries);
    state.counters["s_per_M_transitions"] = perMillionTransitions(state, s.planned.product);
}

void weightedSolve(benchmark::State& state, Model m) {
    const Solved s(m);
    const std::vector<double> equal(s.planned.objectives.size(), 1.0 / double(s.planned.objectives.size()));
    for (auto _ : state) benchmark::DoNotOptimize(s.planned.solver.solve(equal));
    sizeCounters(state, s.planned.product);
    state.counters["s_per_M_transitions"] = perMillionTransitions(state, s.planned.product);
}

void randomPolicies(benchmark::State& state, Model m) {
    const Solved s(m);
    for (auto _ : state) benchmark::DoNotOptimize(planner::solveRandomWeights(s.planned.solver, 100, 1));
    sizeCounters(state, s.planned.product);
}

/// The exact front from a fresh solver: its set-up (the reduction) counts. `reduce` off sweeps the whole product.
void exactFront(benchmark::State& state, Model m, bool reduce) {
    const Solved s(m);
    planner::Front front;
    for (auto _ : state) {
        const planner::WeightedSolver solver(s.planned.product, s.planned.objectives,
                                             planner::SolverOptions{.threads = 1, .dominanceReduction = reduce});
        front = planner::computeFront(solver);
    }
    sizeCounters(state, s.planned.product);
    state.counters["vertices"] = static_cast<double>(front.vertices.size());
    state.counters["free_objectives"] = static_cast<double>(front.freeObjectives.size());
    state.counters["solves"] = static_cast<double>(front.solves);
}

/// Best (min) and worst (max) over --benchmark_repetitions, next to Google Benchmark's mean, median and stddev.
void spread(benchmark::internal::Benchmark* b) {
    b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
    b->ComputeStatistics("max", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); });
}

BENCHMARK_CAPTURE(mdpBuild, garden, Model::kGarden)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(mdpBuild, garden_stochastic, Model::kGardenStochastic)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(productBuild, garden, Model::kGarden)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(productBuild, garden_stochastic, Model::kGardenStochastic)
    ->Unit(benchmark::kMillisecond)
    ->Apply(spread);
BENCHMARK_CAPTURE(productBuild, layered, Model::kLayered)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(solverSetup, garden, Model::kGarden)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(solverSetup, garden_stochastic, Model::kGardenStochastic)
    ->Unit(benchmark::kMillisecond)
    ->Apply(spread);
BENCHMARK_CAPTURE(solverSetup, layered, Model::kLayered)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(weightedSolve, garden, Model::kGarden)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(weightedSolve, garden_stochastic, Model::kGardenStochastic)
    ->Unit(benchmark::kMillisecond)
    ->Apply(spread);
BENCHMARK_CAPTURE(weightedSolve, layered, Model::kLayered)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(randomPolicies, garden, Model::kGarden)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(randomPolicies, garden_stochastic, Model::kGardenStochastic)
    ->Unit(benchmark::kMillisecond)
    ->Apply(spread);
BENCHMARK_CAPTURE(randomPolicies, layered, Model::kLayered)->Unit(benchmark::kMillisecond)->Apply(spread);
BENCHMARK_CAPTURE(exactFront, garden, Model::kGarden, true)->Unit(benchmark::kSecond)->Iterations(1)->Apply(spread);
BENCHMARK_CAPTURE(exactFront, garden_stochastic, Model::kGardenStochastic, true)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Apply(spread);
BENCHMARK_CAPTURE(exactFront, layered, Model::kLayered, true)->Unit(benchmark::kSecond)->Iterations(1)->Apply(spread);
BENCHMARK_CAPTURE(exactFront, garden_stochastic_unreduced, Model::kGardenStochastic, false)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Apply(spread);

}  // namespace

BENCHMARK_MAIN();
