// Inputs the fuzz targets (tests/fuzz) found or that were written against known weaknesses: every saved input of
// tests/fuzz/regressions/<target>/ is replayed exactly as the fuzzer feeds it and must be parsed or rejected with
// an InputError (run under POPLAR_SANITIZE, also without a sanitizer report); the known issues are also checked
// for their limits and messages.

#include <catch2/catch.hpp>
#include <string>

#include "../fuzz/planner_inputs.h"
#include "../fuzz/replay.h"
#include "poplar/base/errors.h"

using namespace poplar;
using Catch::Matchers::Contains;

namespace {

/// Replays every saved input of `target`; returns how many were rejected.
template <typename Feed>
int replayAll(const std::string& target, Feed feed) {
    const auto files = fuzz::regressionInputs(POPLAR_SOURCE_DIR, target);
    REQUIRE(!files.empty());
    int rejected = 0;
    for (const auto& file : files) {
        INFO(file.string());
        fuzz::Outcome outcome = fuzz::Outcome::kParsed;
        CHECK_NOTHROW(outcome = fuzz::replay(feed, fuzz::readBytes(file)));
        rejected += outcome == fuzz::Outcome::kRejected;
    }
    return rejected;
}

template <typename Fn>
std::string errorOf(Fn&& fn) {
    try {
        fn();
    } catch (const base::InputError& e) {
        return e.what();
    }
    FAIL("no InputError");
    return "";
}

/// A PDFA with one state "q" whose one transition has `guard`, over propositions p0 .. p<n-1>.
std::string oneStatePdfa(int propositions, const std::string& guard) {
    std::string props;
    for (int i = 0; i < propositions; ++i) props += (i ? ", p" : "p") + std::to_string(i);
    return "propositions: [" + props + "]\nstates: [q]\ninitial: q\ntransitions:\n  - {from: q, guard: \"" + guard +
           "\", to: q}\nclasses: {c: [q]}\n";
}

/// PRISM text with the given .tra and .lab files and no .sta file.
planner::PrismText prism(const std::string& tra, const std::string& lab) {
    planner::PrismText text;
    text.tra = tra;
    text.lab = lab;
    return text;
}

}  // namespace

TEST_CASE("saved fuzz inputs: PRISM files are parsed or rejected with InputError", "[fuzz][prism]") {
    // Both saved inputs declare hundreds of millions of states for a handful of lines.
    CHECK(replayAll("prism", fuzz::feedPrism) == 2);
}

TEST_CASE("saved fuzz inputs: policy JSON is parsed or rejected with InputError", "[fuzz][policy]") {
    CHECK(replayAll("policy", fuzz::feedPolicy) == 2);
}

TEST_CASE("saved fuzz inputs: policy CSV is parsed or rejected with InputError", "[fuzz][policy]") {
    CHECK(replayAll("policy_csv", fuzz::feedPolicyCsv) == 2);
}

TEST_CASE("saved fuzz inputs: PDFA files are parsed or rejected with InputError", "[fuzz][pdfa]") {
    CHECK(replayAll("pdfa", fuzz::feedPdfa) == 3);
}

TEST_CASE("saved fuzz inputs: guards are parsed or rejected with InputError", "[fuzz][guard]") {
    // The 65-deep parentheses are rejected; the guard that fills the evaluation stack is accepted.
    CHECK(replayAll("guard", fuzz::feedGuard) == 1);
}

