#pragma once
/// \file
/// JSON summaries of a compiled preference specification, as `poplar prefs` writes them (docs/preferences.md,
/// "The prefs command"): DIR/prefs.json, and one line per `--trace` with `--json`.

#include <nlohmann/json.hpp>
#include <string_view>

#include "poplar/prefs/pref_spec.h"
#include "poplar/prefs/prefs_compiler.h"
#include "poplar/prefs/trace_run.h"

namespace poplar::planner {

/// prefs.json: the source, propositions, options and alphabet; each formula with its text, line, DFA size and the
/// formula it was merged into; the preference statements; the PDFA's sizes; each class with its states and
/// outcomes; the classes' better pairs; the compiler's notes; the timings. `spec` is what `compiled` came from.
nlohmann::ordered_json prefsToJson(const PrefSpec& spec, const CompiledPrefs& compiled);

/// One trace's verdict: {"trace": trace, "formulas": [satisfied names, in spec order], "class": its class}.
nlohmann::ordered_json traceToJson(std::string_view trace, const CompiledPrefs& compiled, const TraceVerdict& verdict);

}  // namespace poplar::planner
