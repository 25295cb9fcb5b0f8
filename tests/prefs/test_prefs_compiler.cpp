// The compiler's handling of completeness, merged formulas, contradictions and limits.

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "poplar/prefs/limits.h"
#include "poplar/prefs/prefs_compiler.h"
#include "spec_builder.h"

using Catch::Contains;
using poplar::base::LimitError;
using poplar::planner::Alphabet;
using poplar::planner::compilePrefs;
using poplar::planner::Completeness;
using poplar::planner::kMaxPrefFormulas;
using poplar::planner::kMaxPrefPropositions;
using prefs_test::compileError;
using prefs_test::specOf;

TEST_CASE("completion: minimal puts !(f0 | f1) below every formula, incomparable beside them") {
    // fa = F a > fb = F b. Outcomes: {fa}, {fb}, {fa, fb} and, for traces without a or b, the completion.
    auto spec = specOf({"a", "b"}, {{"fa", "F a"}, {"fb", "F b"}}, {{"fa", ">", "fb"}});
    SECTION("minimal (the default)") {
        const auto c = compilePrefs(spec);
        REQUIRE(c.formulas.size() == 3);
        CHECK(c.formulas[2].name == "completion");
        CHECK(c.formulas[2].text == "!(fa | fb)");
        // G(!a & !b): two states, waiting and failed.
        CHECK(c.formulas[2].dfa.numStates() == 2);
        // MaxAE: {fa, fb} compares as {fa}. Classes fa > fb > completion, each a state; the initial state is
        // the completion's (no a, no b yet).
        CHECK(c.pdfa.classNames() == std::vector<std::string>{"fa", "fb", "completion"});
        CHECK(c.pdfa.numStates() == 3);
        CHECK(c.pdfa.better(0, 1));
        CHECK(c.pdfa.better(1, 2));
        CHECK_THAT(c.notes.at(0), Contains("added completion = !(fa | fb), below every formula"));
    }
    SECTION("incomparable") {
        spec.complete = Completeness::kIncomparable;
        const auto c = compilePrefs(spec);
        // Classes best first, ties in the formulas' order: fa and the completion (formula 3) have nothing above
        // them, fb has fa.
        CHECK(c.pdfa.classNames() == std::vector<std::string>{"fa", "completion", "fb"});
        CHECK(c.pdfa.spec().better == std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 2}});
    }
    SECTION("none") {
        spec.complete = Completeness::kNone;
        spec.completeLine = 9;
        CHECK(compileError(spec) ==
              "test.prefs.yaml:9: complete: the formulas do not cover every trace: the trace {} (--trace \"\") "
              "satisfies none of them; add a formula, or use complete: minimal or incomparable to add the "
              "completion formula !(fa | fb)");
    }
    SECTION("a formula named completion") {
        spec = specOf({"a", "b"}, {{"completion", "F a"}, {"fb", "F b"}}, {{"completion", ">", "fb"}});
        CHECK(compilePrefs(spec).formulas[2].name == "completion_2");
    }
}

TEST_CASE("formulas with one language are merged, with a note") {
    const auto spec =
        specOf({"a", "b"}, {{"f1", "F a"}, {"f2", "G b"}, {"f3", "true U a"}}, {{"f1", ">", "f2"}, {"f3", ">=", "f2"}});
    const auto c = compilePrefs(spec);
    CHECK(c.formulas[2].sameAs == 0);
    REQUIRE(c.notes.size() == 2);  // the merge and the completion
    CHECK(c.notes[0] == "f3 (line 3) has the same language as f1 (line 1); merged into f1");
    for (const auto& outcomes : c.pdfa.spec().classOutcomes)  // outcomes leave merged formulas out
        for (const auto& o : outcomes) CHECK(std::find(o.begin(), o.end(), "f3") == o.end());
    CHECK(compileError(specOf({"a"}, {{"f1", "F a"}, {"f2", "!G !a"}}, {{"f1", ">", "f2"}})) ==
          "test.prefs.yaml:100: preferences: f1 > f2 (line 100; f2 has the same language as f1): formulas of one "
          "language are merged, so they cannot be strictly ordered");
    // A contradiction through a merged formula says so.
    CHECK(compileError(specOf({"a", "b"}, {{"f1", "F a"}, {"f2", "G b"}, {"f3", "!G !a"}},
                              {{"f1", ">", "f2"}, {"f2", ">", "f3"}})) ==
          "test.prefs.yaml:100: preferences: contradictory preferences: f1 > f2 (line 100), but f2 > f3 (line 101; "
          "f3 has the same language as f1) (a strict preference cannot lie on a cycle)");
}