TEST_CASE("a .tra header may not declare far more states than the file has transitions", "[fuzz][prism]") {
    // One transition (state 0 loops, so it ends the run); every other state has no line. 2^20 + 1 states more than
    // transitions are accepted, one more is refused before anything is allocated per state.
    auto tra = [](std::uint64_t states) { return std::to_string(states) + " 1 1\n0 0 0 1\n"; };
    const std::string lab = "0=\"init\"\n0: 0\n";
    const std::string largest = tra((1u << 20) + 2);
    const planner::LabeledMdp mdp = planner::parsePrism(prism(largest, lab));
    CHECK(mdp.numStates() == (1u << 20) + 3);  // + s_bot
    const std::string tooMany = tra((1u << 20) + 3);
    CHECK_THAT(errorOf([&] { planner::parsePrism(prism(tooMany, lab)); }),
               Contains("<tra>:1: the header declares 1048579 states but the file has only 1 transitions"));
    const std::string billions = tra(4'000'000'000);
    CHECK_THAT(errorOf([&] { planner::parsePrism(prism(billions, lab)); }), Contains("declares 4000000000 states"));
}

TEST_CASE("a .lab line declaring many labels is refused early", "[fuzz][prism]") {
    std::string lab = "0=\"init\"";
    for (int i = 1; i < 100'000; ++i) lab += " " + std::to_string(i) + "=\"l" + std::to_string(i) + "\"";
    const std::string tra = "1 1 1\n0 0 0 1\n";
    CHECK_THAT(errorOf([&] { planner::parsePrism(prism(tra, lab + "\n0: 0\n")); }),
               Contains("<lab>:1: more than 66 labels declared"));
}

TEST_CASE("PDFA validation is bounded: table size and guard evaluations", "[fuzz][pdfa]") {
    // "true | true | ... | true", 129 constants and 128 operators: 257 * 2^12 evaluations are fine, 257 * 2^20 > 2^26
    // are refused.
    std::string guard = "true";
    for (int i = 0; i < 128; ++i) guard += " | true";
    CHECK(planner::parsePdfa(oneStatePdfa(12, guard), "<t>").next(0, 4095) == 0);
    CHECK_THAT(errorOf([&] { planner::parsePdfa(oneStatePdfa(20, guard), "<t>"); }),
               Contains("<t>:1: propositions: 20 propositions (1048576 labels) and guards of 257 operators") &&
                   Contains("269484032 evaluations"));
    // 17 states x 2^20 labels > 2^24 table entries.
    std::string states, transitions, members;
    for (int q = 0; q < 17; ++q) {
        const std::string name = "q" + std::to_string(q);
        states += (q ? ", " : "") + name;
        members += (q ? ", " : "") + name;
        transitions += "  - {from: " + name + ", guard: \"true\", to: " + name + "}\n";
    }
    std::string props = "p0";
    for (int i = 1; i < 20; ++i) props += ", p" + std::to_string(i);
    const std::string big = "propositions: [" + props + "]\nstates: [" + states + "]\ninitial: q0\ntransitions:\n" +
                            transitions + "classes: {c: [" + members + "]}\n";
    CHECK_THAT(errorOf([&] { planner::parsePdfa(big, "<t>"); }),
               Contains("and 17 states make a table of 17825792 entries; at most 16777216"));
}

TEST_CASE("YAML nested deeper than yaml-cpp's limit is an InputError, not a stack overflow", "[fuzz][pdfa]") {
    CHECK_THAT(errorOf([] { planner::parsePdfa("states: " + std::string(100'000, '['), "<deep>"); }),
               Contains("<deep>:1: YAML nested too deeply ("));
}

TEST_CASE("policy JSON: out-of-range numbers and nested values give InputError", "[fuzz][policy]") {
    const std::string head = "{\"format\": \"poplar-policy\", \"version\": ";
    CHECK_THAT(errorOf([&] { fuzz::feedPolicy(head + "1e400}"); }), Contains("<fuzz>: invalid JSON"));
    const std::string nested = head + std::string(100'000, '[') + std::string(100'000, ']') + "}";
    CHECK_THAT(errorOf([&] { fuzz::feedPolicy(nested); }),
               Contains("<fuzz>: version: expected a non-negative integer, got an array"));
    CHECK_THAT(errorOf([&] { fuzz::feedPolicy(head + "\"" + std::string(1000, 'x') + "\"}"); }),
               Contains("got \"xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx...") && !Contains(std::string(100, 'x')));
}

TEST_CASE("guards: nesting beyond the limit is refused; the deepest stack evaluates correctly", "[fuzz][guard]") {
    const std::vector<std::string> props{"a", "b"};
    const std::string deep65 = std::string(65, '(') + "a" + std::string(65, ')');
    CHECK_THAT(errorOf([&] { planner::Guard::parse(deep65, props); }),
               Contains("column 65: parentheses nested deeper than 64 levels"));
    // a | b & (a | b & ( ... (a | b & a) ... )): with b false it is a; with a false it is false.
    std::string deepest = "a | b & ";
    for (int i = 0; i < 64; ++i) deepest += "(a | b & ";
    deepest += "a" + std::string(64, ')');
    const planner::Guard g = planner::Guard::parse(deepest, props);
    CHECK(g.eval(0b01));
    CHECK(!g.eval(0b10));
    CHECK(!g.eval(0b00));
    CHECK(g.eval(0b11));
}

TEST_CASE("saved .prefs.yaml and .prefltlf inputs are compiled or rejected with InputError", "[fuzz]") {
    // A 3,000-step until chain, 40 propositions, 5,000 nested parentheses, a formula count beyond 64 bits.
    CHECK(replayAll("prefs_yaml", fuzz::feedPrefsYaml) == 2);
    CHECK(replayAll("prefltlf", fuzz::feedPrefltlf) == 2);
}
