#include "symbol_map.h"

#include <algorithm>

namespace poplar::planner::detail {

namespace {

void checkPropositionsInModel(const std::vector<std::string>& ours, const Pdfa& pdfa) {
    for (std::size_t j = 0; j < pdfa.propositions().size(); ++j) {
        const std::string& name = pdfa.propositions()[j];
        if (std::find(ours.begin(), ours.end(), name) != ours.end()) continue;
        const std::vector<int>& lines = pdfa.spec().propositionLines;
        std::string known;
        for (const std::string& p : ours) known += (known.empty() ? "" : ", ") + p;
        throw base::InputError(
            base::SourceLocation{pdfa.spec().source, j < lines.size() ? lines[j] : 0, "propositions"},
            "proposition '" + name + "' does not occur in the model, whose propositions are " +
                (known.empty() ? "none" : known) + "; it would never be true");
    }
}

}  // namespace

SymbolMap::SymbolMap(const std::vector<std::string>& mdpPropositions, const Pdfa& pdfa)
    : bitOf_(mdpPropositions.size(), -1) {
    checkPropositionsInModel(mdpPropositions, pdfa);
    for (std::size_t i = 0; i < mdpPropositions.size(); ++i)
        for (std::size_t j = 0; j < pdfa.propositions().size(); ++j)
            if (mdpPropositions[i] == pdfa.propositions()[j]) bitOf_[i] = static_cast<int>(j);
}

base::InputError labelOutsideAlphabet(const Pdfa& pdfa, const std::string& stateName, Label label,
                                      const std::vector<std::string>& mdpPropositions) {
    return base::InputError(base::SourceLocation{pdfa.spec().source, pdfa.spec().alphabetLine, "alphabet"},
                            "the product meets MDP state " + stateName + " with the label " +
                                labelToString(label, mdpPropositions) + ", which is not in the PDFA's alphabet");
}

}  // namespace poplar::planner::detail
