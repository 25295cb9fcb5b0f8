#pragma once
/// \file
/// Where a command's preferences come from: a PDFA file, or a preference specification (`*.prefs.yaml`, poplar's
/// YAML; `*.prefltlf`, the authors' text) compiled to a PDFA (docs/preferences.md).

#include <string>

#include "poplar/automata/pdfa.h"
#include "poplar/prefs/pref_spec.h"

namespace poplar::planner {

/// True when `path` names a preference specification by its ending: .prefs.yaml, .prefs.yml or .prefltlf.
bool isPrefSpecPath(const std::string& path);

/// Reads the specification at `path` (by its ending), with `options` applied.
PrefSpec loadPrefSpec(const std::string& path, const PrefOptions& options = {});

/// The PDFA of `path`: a specification compiled (with `options` applied), or a PDFA file read (`options` must
/// then be empty: an InputError otherwise).
Pdfa loadPreferences(const std::string& path, const PrefOptions& options = {});

}  // namespace poplar::planner
