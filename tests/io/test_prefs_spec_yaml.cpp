// The .prefs.yaml reader, preferences loaded from a specification or a PDFA file, and the PDFA file's alphabet
// and outcomes keys (with pdfaToYaml read back by parsePdfa).

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/preferences.h"
#include "poplar/io/prefs_spec_yaml.h"
#include "poplar/prefs/prefs_compiler.h"

using Catch::Contains;
using poplar::base::InputError;
using namespace poplar::planner;

namespace {

const std::string kSourceDir = POPLAR_SOURCE_DIR;

std::string errorOf(const std::string& yaml) {
    try {
        compilePrefs(parsePrefSpecYaml(yaml, "s.prefs.yaml"));
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

const char* kSmall = R"(propositions: [a, b]
formulas:
  fa: "F a"
  fb: F b
preferences: ["fa > fb"]
)";

}  // namespace

TEST_CASE(".prefs.yaml: the garden's specification", "[prefs]") {
    const PrefSpec spec = loadPrefSpec(kSourceDir + "/scenarios/garden.prefs.yaml");
    CHECK(spec.propositions == std::vector<std::string>{"tulip", "daisy", "orchid"});
    REQUIRE(spec.formulas.size() == 4);
    CHECK(spec.formulas[2].name == "p3");
    CHECK(spec.formulas[2].text == "F tulip & G (!daisy & !orchid)");
    CHECK(spec.formulas[2].key == "formulas.p3");
    CHECK(spec.preferences.size() == 4);
    CHECK(spec.alphabet.kind() == Alphabet::Kind::kSingletons);
    CHECK(spec.semantics == Semantics::kMaxAE);
    const CompiledPrefs c = compilePrefs(spec);
    CHECK(c.pdfa.numStates() == 6);
    CHECK(c.pdfa.numClasses() == 4);
}

TEST_CASE(".prefs.yaml: statements, chains and options", "[prefs]") {
    const PrefSpec spec = parsePrefSpecYaml(R"(propositions: [a, b]
formulas: {fa: "F a", fb: "F b", fc: "G a"}
preferences:
  - "fa > fb >= fc"
  - fa<>fc
semantics: AE
complete: incomparable
alphabet: [[a], [], [a, b]]
)",
                                            "s.prefs.yaml");
    REQUIRE(spec.preferences.size() == 3);
    CHECK(spec.preferences[1].op == PrefOp::kWeak);
    CHECK(spec.preferences[1].left == 1);
    CHECK(spec.preferences[1].right == 2);
    CHECK(spec.preferences[2].op == PrefOp::kIncomparable);
    CHECK(spec.preferences[2].line == 5);
    CHECK(spec.semantics == Semantics::kAE);
    CHECK(spec.complete == Completeness::kIncomparable);
    CHECK(spec.alphabet.labels(spec.propositions, {}) == std::vector<Symbol>{1, 0, 3});
    CHECK(spec.formulas[0].column == 17);  // the text inside the quotes
}

TEST_CASE(".prefs.yaml: errors name the file, line and key", "[prefs]") {
    CHECK(errorOf(std::string(kSmall) + "sematics: AE\n") ==
          "s.prefs.yaml:6: sematics: unknown key (expected one of: propositions, formulas, preferences, semantics, "
          "complete, alphabet)");
    CHECK(errorOf(std::string(kSmall) + "propositions: [a]\n") ==
          "s.prefs.yaml:6: propositions: duplicate key (first on line 1)");
    CHECK(errorOf("propositions: [a]\n") == "s.prefs.yaml:1: formulas: missing required key");
    CHECK(errorOf("propositions: [a]\nformulas:\n  fa: \"F (a | c)\"\n") ==
          "s.prefs.yaml:3: formulas.fa: column 15: unknown proposition 'c'");
    CHECK(errorOf("propositions: [a]\nformulas:\n  fa: F (a & a\n") ==
          "s.prefs.yaml:3: formulas.fa: column 9: unbalanced parenthesis: '(' at column 9 is not closed");
    CHECK(errorOf("propositions: [a]\nformulas: {fa: F a, fa: G a}\n") ==
          "s.prefs.yaml:2: formulas.fa: duplicate formula (first on line 2)");
    CHECK(errorOf("propositions: [a]\nformulas: {1x: F a}\n") ==
          "s.prefs.yaml:2: formulas.1x: a formula name must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    CHECK(errorOf("propositions: [a]\nformulas: {fa: F a}\npreferences: [\"fa > fz\"]\n") ==
          "s.prefs.yaml:3: preferences[0]: 'fa > fz': column 6: unknown formula 'fz'");
    CHECK(errorOf("propositions: [a]\nformulas: {fa: F a}\npreferences: [\"fa >> fa\"]\n") ==
          "s.prefs.yaml:3: preferences[0]: 'fa >> fa': column 5: expected a formula name");
    CHECK(errorOf("propositions: [a]\nformulas: {fa: F a}\npreferences: [\"fa\"]\n") ==
          "s.prefs.yaml:3: preferences[0]: 'fa': column 3: expected >, >=, ~ or <>");
    CHECK(errorOf(std::string(kSmall) + "semantics: ae\n") ==
          "s.prefs.yaml:6: semantics: unknown semantics 'ae'; expected AE, EA, AA, MaxAE, MaxEA or MaxAA");
    CHECK(errorOf(std::string(kSmall) + "alphabet: [[a], [c]]\n") ==
          "s.prefs.yaml:6: alphabet: label 2: unknown proposition 'c'");
    CHECK(errorOf(std::string(kSmall) + "complete: none\n") ==
          "s.prefs.yaml:6: complete: the formulas do not cover every trace: the trace {} (--trace \"\") satisfies "
          "none of them; add a formula, or use complete: minimal or incomparable to add the completion formula "
          "!(fa | fb)");
    CHECK_THAT(errorOf("propositions: [a]\nformulas:\n  fa: !a & F a\n"),
               Contains("s.prefs.yaml:3: ") && Contains("quote"));
    CHECK_THAT(errorOf(""), Contains("the file is empty; expected a mapping with keys propositions and formulas"));
}

