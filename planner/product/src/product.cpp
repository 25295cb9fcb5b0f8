#include "poplar/product/product.h"

#include <algorithm>
#include <new>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"
#include "symbol_map.h"

namespace poplar::planner {

namespace {

/// The LimitError of a build that outgrew its memory: after `states` product states, `bytes` held (0: an allocation
/// failed).
base::LimitError memoryLimit(const ProductOptions& options, std::size_t states, std::uint64_t bytes) {
    const std::string limit =
        options.maxBytes == UINT64_MAX ? "" : " (the limit is " + base::formatMiB(options.maxBytes) + ", --max-memory)";
    const std::string what = bytes == 0 ? "an allocation failed" : "its arrays hold " + base::formatMiB(bytes);
    return base::LimitError(options.source, "the product ran out of memory after " + std::to_string(states) +
                                                " states: " + what + limit + "; use a smaller MDP or PDFA");
}

Product buildReachable(const LabeledMdp& mdp, const Pdfa& pdfa, const ProductOptions& options, std::size_t& states);

}  // namespace

Product buildProduct(const LabeledMdp& mdp, const Pdfa& pdfa, const ProductOptions& options) {
    std::size_t states = 0;
    try {
        return buildReachable(mdp, pdfa, options, states);
    } catch (const std::bad_alloc&) {
        throw memoryLimit(options, states, 0);
    }
}

namespace {

/// The breadth-first build; `states` follows the number of product states discovered.
Product buildReachable(const LabeledMdp& mdp, const Pdfa& pdfa, const ProductOptions& options, std::size_t& states) {
    const SparseModel& m = mdp.model();
    const std::uint32_t nq = pdfa.numStates();
    const std::size_t pairs = std::size_t(m.numStates()) * nq;
    if (pairs > (std::size_t{1} << 32) - 2)
        throw base::LimitError(options.source, "product of " + std::to_string(m.numStates()) + " MDP states and " +
                                                   std::to_string(nq) + " PDFA states is too large to index");
    const detail::SymbolMap toSymbol(mdp.propositions(), pdfa);
    std::vector<std::uint32_t> symbol(m.numStates());
    for (StateId s = 0; s < m.numStates(); ++s) symbol[s] = toSymbol(mdp.label(s));
    const StateId bot = mdp.terminal();

    // next PDFA state after entering s from q; L(s_bot) = epsilon leaves q unchanged. A label outside the PDFA's
    // alphabet is an error.
    auto step = [&](std::uint32_t q, StateId s) {
        if (s == bot) return q;
        if (!pdfa.inAlphabet(symbol[s]))
            throw detail::labelOutsideAlphabet(pdfa, mdp.stateName(s), mdp.label(s), mdp.propositions());
        return pdfa.next(q, symbol[s]);
    };

    Product p;
    p.numClasses = pdfa.numClasses();
    std::vector<StateId> index(pairs, UINT32_MAX);
    static_assert(sizeof(decltype(index)::value_type) == Product::kBytesPerIndexPair, "Product documents this index");
    auto discover = [&](StateId s, std::uint32_t q) -> StateId {
        StateId& slot = index[std::size_t(s) * nq + q];
        if (slot == UINT32_MAX) {
            if (p.mdpState.size() >= options.maxStates)
                throw base::LimitError(options.source, "the product exceeds --max-states = " +
                                                           std::to_string(options.maxStates) + " states");
            slot = static_cast<StateId>(p.mdpState.size());
            p.mdpState.push_back(s);
            p.pdfaState.push_back(q);
        }
        return slot;
    };

    SparseModelBuilder builder;
    // Checked every 4096 states: the bytes held so far against the budget.
    auto checkMemory = [&] {
        const std::uint64_t bytes = index.capacity() * sizeof(StateId) + builder.bytesAllocated() +
                                    (p.mdpState.capacity() + p.pdfaState.capacity()) * sizeof(StateId);
        if (bytes > options.maxBytes) throw memoryLimit(options, p.mdpState.size(), bytes);
    };
    builder.setActionNames(m.actionNames());
    builder.setMergeDuplicates(false);  // distinct s' give distinct (s', q')
    const StateId x0 = discover(m.initial(), step(pdfa.initial(), m.initial()));
    std::size_t reportedAt = 0;
    for (StateId x = 0; x < p.mdpState.size(); ++x) {  // BFS: the discovery order is the queue
        if (x % 4096 == 0) {
            states = p.mdpState.size();
            checkMemory();
        }
        const StateId s = p.mdpState[x];
        const std::uint32_t q = p.pdfaState[x];
        builder.startState();
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            builder.startRow(m.action(r));
            const auto succ = m.successors(r);
            const auto prob = m.probabilities(r);
            for (std::size_t k = 0; k < succ.size(); ++k)
                builder.addEntry(discover(succ[k], step(q, succ[k])), prob[k]);
        }
        if (options.progress && x - reportedAt >= 65536) {
            options.progress(x, p.mdpState.size());
            reportedAt = x;
        }
    }
    p.model = std::move(builder).build(x0);
    p.goalClass.assign(p.mdpState.size(), Product::kNotGoal);
    for (StateId x = 0; x < p.mdpState.size(); ++x)
        if (p.mdpState[x] == bot) p.goalClass[x] = pdfa.classOf(p.pdfaState[x]);
    if (options.progress) options.progress(p.mdpState.size(), p.mdpState.size());
    return p;
}

}  // namespace

std::string productStateName(const Product& product, const LabeledMdp& mdp, const Pdfa& pdfa, StateId x) {
    return "(" + mdp.stateName(product.mdpState[x]) + ", " + pdfa.states()[product.pdfaState[x]] + ")";
}

std::vector<double> Objectives::valueOf(const std::vector<double>& outcomes) const {
    std::vector<double> v(size(), 0.0);
    for (std::size_t i = 0; i < size(); ++i)
        for (std::size_t c = 0; c < outcomes.size(); ++c)
            if ((classes[i] >> c) & 1u) v[i] += outcomes[c];
    return v;
}

}  // namespace poplar::planner
