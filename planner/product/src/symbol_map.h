#pragma once
// MDP labels as symbols of a PDFA: its propositions are matched to the MDP's by name; MDP propositions that the
// PDFA does not mention vanish (its transitions do not read them, so they cannot change the product). A PDFA
// proposition that the MDP lacks is an InputError: it would never be true, silently changing the answer.

#include <cstdint>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/base/errors.h"
#include "poplar/model/labeled_mdp.h"

namespace poplar::planner::detail {

class SymbolMap {
  public:
    /// Throws InputError naming the PDFA's file and line when one of its propositions is not the MDP's.
    SymbolMap(const std::vector<std::string>& mdpPropositions, const Pdfa& pdfa);

    std::uint32_t operator()(Label label) const {
        std::uint32_t symbol = 0;
        for (std::size_t i = 0; i < bitOf_.size(); ++i)
            if (bitOf_[i] >= 0 && ((label >> i) & 1u)) symbol |= 1u << bitOf_[i];
        return symbol;
    }

  private:
    std::vector<int> bitOf_;  // MDP proposition -> PDFA proposition or -1
};

/// The error of a reachable MDP state whose label (with the MDP's propositions) is outside the PDFA's alphabet.
base::InputError labelOutsideAlphabet(const Pdfa& pdfa, const std::string& stateName, Label label,
                                      const std::vector<std::string>& mdpPropositions);

}  // namespace poplar::planner::detail
