#include "poplar/product/product_space.h"

#include <algorithm>
#include <atomic>
#include <new>

#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"
#include "poplar/base/parallel.h"
#include "symbol_map.h"

namespace poplar::planner {

namespace {

/// Ranges of a level handed to the threads: enough for balance, few enough to keep each one long.
constexpr std::size_t kChunksPerLevel = 64;

/// Throws LimitError at the model's file and line when `bytes` for `what` exceed the budget (--max-memory).
void checkBudget(const ProductOptions& options, std::uint64_t bytes, const std::string& what) {
    if (bytes > options.maxBytes)
        throw base::LimitError(options.source, what + " needs " + base::formatMiB(bytes) + ", more than the limit of " +
                                                   base::formatMiB(options.maxBytes) +
                                                   " (--max-memory); use a smaller MDP or PDFA");
}

/// The PDFA states reached from the states in `mask` by one symbol.
std::uint64_t image(const Pdfa& pdfa, std::uint64_t mask, std::uint32_t symbol) {
    std::uint64_t out = 0;
    for (; mask != 0; mask &= mask - 1) out |= std::uint64_t{1} << pdfa.next(__builtin_ctzll(mask), symbol);
    return out;
}

}  // namespace

bool ProductSpace::supports(const MdpRows& mdp, const Pdfa& pdfa) {
    return mdp.levels() != nullptr && pdfa.numStates() <= 64;
}

ProductSpace::ProductSpace(const MdpRows& mdp, const Pdfa& pdfa, const ProductOptions& options)
    : mdp_(&mdp), pdfa_(&pdfa), levels_(mdp.levels()), terminal_(mdp.terminal()) {
    POPLAR_ASSERT(supports(mdp, pdfa), "the implicit product needs an acyclic MDP and at most 64 PDFA states");
    const std::uint64_t n = mdp.numStates();
    checkBudget(options, n * kBytesPerMdpState, "exploring the product of " + std::to_string(n) + " MDP states");
    const detail::SymbolMap toSymbol(mdp.propositions(), pdfa);
    try {
        perMdp_.resize(n);
        base::forEachRange(n, 64, options.threads, [&](std::size_t, std::size_t begin, std::size_t end) {
            for (std::size_t s = begin; s < end; ++s) perMdp_[s].symbol = toSymbol(mdp.label(StateId(s)));
        });
        explore(options);
        number(options);
    } catch (const std::bad_alloc&) {
        throw base::LimitError(options.source, "out of memory while exploring the product of " + std::to_string(n) +
                                                   " MDP states; use a smaller MDP or PDFA, or more memory");
    }
}

void ProductSpace::explore(const ProductOptions& options) {
    const StateId s0 = mdp_->initial();
    perMdp_[s0].mask = std::uint64_t{1} << step(pdfa_->initial(), s0);
    // Level by level from the top: a state's mask is complete once every level above it is done.
    std::atomic<std::uint64_t> states{0}, mdpTransitions{0}, rows{0}, transitions{0};
    std::size_t done = 0;
    levelTransitions_.assign(levels_->numLevels(), 0);
    for (std::size_t level = levels_->numLevels(); level-- > 0;) {
        const std::uint64_t before = transitions.load();
        const std::size_t begin = levels_->start[level], count = levels_->start[level + 1] - begin;
        base::forEachRange(count, kChunksPerLevel, options.threads, [&](std::size_t, std::size_t from, std::size_t to) {
            RowScratch scratch;
            std::uint64_t localStates = 0, localMdp = 0, localRows = 0, localTransitions = 0;
            for (std::size_t pos = begin + from; pos < begin + to; ++pos) {
                const StateId s = levels_->state(pos);
                const std::uint64_t m = std::atomic_ref<std::uint64_t>(perMdp_[s].mask).load(std::memory_order_relaxed);
                if (m == 0) continue;
                const StateRows r = mdp_->rows(s, scratch);
                const std::uint64_t pairs = __builtin_popcountll(m);
                ++localStates;
                localMdp += r.numEntries();
                localRows += pairs * r.numRows();
                localTransitions += pairs * r.numEntries();
                // Most successors share a label: the image of m is recomputed only when the symbol changes.
                std::uint32_t symbol = UINT32_MAX;
                std::uint64_t symbolImage = 0;
                for (std::uint32_t e = r.rowStart.front(); e < r.rowStart.back(); ++e) {
                    const StateId t = r.successors[e];
                    if (t != terminal_ && perMdp_[t].symbol != symbol) {
                        symbol = perMdp_[t].symbol;
                        symbolImage = image(*pdfa_, m, symbol);
                    }
                    const std::uint64_t reached = t == terminal_ ? m : symbolImage;
                    std::atomic_ref<std::uint64_t> target(perMdp_[t].mask);
                    if ((target.load(std::memory_order_relaxed) & reached) != reached)
                        target.fetch_or(reached, std::memory_order_relaxed);
                }
            }
            states += localStates;
            mdpTransitions += localMdp;
            rows += localRows;
            transitions += localTransitions;
        });
        levelTransitions_[level] = transitions.load() - before;
        done += count;
        if (options.progress) options.progress(done, mdp_->numStates());
    }
    // The termination state (on level 0, without rows) was counted there if reached.
    reachableMdp_ = {static_cast<std::size_t>(states.load()), static_cast<std::size_t>(mdpTransitions.load())};
    rows_ = rows;
    transitions_ = transitions;
}

void ProductSpace::number(const ProductOptions& options) {
    std::uint64_t total = 0;
    for (const PerMdpState& m : perMdp_) total += __builtin_popcountll(m.mask);
    if (total > options.maxStates)
        throw base::LimitError(options.source,
                               "the product exceeds --max-states = " + std::to_string(options.maxStates) +
                                   " states (it has " + std::to_string(total) + ")");
    if (total >= UINT32_MAX) throw base::LimitError(options.source, "the product has more than 2^32 states");
    if (rows_ >= UINT32_MAX) throw base::LimitError(options.source, "the product has more than 2^32 choices");
    checkBudget(options, total * kBytesPerState, "the product's " + std::to_string(total) + " states");
    levelRange_.assign(levels_->numLevels(), {});
    mdpState_.reserve(total);
    pdfaState_.reserve(total);
    groupStart_.reserve(total + 1);
    for (std::size_t level = levels_->numLevels(); level-- > 0;) {
        levelRange_[level].begin = numStates();
        for (std::size_t pos = levels_->start[level]; pos < levels_->start[level + 1]; ++pos) {
            const StateId s = levels_->state(pos);
            PerMdpState& m = perMdp_[s];
            m.first = numStates();
            if (m.mask != 0 && s != terminal_ && !pdfa_->inAlphabet(m.symbol))
                throw detail::labelOutsideAlphabet(*pdfa_, mdp_->stateName(s), mdp_->label(s), mdp_->propositions());
            const std::uint32_t choices = m.mask ? mdp_->numChoices(s) : 0;
            for (std::uint64_t q = m.mask; q != 0; q &= q - 1) {
                mdpState_.push_back(s);
                pdfaState_.push_back(static_cast<std::uint32_t>(__builtin_ctzll(q)));
                groupStart_.push_back(groupStart_.back() + choices);
            }
        }
        levelRange_[level].end = numStates();
    }
    const StateId s0 = mdp_->initial();
    initial_ = index(s0, step(pdfa_->initial(), s0));
}

// index's popcount is a libgcc call on baseline x86-64: the loop is also compiled with the popcnt instruction,
// chosen at load time when the processor has it.
[[gnu::target_clones("popcnt", "default")]] void ProductSpace::successors(const StateRows& rows, std::uint32_t q,
                                                                          std::vector<StateId>& out) const {
    const std::uint32_t begin = rows.rowStart.front(), end = rows.rowStart.back();
    out.resize(end - begin);
    for (std::uint32_t e = begin; e < end; ++e) {
        const StateId t = rows.successors[e];
        out[e - begin] = index(t, step(q, t));
    }
}

void ProductSpace::forEachLevelUp(std::size_t threads, std::size_t chunks, const VisitFn& visit,
                                  const std::function<void(std::size_t)>& levelDone) const {
    for (std::size_t level = 0; level < levels_->numLevels(); ++level) {
        const std::size_t begin = levels_->start[level], count = levels_->start[level + 1] - begin;
        base::forEachRange(count, chunks, threads, [&](std::size_t chunk, std::size_t from, std::size_t to) {
            RowScratch scratch;
            for (std::size_t pos = begin + from; pos < begin + to; ++pos) {
                const StateId s = levels_->state(pos);
                if (perMdp_[s].mask != 0) visit(chunk, s, mdp_->rows(s, scratch));
            }
        });
        levelDone(level);
    }
}

std::uint64_t ProductSpace::bytes() const {
    return perMdp_.capacity() * sizeof(PerMdpState) + levelRange_.capacity() * sizeof(StateRange) +
           levelTransitions_.capacity() * sizeof(std::uint64_t) + mdpState_.capacity() * sizeof(StateId) +
           pdfaState_.capacity() * sizeof(std::uint32_t) + groupStart_.capacity() * sizeof(RowId);
}

std::string ProductSpace::stateName(StateId x) const {
    return "(" + mdp_->stateName(mdpState_[x]) + ", " + pdfa_->states()[pdfaState_[x]] + ")";
}

std::vector<ClassMask> reachableClasses(const Pdfa& pdfa) {
    const std::uint32_t nq = pdfa.numStates();
    const std::uint32_t symbols = std::uint32_t{1} << pdfa.propositions().size();
    std::vector<std::uint64_t> next(nq, 0);  // the states one symbol away (nq <= 64)
    POPLAR_ASSERT(nq <= 64, "at most 64 PDFA states");
    for (std::uint32_t q = 0; q < nq; ++q)
        for (std::uint32_t a = 0; a < symbols; ++a) next[q] |= std::uint64_t{1} << pdfa.next(q, a);
    std::vector<ClassMask> out(nq, 0);
    for (std::uint32_t q = 0; q < nq; ++q) {
        std::uint64_t reached = std::uint64_t{1} << q, frontier = reached;
        while (frontier != 0) {
            std::uint64_t grown = 0;
            for (std::uint64_t m = frontier; m != 0; m &= m - 1) grown |= next[__builtin_ctzll(m)];
            frontier = grown & ~reached;
            reached |= grown;
        }
        for (std::uint64_t m = reached; m != 0; m &= m - 1) out[q] |= ClassMask{1} << pdfa.classOf(__builtin_ctzll(m));
    }
    return out;
}

}  // namespace poplar::planner
