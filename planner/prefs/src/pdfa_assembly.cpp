#include "poplar/prefs/pdfa_assembly.h"

#include <algorithm>

#include "poplar/prefs/guard_cover.h"

namespace poplar::planner {

PdfaSpec assemblePdfa(const Dfa& dfa, std::span<const Symbol> labels, const std::vector<std::string>& propositions,
                      std::vector<std::string> classNames, std::vector<std::pair<std::uint32_t, std::uint32_t>> better,
                      const std::string& source) {
    PdfaSpec spec;
    spec.source = source;
    spec.propositions = propositions;
    const std::size_t numLabels = std::size_t{1} << propositions.size();
    for (std::uint32_t q = 0; q < dfa.numStates(); ++q) spec.states.push_back("q" + std::to_string(q));
    spec.initial = 0;
    if (labels.size() < numLabels) spec.alphabet.assign(labels.begin(), labels.end());
    for (std::uint32_t q = 0; q < dfa.numStates(); ++q) {
        std::vector<std::uint32_t> targets;
        for (std::uint32_t k = 0; k < labels.size(); ++k) targets.push_back(dfa.step(q, k));
        std::sort(targets.begin(), targets.end());
        targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
        for (std::uint32_t t : targets) {
            // Labels outside the alphabet are don't-cares: the PDFA keeps its state on them.
            std::vector<GuardWant> want(numLabels, GuardWant::kDontCare);
            for (std::uint32_t k = 0; k < labels.size(); ++k)
                want[labels[k]] = dfa.step(q, k) == t ? GuardWant::kTrue : GuardWant::kFalse;
            spec.transitions.push_back({q, Guard::parse(coverGuard(want, propositions), propositions), t, 0});
        }
    }
    spec.classStates.resize(classNames.size());
    for (std::uint32_t q = 0; q < dfa.numStates(); ++q) spec.classStates[dfa.output[q]].push_back(q);
    spec.classNames = std::move(classNames);
    spec.better = std::move(better);
    return spec;
}

}  // namespace poplar::planner
