#pragma once
/// \file
/// poplar's preference specification format, `*.prefs.yaml` (docs/preferences.md, "The .prefs.yaml format"):
///
///     propositions: [tulip, daisy, orchid]
///     formulas:                 # name: formula, in order
///       p1: "(!daisy & !orchid) U (tulip & F (daisy | orchid))"
///     preferences: ["p1 > p2"]  # a > b, a >= b, a ~ b, a <> b; chains such as "a > b >= c"
///     semantics: MaxAE          # AE, EA, AA, MaxAE (default), MaxEA, MaxAA
///     complete: minimal         # none, incomparable, minimal (default)
///     alphabet: powerset        # powerset (default), singletons, or [[tulip], [], ...]
///
/// propositions and formulas are required. Unknown or repeated keys are errors; every problem is an InputError
/// "file:line: key: problem", a formula's syntax error with its column.

#include <string>

#include "poplar/prefs/pref_spec.h"

namespace poplar::planner {

/// Parses `.prefs.yaml` text; `source` names it in messages. Formula syntax is checked when it is compiled.
PrefSpec parsePrefSpecYaml(const std::string& text, const std::string& source);

}  // namespace poplar::planner
