#pragma once
// How one fuzz input is fed to each planner parser. Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp) and by
// the regression test that replays tests/fuzz/regressions/<target>/ (tests/io/test_fuzz_regressions.cpp), so
// that a saved crash input is replayed exactly as the fuzzer ran it. Each function lets InputError escape: that is
// the expected outcome for bad input; anything else (another exception, a crash, a sanitizer report) is a bug.

#include <string>
#include <string_view>
#include <vector>

#include "poplar/automata/guard.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/policy_io.h"
#include "poplar/io/prefltlf_format.h"
#include "poplar/io/prefs_spec_yaml.h"
#include "poplar/io/prism_io.h"
#include "poplar/prefs/prefs_compiler.h"

namespace poplar::fuzz {

/// PDFA YAML text, as read from a file.
inline void feedPdfa(std::string_view input) { planner::parsePdfa(std::string(input), "<fuzz>"); }

/// A guard over a fixed proposition list (a few names as in the garden, one prefix of another).
inline void feedGuard(std::string_view input) {
    static const std::vector<std::string> kPropositions{"tulip", "daisy", "orchid", "a", "ab", "_x1"};
    const planner::Guard guard = planner::Guard::parse(input, kPropositions, "<fuzz>");
    for (std::uint32_t symbol = 0; symbol < (1u << kPropositions.size()); ++symbol) guard.eval(symbol);
}

/// The three PRISM files in one input, separated by NUL bytes: tra '\0' lab ['\0' sta]. Without a separator the
/// whole input is the .tra file and the .lab file is empty; text after a third NUL belongs to the .sta file.
inline void feedPrism(std::string_view input) {
    const std::size_t first = input.find('\0');
    const std::string_view tra = input.substr(0, first);
    const std::string_view rest = first == std::string_view::npos ? std::string_view() : input.substr(first + 1);
    const std::size_t second = rest.find('\0');
    planner::PrismText text;
    text.tra = tra;
    text.lab = rest.substr(0, second);
    if (second != std::string_view::npos) text.sta = rest.substr(second + 1);
    planner::parsePrism(text);
}

/// The fixed model policies are checked against: 0: a -> {1: .5, 2: .5}, b -> {2}, a (again) -> {0};
/// 1: stop -> {2}; 2: no choices (a goal state). "a" alone does not identify a choice of state 0.
inline const planner::SparseModel& policyModel() {
    static const planner::SparseModel model = [] {
        planner::SparseModelBuilder b;
        b.startState();
        b.startRow(b.actionId("a"));
        b.addEntry(1, 0.5);
        b.addEntry(2, 0.5);
        b.startRow(b.actionId("b"));
        b.addEntry(2, 1.0);
        b.startRow(b.actionId("a"));
        b.addEntry(0, 1.0);
        b.startState();
        b.startRow(b.actionId("stop"));
        b.addEntry(2, 1.0);
        b.startState();
        return std::move(b).build(0);
    }();
    return model;
}

/// Policy JSON against policyModel(), with state names "s0", "s1", "s2".
inline void feedPolicy(std::string_view input) {
    const planner::StateNameFn name = [](planner::StateId s) { return "s" + std::to_string(s); };
    planner::parsePolicyJson(input, policyModel(), "<fuzz>", name);
}

/// Policy CSV against policyModel(), with the same names.
inline void feedPolicyCsv(std::string_view input) {
    const planner::StateNameFn name = [](planner::StateId s) { return "s" + std::to_string(s); };
    planner::parsePolicyCsv(input, policyModel(), "<fuzz>", name);
}

/// A .prefs.yaml specification, read and compiled to a PDFA.
inline void feedPrefsYaml(std::string_view input) {
    planner::compilePrefs(planner::parsePrefSpecYaml(std::string(input), "<fuzz>"));
}

/// A .prefltlf specification, read and compiled to a PDFA (defaults: MaxAE, minimal, powerset).
inline void feedPrefltlf(std::string_view input) { planner::compilePrefs(planner::parsePrefltlf(input, "<fuzz>")); }

}  // namespace poplar::fuzz
