#pragma once
// The command-line options of preference specifications (.prefs.yaml, .prefltlf): --semantics, --complete and
// --alphabet, which replace the specification's own (docs/preferences.md, "The prefs command").

#include <CLI/CLI.hpp>
#include <string>

#include "poplar/prefs/pref_spec.h"

namespace poplar::cli {

struct PrefOptionTexts {
    std::string semantics, complete, alphabet;
};

/// Adds --semantics, --complete and --alphabet to a subcommand.
void addPrefOptions(CLI::App& cmd, PrefOptionTexts& options);

/// The options given; an unknown name is an InputError naming the option. An explicit --alphabet is a list of
/// labels in the syntax of traces (";tulip;daisy,orchid": the empty label, {tulip}, {daisy, orchid}).
planner::PrefOptions parsePrefOptions(const PrefOptionTexts& options);

}  // namespace poplar::cli
