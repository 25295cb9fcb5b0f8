#pragma once
/// \file
/// A preference specification as read from a file (docs/preferences.md): formulas over propositions, statements
/// relating them, and the semantics, completeness and alphabet options. compilePrefs turns it into a PDFA.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/preference_order.h"
#include "poplar/prefs/semantics.h"

namespace poplar::planner {

/// What to do when some trace satisfies no formula.
enum class Completeness : std::uint8_t {
    kNone,          ///< an error that shows such a trace
    kIncomparable,  ///< add the completion formula !(f0 | f1 | ...), unrelated to the others
    kMinimal,       ///< add it below every formula (the default)
};

/// "none", "incomparable" or "minimal".
const char* completenessName(Completeness c);
/// The completeness named `name`; anything else is an InputError at `where`.
Completeness parseCompleteness(std::string_view name, const base::SourceLocation& where);

/// One named formula, with where its text sits for messages.
struct PrefFormula {
    std::string name;
    std::string text;
    std::string key;  ///< the key for messages, e.g. "formulas.p1" ("" for none)
    int line = 0;
    int column = 0;  ///< column of the text's first character in its line; 0 when unknown
};

struct PrefSpec {
    std::string source;                     ///< file name for messages
    std::vector<std::string> propositions;  ///< declared; or collected from the formulas, see below
    bool propositionsFromFormulas = false;  ///< .prefltlf: the propositions are those that occur, in order
    std::vector<PrefFormula> formulas;
    std::vector<PrefStatement> preferences;
    Semantics semantics = Semantics::kMaxAE;
    Completeness complete = Completeness::kMinimal;
    Alphabet alphabet;
    // Source lines for messages (missing or 0 = unknown).
    std::vector<int> propositionLines;
    int semanticsLine = 0;
    int completeLine = 0;
    int alphabetLine = 0;
};

/// Options given on the command line; each one set replaces the specification's.
struct PrefOptions {
    std::optional<Semantics> semantics;
    std::optional<Completeness> complete;
    std::optional<Alphabet> alphabet;
};

/// Applies the options that are set (their source lines become unknown).
void applyOptions(PrefSpec& spec, const PrefOptions& options);

}  // namespace poplar::planner