TEST_CASE("contradictory preferences name the formulas and the lines") {
    const std::vector<std::pair<std::string, std::string>> formulas = {
        {"f1", "F a"}, {"f2", "G b"}, {"f3", "a U b"}, {"f4", "X a"}};
    CHECK(compileError(specOf({"a", "b"}, formulas, {{"f1", ">", "f2"}, {"f2", ">", "f3"}, {"f3", ">=", "f1"}})) ==
          "test.prefs.yaml:100: preferences: contradictory preferences: f1 > f2 (line 100), but f2 is at least as "
          "good as f1 by f2 > f3 (line 101), f3 >= f1 (line 102) (a strict preference cannot lie on a cycle)");
    CHECK(compileError(specOf({"a", "b"}, formulas, {{"f1", "~", "f2"}, {"f2", ">", "f1"}})) ==
          "test.prefs.yaml:101: preferences: contradictory preferences: f2 > f1 (line 101), but f1 ~ f2 (line 100) "
          "(a pair cannot be both strictly preferred and indifferent)");
    CHECK(compileError(specOf({"a", "b"}, formulas, {{"f1", ">", "f3"}, {"f3", ">=", "f2"}, {"f1", "<>", "f2"}})) ==
          "test.prefs.yaml:102: preferences: contradictory preferences: f1 <> f2 (line 102), but f1 is at least as "
          "good as f2 by f1 > f3 (line 100), f3 >= f2 (line 101) (incomparable formulas cannot be ordered)");
    CHECK(compileError(specOf({"a", "b"}, formulas, {{"f4", "<>", "f4"}})) ==
          "test.prefs.yaml:100: preferences: 'f4 <> f4 (line 100)': a formula cannot be incomparable with itself");
    CHECK(compileError(specOf({"a", "b"}, formulas, {{"f4", ">", "f4"}})) ==
          "test.prefs.yaml:100: preferences: 'f4 > f4 (line 100)': a formula cannot be strictly better than itself");
}

TEST_CASE("bad formulas and propositions") {
    CHECK(compileError(specOf({"a"}, {{"f1", "F a"}, {"f2", "G (b"}}, {})) ==
          "test.prefs.yaml:2: formulas.f2: column 4: unknown proposition 'b'");
    CHECK(compileError(specOf({"a", "Bad"}, {{"f1", "F a"}}, {})) ==
          "test.prefs.yaml: propositions: 'Bad' is not a proposition name ([a-z_][A-Za-z0-9_]*, other than true, "
          "false and last)");
    CHECK(compileError(specOf({"a", "a"}, {{"f1", "F a"}}, {})) ==
          "test.prefs.yaml: propositions: proposition 'a' is listed twice");
    auto spec = specOf({"a", "b"}, {{"f1", "F a"}}, {});
    spec.alphabet = Alphabet::explicitLabels({{"a"}, {"c"}}, {7, 8});
    CHECK(compileError(spec) == "test.prefs.yaml:8: alphabet: label 2: unknown proposition 'c'");
    spec.alphabet = Alphabet::explicitLabels({{"a"}, {"a"}}, {7, 8});
    CHECK(compileError(spec) == "test.prefs.yaml:8: alphabet: label 2 {a} is listed twice");
}

TEST_CASE("more formulas or propositions than the limits is a LimitError") {
    std::vector<std::string> props;
    for (std::size_t i = 0; i <= kMaxPrefPropositions; ++i) props.push_back("p" + std::to_string(i));
    CHECK_THROWS_AS(compilePrefs(specOf(props, {{"f", "F p0"}}, {})), LimitError);
    std::vector<std::pair<std::string, std::string>> formulas;
    for (std::size_t i = 0; i <= kMaxPrefFormulas; ++i) formulas.emplace_back("f" + std::to_string(i), "F a");
    try {
        compilePrefs(specOf({"a"}, formulas, {}));
        FAIL("no error");
    } catch (const LimitError& e) {
        CHECK(std::string(e.what()) == "test.prefs.yaml:33: formulas: 33 formulas; at most 32 are supported");
    }
}

TEST_CASE("an explicit alphabet: minimisation and completeness over its labels only") {
    // Over {a}, {b} only (no empty label, never both), "F a" and "F b" cover every trace: complete.
    auto spec = specOf({"a", "b"}, {{"fa", "F a"}, {"fb", "F b"}}, {{"fa", ">", "fb"}});
    spec.alphabet = Alphabet::explicitLabels({{"a"}, {"b"}});
    spec.complete = Completeness::kNone;
    const auto c = compilePrefs(spec);
    CHECK(c.labels == std::vector<std::uint32_t>{1, 2});
    CHECK(c.formulas.size() == 2);
    // Labels outside the alphabet ({} and {a, b}) loop on their state.
    CHECK(c.pdfa.spec().alphabet == std::vector<std::uint32_t>{1, 2});
    for (std::uint32_t q = 0; q < c.pdfa.numStates(); ++q) {
        CHECK(c.pdfa.next(q, 0) == q);
        CHECK(c.pdfa.next(q, 3) == q);
    }
}

TEST_CASE("equal specifications give identical PDFAs") {
    auto spec = specOf({"a", "b"}, {{"f1", "F a & X b"}, {"f2", "G (a -> X b)"}, {"f3", "a U b"}},
                       {{"f1", ">", "f2"}, {"f3", "<>", "f1"}});
    const auto x = compilePrefs(spec), y = compilePrefs(spec);
    CHECK(x.pdfa.states() == y.pdfa.states());
    CHECK(x.pdfa.classNames() == y.pdfa.classNames());
    REQUIRE(x.pdfa.spec().transitions.size() == y.pdfa.spec().transitions.size());
    for (std::size_t t = 0; t < x.pdfa.spec().transitions.size(); ++t) {
        CHECK(x.pdfa.spec().transitions[t].guard.text() == y.pdfa.spec().transitions[t].guard.text());
        CHECK(x.pdfa.spec().transitions[t].to == y.pdfa.spec().transitions[t].to);
    }
}
