#pragma once
// Random class preferences, PDFAs built in code for their class preference alone, and class masks as name sets.

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "poplar/automata/guard.h"
#include "poplar/automata/pdfa.h"
#include "poplar/base/random.h"

namespace poplar::test {

/// A random strict partial order on k classes, transitively closed: better[c] = classes preferred to c.
inline std::vector<planner::ClassMask> randomOrder(std::size_t k, base::CounterRng& rng) {
    std::vector<planner::ClassMask> better(k, 0);
    // Class a can be better than b only if a < b: acyclic by construction.
    for (std::size_t b = 0; b < k; ++b)
        for (std::size_t a = 0; a < b; ++a)
            if (rng.uniform() < 0.4) better[b] |= planner::ClassMask{1} << a;
    for (std::size_t b = 0; b < k; ++b)  // closure in topological (index) order
        for (std::size_t a = 0; a < b; ++a)
            if ((better[b] >> a) & 1u) better[b] |= better[a];
    return better;
}

/// One state and one class per class index, each state looping on "true"; pairs are (preferred, less preferred).
inline planner::PdfaSpec classGraphSpec(std::uint32_t classes,
                                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    planner::PdfaSpec spec;
    for (std::uint32_t c = 0; c < classes; ++c) {
        spec.states.push_back("s" + std::to_string(c));
        spec.classNames.push_back("k" + std::to_string(c));
        spec.classStates.push_back({c});
        spec.transitions.push_back({c, planner::Guard::parse("true", {}), c, 0});
    }
    spec.better = pairs;
    return spec;
}

/// The PDFA of classGraphSpec whose preference is `better` (better[c] = mask of the classes preferred to c).
inline planner::Pdfa pdfaOfOrder(const std::vector<planner::ClassMask>& better) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t b = 0; b < better.size(); ++b)
        for (std::uint32_t a = 0; a < better.size(); ++a)
            if ((better[b] >> a) & 1u) pairs.emplace_back(a, b);
    return planner::Pdfa(classGraphSpec(std::uint32_t(better.size()), pairs));
}

/// The names of the classes in `mask`.
inline std::set<std::string> classSet(const planner::Pdfa& pdfa, planner::ClassMask mask) {
    std::set<std::string> out;
    for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c)
        if ((mask >> c) & 1u) out.insert(pdfa.classNames()[c]);
    return out;
}

}  // namespace poplar::test
