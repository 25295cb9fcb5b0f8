#pragma once
/// \file
/// The authors' text format `.prefltlf` (docs/preferences.md, "The .prefltlf format"), so their example files
/// load unchanged. Blank lines and lines starting with '#' are ignored. The first line is the header `prefltlf`
/// or `prefltlf N`:
///
///  - with N, the next N lines are formulas, named f0 .. f{N-1}, and each following line is `op, i, j` relating
///    formulas by index (or, as in the authors' older files, by their text up to spaces);
///  - without N, each line is `op, formula, formula`, the formulas named f0, f1, ... in order of first appearance
///    (equal texts up to spaces are one formula).
///
/// `op` is `>`, `>=`, `~` or `<>`. The propositions are those that occur in the formulas, in order; semantics,
/// completeness and alphabet keep their defaults (the command line sets them).

#include <string>
#include <string_view>

#include "poplar/prefs/pref_spec.h"

namespace poplar::planner {

/// Parses `.prefltlf` text; `source` names it in messages. Every problem is an InputError "source:line: problem"
/// (more than kMaxPrefFormulas formulas: a LimitError). Formula syntax is checked when the spec is compiled.
PrefSpec parsePrefltlf(std::string_view text, const std::string& source);

}  // namespace poplar::planner