TEST_CASE("preferences from a specification or a PDFA file", "[prefs]") {
    const Pdfa compiled = loadPreferences(kSourceDir + "/scenarios/garden.prefs.yaml");
    const Pdfa handWritten = loadPreferences(kSourceDir + "/scenarios/garden.pdfa.yaml");
    CHECK(compiled.numStates() == handWritten.numStates());
    PrefOptions options;
    options.alphabet = Alphabet();  // the powerset: a label with two flowers is a first visit to both
    CHECK(loadPreferences(kSourceDir + "/scenarios/garden.prefs.yaml", options).spec().alphabet.empty());
    CHECK_THROWS_WITH(loadPreferences(kSourceDir + "/scenarios/garden.pdfa.yaml", options),
                      Contains("--semantics, --complete and --alphabet apply to preference specifications"));
    CHECK(isPrefSpecPath("x.prefltlf"));
    CHECK(isPrefSpecPath("dir/x.prefs.yml"));
    CHECK_FALSE(isPrefSpecPath("x.pdfa.yaml"));
}

TEST_CASE("a compiled PDFA written with its alphabet and outcomes reads back the same", "[prefs]") {
    const CompiledPrefs c = compilePrefs(loadPrefSpec(kSourceDir + "/scenarios/garden.prefs.yaml"));
    const std::string text = pdfaToYaml(c.pdfa, "from the garden\nspecification");
    CHECK(text.rfind("# from the garden\n# specification\npropositions: [tulip, daisy, orchid]\nalphabet: singletons\n",
                     0) == 0);
    const Pdfa back = parsePdfa(text, "back.pdfa.yaml");
    CHECK(back.states() == c.pdfa.states());
    CHECK(back.classNames() == c.pdfa.classNames());
    CHECK(back.spec().alphabet == std::vector<std::uint32_t>{0, 1, 2, 4});
    CHECK(back.spec().classOutcomes == c.pdfa.spec().classOutcomes);
    for (std::uint32_t q = 0; q < back.numStates(); ++q)
        for (std::uint32_t s = 0; s < 8; ++s) CHECK(back.next(q, s) == c.pdfa.next(q, s));
    for (std::uint32_t a = 0; a < back.numClasses(); ++a)
        for (std::uint32_t b = 0; b < back.numClasses(); ++b) CHECK(back.better(a, b) == c.pdfa.better(a, b));
    // Names that are not identifiers are quoted, and read back.
    const CompiledPrefs two =
        compilePrefs(parsePrefSpecYaml("propositions: [a, b]\nformulas: {fa: a, fb: b}\nsemantics: AA\n", "t"));
    const Pdfa twoBack = parsePdfa(pdfaToYaml(two.pdfa, ""), "t.pdfa.yaml");
    CHECK(twoBack.classNames() == two.pdfa.classNames());
    CHECK(std::find(two.pdfa.classNames().begin(), two.pdfa.classNames().end(), "fa&fb") !=
          two.pdfa.classNames().end());
}

TEST_CASE("PDFA files: the alphabet and outcomes keys", "[prefs]") {
    const std::string head = R"(propositions: [a, b]
states: [n, s]
initial: n
transitions:
  - {from: n, guard: "a | b", to: s}
  - {from: n, guard: "!a & !b", to: n}
  - {from: s, guard: "true", to: s}
classes: {seen: [s], none: [n]}
)";
    // The alphabet's labels as lists of propositions; the outcomes as lists of formula names per class.
    const Pdfa p = parsePdfa(head + "alphabet: [[], [a]]\noutcomes: {seen: [[f1]], none: [[]]}\n", "p.pdfa.yaml");
    CHECK(p.spec().alphabet == std::vector<std::uint32_t>{0, 1});
    CHECK(p.spec().classOutcomes == std::vector<std::vector<std::vector<std::string>>>{{{"f1"}}, {{}}});
    CHECK(parsePdfa(head + "alphabet: powerset\n", "p").spec().alphabet.empty());
    CHECK_THROWS_WITH(parsePdfa(head + "alphabet: [[c]]\n", "p.pdfa.yaml"),
                      "p.pdfa.yaml:9: alphabet: label 1: unknown proposition 'c'");
    CHECK_THROWS_WITH(parsePdfa(head + "outcomes: {other: [[f1]]}\n", "p.pdfa.yaml"),
                      "p.pdfa.yaml:9: outcomes: unknown class 'other'");
    CHECK_THROWS_WITH(parsePdfa(head + "outcomes: {seen: [f1]}\n", "p.pdfa.yaml"),
                      Contains("p.pdfa.yaml:9: outcomes.seen: expected an outcome"));
}
