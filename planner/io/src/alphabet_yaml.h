#pragma once
// The `alphabet:` value of preference specifications and PDFA files (private to poplar::io): `powerset`,
// `singletons`, or a list of labels, each a list of proposition names (`[[tulip], [], [daisy, orchid]]`).

#include <yaml-cpp/yaml.h>

#include <string>

#include "poplar/base/yaml_reader.h"
#include "poplar/prefs/alphabet.h"

namespace poplar::planner {

// Reads an alphabet at `key`; its labels' names are checked when it is resolved against the propositions.
Alphabet readAlphabet(const base::YamlReader& reader, const YAML::Node& node, const std::string& key);

}  // namespace poplar::planner
