// Formula -> DFA against the recursive evaluator of ltlf_reference.h, and the DFAs' minimality by brute force.

#include <array>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "ltlf_reference.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/ltlf_parser.h"
#include "poplar/prefs/progression.h"

using poplar::base::CounterRng;
using poplar::planner::Alphabet;
using poplar::planner::Dfa;
using poplar::planner::FormulaSource;
using poplar::planner::FormulaStore;
using poplar::planner::ltlfToDfa;
using poplar::planner::parseLtlf;
using poplar::planner::Symbol;
using poplar::planner::UnknownPropositions;
using prefs_test::Ltl;
using prefs_test::Trace;

namespace {

Dfa compile(const std::string& text, std::vector<std::string> props, const std::vector<Symbol>& labels) {
    FormulaStore store;
    const auto f = parseLtlf(text, store, props, UnknownPropositions::kReject, FormulaSource{});
    return ltlfToDfa(store, f, labels, {});
}

bool accepts(const Dfa& dfa, const Trace& labelIndices) { return dfa.output[dfa.run(labelIndices)] == 1; }

Trace asLabels(const Trace& labelIndices, const std::vector<Symbol>& labels) {
    Trace w;
    for (auto k : labelIndices) w.push_back(labels[k]);
    return w;
}

// Every state reachable; no two states with the same output on every word (on every non-empty word when one of
// them is an initial state that nothing enters).
void checkMinimal(const Dfa& dfa) {
    const auto n = dfa.numStates();
    std::vector<bool> reached(n, false);
    std::vector<std::uint32_t> queue{0};
    reached[0] = true;
    bool entered = false;
    for (std::size_t i = 0; i < queue.size(); ++i)
        for (std::uint32_t k = 0; k < dfa.numLabels; ++k) {
            const auto t = dfa.step(queue[i], k);
            entered = entered || t == 0;
            if (!reached[t]) queue.push_back(t);
            reached[t] = true;
        }
    CHECK(queue.size() == n);
    auto step = [&](std::uint32_t s, std::uint32_t k) { return dfa.step(s, k); };
    auto output = [&](std::uint32_t s) { return dfa.output[s]; };
    for (std::uint32_t p = 0; p < n; ++p)
        for (std::uint32_t q = p + 1; q < n; ++q)
            CHECK(prefs_test::distinguishable(p, q, n, dfa.numLabels, p == 0 && !entered, step, output));
}

}  // namespace

TEST_CASE("formula DFAs agree with the recursive evaluator on every trace up to length 6") {
    const std::vector<std::string> props = {"a", "b"};
    const std::vector<Symbol> labels = Alphabet().labels(props, {});  // {}, {a}, {b}, {a, b}
    std::array<int, Ltl::kNumKinds> seen{};
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
        CounterRng rng(seed, 14);
        const auto formula = prefs_test::randomLtl(rng, 1 + static_cast<int>(seed % 4), 2);
        auto count = [&](auto&& self, const Ltl& f) -> void {
            ++seen[f.kind];
            if (f.a) self(self, *f.a);
            if (f.b) self(self, *f.b);
        };
        count(count, *formula);
        const std::string text = prefs_test::render(*formula, rng, props);
        INFO("seed " << seed << ": " << text);
        const Dfa dfa = compile(text, props, labels);
        std::size_t mismatches = 0;
        prefs_test::forEachTrace(4, 6, [&](const Trace& w) {
            if (accepts(dfa, w) != formula->holds(asLabels(w, labels))) ++mismatches;
        });
        CHECK(mismatches == 0);
        for (int t = 0; t < 40; ++t) {
            Trace w(7 + rng.below(30));
            for (auto& k : w) k = static_cast<std::uint32_t>(rng.below(4));
            CHECK(accepts(dfa, w) == formula->holds(asLabels(w, labels)));
        }
        if (dfa.numStates() <= 40) checkMinimal(dfa);
    }
    for (int kind = 0; kind < Ltl::kNumKinds; ++kind) {
        INFO("formula kind " << kind);
        CHECK(seen[kind] >= 20);
    }
}

TEST_CASE("formula DFAs over the singleton alphabet of three propositions") {
    const std::vector<std::string> props = {"a", "b", "c"};
    const std::vector<Symbol> labels = Alphabet::singletons().labels(props, {});
    REQUIRE(labels == std::vector<Symbol>{0, 1, 2, 4});
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        CounterRng rng(seed, 15);
        const auto formula = prefs_test::randomLtl(rng, 3, 3);
        const std::string text = prefs_test::render(*formula, rng, props);
        INFO("seed " << seed << ": " << text);
        const Dfa dfa = compile(text, props, labels);
        std::size_t mismatches = 0;
        prefs_test::forEachTrace(4, 5, [&](const Trace& w) {
            if (accepts(dfa, w) != formula->holds(asLabels(w, labels))) ++mismatches;
        });
        CHECK(mismatches == 0);
        if (dfa.numStates() <= 40) checkMinimal(dfa);
    }
}

TEST_CASE("hand-counted minimal DFA sizes") {
    const std::vector<std::string> props = {"a", "b"};
    const std::vector<Symbol> labels = Alphabet().labels(props, {});
    // F a: waiting, seen a. G a: fine so far, violated. a U b: waiting, done, failed.
    CHECK(compile("F a", props, labels).numStates() == 2);
    CHECK(compile("G a", props, labels).numStates() == 2);
    CHECK(compile("a U b", props, labels).numStates() == 3);
    // true, and formulas equal to it on non-empty traces (the empty trace is a don't-care): one state.
    CHECK(compile("true", props, labels).numStates() == 1);
    CHECK(compile("F true", props, labels).numStates() == 1);
    CHECK(compile("a | !a", props, labels).numStates() == 1);
    // X a: start, after one step (rejecting: no next step yet), accepted, rejected for good.
    CHECK(compile("X a", props, labels).numStates() == 4);
    // WX a: start, after one step (accepting: the trace may end), then accepted or rejected for good.
    CHECK(compile("WX a", props, labels).numStates() == 4);
    // last: true exactly at the end of a trace of length 1.
    const Dfa last = compile("last", props, labels);
    CHECK(accepts(last, {0}));
    CHECK_FALSE(accepts(last, {0, 0}));
}

TEST_CASE("X and WX differ only at the end of a trace (docs/preferences.md)") {
    const std::vector<std::string> props = {"a"};
    const std::vector<Symbol> labels = Alphabet().labels(props, {});  // {} = 0, {a} = 1
    const Dfa x = compile("X a", props, labels), wx = compile("WX a", props, labels);
    const Dfa more = compile("X true", props, labels), last = compile("WX false", props, labels);
    // {a}: no next step.
    CHECK_FALSE(accepts(x, {1}));
    CHECK(accepts(wx, {1}));
    CHECK_FALSE(accepts(more, {1}));
    CHECK(accepts(last, {1}));
    // {}; {a}: a holds at the next step.
    CHECK(accepts(x, {0, 1}));
    CHECK(accepts(wx, {0, 1}));
    CHECK(accepts(more, {0, 1}));
    CHECK_FALSE(accepts(last, {0, 1}));
    // {a}; {}: it does not.
    CHECK_FALSE(accepts(x, {1, 0}));
    CHECK_FALSE(accepts(wx, {1, 0}));
}
