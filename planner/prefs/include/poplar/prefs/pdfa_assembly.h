#pragma once
/// \file
/// Writes a minimised class DFA as the planner's PDFA description (poplar/automata/pdfa.h).

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/dfa.h"

namespace poplar::planner {

/// The PDFA of `dfa` (over the alphabet `labels`; outputs = class indices into `classNames`): states q0, q1, ...
/// in the DFA's order, for each state one transition per successor (in successor order) guarded by coverGuard,
/// the alphabet unless it is the whole powerset (labels outside it are the guards' don't-cares), the classes with
/// their states, and `better`.
PdfaSpec assemblePdfa(const Dfa& dfa, std::span<const Symbol> labels, const std::vector<std::string>& propositions,
                      std::vector<std::string> classNames, std::vector<std::pair<std::uint32_t, std::uint32_t>> better,
                      const std::string& source);

}  // namespace poplar::planner
