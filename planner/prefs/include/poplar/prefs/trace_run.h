#pragma once
/// \file
/// Runs a trace through a compiled specification: which formulas it satisfies, and its class in the PDFA.

#include <cstdint>
#include <span>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/prefs/prefs_compiler.h"

namespace poplar::planner {

struct TraceVerdict {
    std::vector<std::uint32_t> formulas;  ///< the satisfied formulas (indices into compiled.formulas), in order
    std::uint32_t pdfaClass = 0;          ///< the class of the PDFA state the trace ends in
};

/// Runs the non-empty `trace` (labels over compiled.propositions) through every formula's DFA and through the
/// PDFA. A label outside the alphabet is an InputError at `where` naming it and its position.
TraceVerdict runTrace(const CompiledPrefs& compiled, std::span<const Symbol> trace, const base::SourceLocation& where);

}  // namespace poplar::planner
