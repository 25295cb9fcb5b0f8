// The authors' text format: both header forms, comments, and errors with their lines.

#include <catch2/catch.hpp>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/io/prefltlf_format.h"
#include "poplar/prefs/prefs_compiler.h"

using Catch::Contains;
using poplar::base::InputError;
using poplar::base::LimitError;
using poplar::planner::Alphabet;
using poplar::planner::compilePrefs;
using poplar::planner::parsePrefltlf;
using poplar::planner::PrefOp;

namespace {

std::string errorOf(const std::string& text) {
    try {
        compilePrefs(parsePrefltlf(text, "x.prefltlf"));
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE(".prefltlf with N: formulas by line, preferences by index") {
    // The garden in the authors' style: t, d, o for tulip, daisy, orchid.
    const std::string text =
        "# the garden\n"
        "PrefLTLf 4\n"
        "\n"
        "(!d & !o) U (t & XF (d | o))\n"
        "  !t U (d & XF (o | t) | o & XF (d | t))\n"
        "F t & G (!d & !o)\n"
        "G (!t & !o) | G (!t & !d)\n"
        "# preferences\n"
        ">, 0, 1\n"
        ">, 0, 2\n"
        ">,1,3\n"
        ">, 2, 3\n";
    auto spec = parsePrefltlf(text, "garden.prefltlf");
    REQUIRE(spec.formulas.size() == 4);
    CHECK(spec.formulas[1].name == "f1");
    CHECK(spec.formulas[1].text == "!t U (d & XF (o | t) | o & XF (d | t))");
    CHECK(spec.formulas[1].line == 5);
    CHECK(spec.formulas[1].column == 3);
    REQUIRE(spec.preferences.size() == 4);
    CHECK(spec.preferences[2].op == PrefOp::kStrict);
    CHECK(spec.preferences[2].left == 1);
    CHECK(spec.preferences[2].right == 3);
    CHECK(spec.preferences[2].line == 11);
    spec.alphabet = Alphabet::singletons();
    const auto c = compilePrefs(spec);
    CHECK(c.propositions == std::vector<std::string>{"d", "o", "t"});  // in order of appearance
    CHECK(c.pdfa.numStates() == 6);
    CHECK(c.pdfa.numClasses() == 4);
}

TEST_CASE(".prefltlf without N: formulas inline, named in order of first appearance") {
    const auto spec = parsePrefltlf("prefltlf\n>, F a, G b\n>=, G b, F(c)\n<>,  F  a , F(c)\n~, a U b, F( c )\n", "s");
    REQUIRE(spec.formulas.size() == 4);
    CHECK(spec.formulas[0].name == "f0");
    CHECK(spec.formulas[0].text == "F a");
    CHECK(spec.formulas[2].text == "F(c)");
    CHECK(spec.formulas[2].line == 3);
    CHECK(spec.formulas[2].column == 10);
    CHECK(spec.formulas[3].text == "a U b");
    REQUIRE(spec.preferences.size() == 4);
    CHECK(spec.preferences[2].op == PrefOp::kIncomparable);
    CHECK(spec.preferences[2].left == 0);   // "F  a" is "F a"
    CHECK(spec.preferences[3].right == 2);  // "F( c )" is "F(c)"
}

TEST_CASE(".prefltlf with N may name formulas by their text, as the authors' older files do") {
    const auto spec = parsePrefltlf("prefltlf 3\nF(a)\nF(b)\nF(c)\n>,F(c),F(a)\n>,F( b ),0\n", "old");
    REQUIRE(spec.preferences.size() == 2);
    CHECK(spec.preferences[0].left == 2);
    CHECK(spec.preferences[0].right == 0);
    CHECK(spec.preferences[1].left == 1);
}

TEST_CASE("bad .prefltlf files") {
    CHECK(errorOf("") == "x.prefltlf: empty file; expected the header 'prefltlf' or 'prefltlf N'");
    CHECK(errorOf("# only\n\nprefltl 2\n") ==
          "x.prefltlf:3: expected the header 'prefltlf' or 'prefltlf N' (N formulas follow), got 'prefltl 2'");
    CHECK(errorOf("prefltlf two\n") ==
          "x.prefltlf:1: expected the header 'prefltlf' or 'prefltlf N' (N formulas follow), got 'prefltlf two'");
    CHECK(errorOf("prefltlf 3\nF a\nG b\n") ==
          "x.prefltlf:3: the header announces 3 formulas, but only 2 lines follow");
    CHECK(errorOf("prefltlf 3\nF a\nG b\n>, 0, 1\n") ==
          "x.prefltlf:4: expected formula f2 (the header announces 3 formulas), got a line with ','");
    CHECK(errorOf("prefltlf 2\nF a\nG b\n>, 0, 2\n") ==
          "x.prefltlf:4: column 7: '2' is neither a formula index (0 to 1) nor one of the 2 formulas");
    CHECK(errorOf("prefltlf 2\nF a\nG b\n>> 0, 1\n") ==
          "x.prefltlf:4: expected 'op, i, j' (e.g. '>, 0, 1'), got 2 fields");
    CHECK(errorOf("prefltlf 2\nF a\nG b\n=, 0, 1\n") ==
          "x.prefltlf:4: column 1: unknown preference '='; expected >, >=, ~ or <>");
    CHECK(errorOf("prefltlf\n>, F a, G (b\n") ==
          "x.prefltlf:2: column 11: unbalanced parenthesis: '(' at column 11 is not closed");
    CHECK(errorOf("prefltlf\n>, F a, G b\n>, G b, F a\n") ==
          "x.prefltlf:2: preferences: contradictory preferences: f0 > f1 (line 2), but f1 > f0 (line 3) (a strict "
          "preference cannot lie on a cycle)");
    CHECK(errorOf("prefltlf\n") == "x.prefltlf:1: no preferences follow the header");
    CHECK_THAT(errorOf("prefltlf\n>, Fa, G b\n"), Contains("x.prefltlf:2: column 4: unknown operator 'Fa'"));
    std::string many = "prefltlf\n";
    for (int i = 0; i < 40; ++i) many += ">, F p" + std::to_string(i) + ", F q\n";
    CHECK_THROWS_AS(compilePrefs(parsePrefltlf(many, "many")), LimitError);
    CHECK_THROWS_AS(parsePrefltlf("prefltlf 40\n", "many"), LimitError);
}
