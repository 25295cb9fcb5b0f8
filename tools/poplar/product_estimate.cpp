#include "product_estimate.h"

#include <algorithm>
#include <cstdio>

#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"

namespace poplar::cli {

ProductEstimate estimateProduct(const planner::LabeledMdp& mdp, const planner::Pdfa& pdfa, std::size_t maxStates) {
    const planner::SparseModel& m = mdp.model();
    const std::uint64_t nq = pdfa.numStates();
    ProductEstimate e;
    e.pairs = std::uint64_t{m.numStates()} * nq;
    e.states = std::min<std::uint64_t>(e.pairs, maxStates);
    const double fraction = e.pairs == 0 ? 0.0 : double(e.states) / double(e.pairs);
    e.rows = static_cast<std::uint64_t>(double(nq) * double(m.numRows()) * fraction);
    e.transitions = static_cast<std::uint64_t>(double(nq) * double(m.numTransitions()) * fraction);
    return e;
}

std::string describe(const ProductEstimate& e) {
    return "product memory estimate: at most " + std::to_string(e.states) + " states, " + std::to_string(e.rows) +
           " choices, " + std::to_string(e.transitions) + " transitions: about " + base::formatMiB(e.bytes()) +
           " (of which the (s, q) index of " + std::to_string(e.pairs) + " pairs: " + base::formatMiB(e.indexBytes()) +
           ")";
}

void announceProduct(const LoadedModel& model, std::size_t maxStates, bool verbose) {
    const ProductEstimate e = estimateProduct(model.mdp(), *model.pdfa, maxStates);
    if (verbose) std::printf("%s\n", describe(e).c_str());
    if (e.indexBytes() > model.memoryBudget)
        throw base::LimitError(model.where(), "the product's (s, q) index of " + std::to_string(e.pairs) +
                                                  " pairs needs " + base::formatMiB(e.indexBytes()) +
                                                  ", more than the limit of " + base::formatMiB(model.memoryBudget) +
                                                  " (--max-memory; default: the machine's memory or ulimit -v); use "
                                                  "a smaller MDP or PDFA");
}

}  // namespace poplar::cli
