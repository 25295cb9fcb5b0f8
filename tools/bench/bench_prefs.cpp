// PrefLTLf -> PDFA compile times (docs/benchmarks.md, "Preferences"): the garden's specification, and random
// specifications at the size where the authors' tool mostly fails: 15 formulas over 3 propositions (random trees
// of 5 nodes, distinct languages) with a random partial order (each pair i < j ordered i >= j with probability
// 0.5, then closed transitively, every closed pair stated, as the authors' benchmark suite does), one benchmark
// per seed. Counters: sizes (the full Cartesian product of the formula DFAs and its reachable part), the share of each
// compile step, and peak_MB, the process's peak resident set so far (getrusage; run one benchmark per process, with
// --benchmark_filter, to attribute it).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <string>
#include <vector>

#include "poplar/base/random.h"
#include "poplar/io/preferences.h"
#include "poplar/prefs/ltlf_parser.h"
#include "poplar/prefs/prefs_compiler.h"
#include "poplar/prefs/progression.h"

namespace {

using namespace poplar;
using planner::PrefSpec;

double peakMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

/// A random formula tree of `nodes` nodes over a, b, c, written out with full parentheses.
std::string randomFormula(base::CounterRng& rng, int nodes) {
    static const char* const kProps[] = {"a", "b", "c"};
    static const char* const kUnary[] = {"!", "X ", "F ", "G "};
    static const char* const kBinary[] = {" & ", " | ", " -> ", " <-> ", " U ", " R "};
    if (nodes <= 1) return kProps[rng.below(3)];
    if (nodes == 2 || rng.below(2) == 0)
        return std::string(kUnary[rng.below(4)]) + "(" + randomFormula(rng, nodes - 1) + ")";
    const int left = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(nodes - 2)));
    return "(" + randomFormula(rng, left) + kBinary[rng.below(6)] + randomFormula(rng, nodes - 1 - left) + ")";
}

/// The specification of `seed`: formulas of pairwise different languages (over the powerset of a, b, c).
PrefSpec randomSpec(std::uint64_t seed) {
    constexpr std::size_t kFormulas = 15;
    base::CounterRng rng(seed, 1414);
    PrefSpec spec;
    spec.source = "random-" + std::to_string(seed);
    spec.propositions = {"a", "b", "c"};
    const auto labels = spec.alphabet.labels(spec.propositions, {});
    std::vector<planner::Dfa> dfas;
    while (spec.formulas.size() < kFormulas) {
        const std::string text = randomFormula(rng, 5);
        planner::FormulaStore store;
        std::vector<std::string> props = spec.propositions;
        const auto f = planner::parseLtlf(text, store, props, planner::UnknownPropositions::kReject, {});
        planner::Dfa dfa = planner::ltlfToDfa(store, f, labels, {});
        bool seen = false;
        for (const auto& other : dfas) seen = seen || planner::sameOnNonEmptyWords(other, dfa);
        if (seen) continue;
        dfas.push_back(std::move(dfa));
        const int line = static_cast<int>(spec.formulas.size()) + 1;
        spec.formulas.push_back({"f" + std::to_string(line - 1), text, "", line, 0});
    }
    std::vector<std::vector<bool>> order(kFormulas, std::vector<bool>(kFormulas, false));
    for (std::size_t i = 0; i < kFormulas; ++i)
        for (std::size_t j = i + 1; j < kFormulas; ++j) order[i][j] = rng.uniform() < 0.5;
    for (std::size_t k = 0; k < kFormulas; ++k)
        for (std::size_t i = 0; i < kFormulas; ++i)
            for (std::size_t j = 0; j < kFormulas; ++j) order[i][j] = order[i][j] || (order[i][k] && order[k][j]);
    for (std::size_t i = 0; i < kFormulas; ++i)
        for (std::size_t j = 0; j < kFormulas; ++j)
            if (order[i][j])
                spec.preferences.push_back(
                    {planner::PrefOp::kWeak, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), 0});
    return spec;
}

/// Sizes of the last compile; the steps' shares of the time summed over all iterations.
void compileCounters(benchmark::State& state, const planner::CompiledPrefs& c, const planner::PrefsTimings& sum) {
    const double total = sum.formulas + sum.product + sum.classes + sum.minimise;
    double cartesian = 1;  // the full product of the formula DFAs, which the authors' tool enumerates
    for (const auto& f : c.formulas) cartesian *= f.dfa.numStates();
    state.counters["cartesian_states"] = cartesian;
    state.counters["product_states"] = static_cast<double>(c.productStates);
    state.counters["pdfa_states"] = c.pdfa.numStates();
    state.counters["classes"] = c.pdfa.numClasses();
    state.counters["formulas_pct"] = 100 * sum.formulas / total;
    state.counters["product_pct"] = 100 * sum.product / total;
    state.counters["classes_pct"] = 100 * sum.classes / total;
    state.counters["minimise_pct"] = 100 * sum.minimise / total;
    state.counters["peak_MB"] = peakMb();
}

/// Compiles `spec` once per iteration.
void compileLoop(benchmark::State& state, const PrefSpec& spec) {
    planner::PrefsTimings sum;
    for (auto _ : state) {
        try {
            auto compiled = planner::compilePrefs(spec);
            sum.formulas += compiled.timings.formulas;
            sum.product += compiled.timings.product;
            sum.classes += compiled.timings.classes;
            sum.minimise += compiled.timings.minimise;
            state.PauseTiming();
            compileCounters(state, compiled, sum);
            state.ResumeTiming();
        } catch (const base::InputError& e) {  // e.g. more outcome classes than a PDFA holds
            state.SkipWithError(e.what());
            break;
        }
    }
}

/// The garden's four goals (scenarios/garden.prefs.yaml), read once.
void compileGarden(benchmark::State& state) {
    compileLoop(state, planner::loadPrefSpec(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.prefs.yaml"));
}
BENCHMARK(compileGarden)->Unit(benchmark::kMillisecond);

void compileRandom(benchmark::State& state) {
    compileLoop(state, randomSpec(static_cast<std::uint64_t>(state.range(0))));
}
BENCHMARK(compileRandom)->DenseRange(0, 19)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
