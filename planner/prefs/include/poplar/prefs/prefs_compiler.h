#pragma once
/// \file
/// PrefLTLf specification -> PDFA (docs/preferences.md, "Construction"): each formula's minimal DFA by
/// progression; formulas of one language merged; the preference checked and closed over goals; the product of the
/// formula DFAs breadth-first from the initial state; completeness; outcomes lifted to classes by the semantics;
/// the product minimised with respect to the classes. The result is the planner's Pdfa, so everything downstream
/// works unchanged.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/dfa.h"
#include "poplar/prefs/pref_spec.h"

namespace poplar::planner {

/// One formula of the compiled specification.
struct CompiledFormula {
    std::string name;
    std::string text;
    int line = 0;
    Dfa dfa;                   ///< minimal, over the alphabet's labels
    std::uint32_t sameAs = 0;  ///< the earliest formula with the same language (itself when none)
    bool completion = false;   ///< the completion formula added by `complete: minimal | incomparable`
};

/// Seconds spent in each step.
struct PrefsTimings {
    double formulas = 0;  ///< parsing and the formula DFAs
    double product = 0;   ///< the product breadth-first
    double classes = 0;   ///< the order, completeness and the outcome classes
    double minimise = 0;  ///< minimising and writing the PDFA
};

struct CompiledPrefs {
    Pdfa pdfa;  ///< its spec's classOutcomes list each class's outcomes (merged formulas left out)
    std::vector<std::string> propositions;
    std::vector<Symbol> labels;             ///< the alphabet
    std::vector<CompiledFormula> formulas;  ///< the specification's, then the completion formula if added
    std::vector<std::string> notes;         ///< merged formulas, the completion formula
    std::size_t productStates = 0;          ///< reachable product states before minimisation
    PrefsTimings timings;
};

/// Compiles `spec`. Every problem is an InputError (LimitError for the limits of limits.h, and for more outcome
/// classes than a PDFA holds) naming the file, line and key.
CompiledPrefs compilePrefs(const PrefSpec& spec);

}  // namespace poplar::planner
