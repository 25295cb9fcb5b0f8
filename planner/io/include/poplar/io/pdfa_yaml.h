#pragma once
/// \file
/// The PDFA YAML file format (docs/formats.md, "PDFA files"): keys propositions, states, initial, transitions,
/// classes and better. Every problem is an InputError "file:line: key: problem".

#include <string>

#include "poplar/automata/pdfa.h"

namespace poplar::planner {

/// Reads and validates the PDFA file at `path`.
Pdfa loadPdfa(const std::string& path);

/// Parses and validates PDFA YAML text; `sourceName` names it in messages (a file name, or e.g. "<test>").
Pdfa parsePdfa(const std::string& yamlText, const std::string& sourceName);

/// The PDFA in this format, parsePdfa's inverse: `comment` (lines without '#', may be empty) heads the text, the
/// alphabet and the class outcomes are written when the PDFA has them.
std::string pdfaToYaml(const Pdfa& pdfa, const std::string& comment);

}  // namespace poplar::planner
