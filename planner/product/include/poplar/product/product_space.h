#pragma once
/// \file
/// The reachable product of an acyclic MDP and a PDFA without its transitions (the implicit product): which
/// pairs (s, q) are reachable, their numbering, row groups and sizes. A product row (x, a) with x = (s, q) has
/// exactly the entries of the MDP row (s, a), with the same probabilities, each successor s' remapped to
/// (s', delta(q, L(s'))) (distinct s' give distinct product states), so a solver reads the MDP's rows and remaps
/// them instead of storing a copy. Sizes are those of buildProduct's product (the same reachable states, rows and
/// transitions); only the numbering differs.

#include <cstdint>
#include <functional>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"

namespace poplar::planner {

/// A range of product state ids.
struct StateRange {
    StateId begin = 0, end = 0;
};

class ProductSpace {
  public:
    /// Whether the implicit product can be built: the MDP is acyclic (it has levels) and the PDFA has at most 64
    /// states.
    static bool supports(const MdpRows& mdp, const Pdfa& pdfa);

    /// Explores the reachable pairs level by level from x0 = (s0, delta(iota, L(s0))), on options.threads
    /// threads (the result does not depend on them). Throws LimitError when the product has more than
    /// options.maxStates states or its arrays need more than the machine's memory, before allocating them.
    /// Requires supports(mdp, pdfa). The space refers to `mdp` and `pdfa`, which must outlive it.
    ProductSpace(const MdpRows& mdp, const Pdfa& pdfa, const ProductOptions& options = {});

    const MdpRows& mdp() const { return *mdp_; }
    const Pdfa& pdfa() const { return *pdfa_; }

    /// Product states are numbered level by level from the top (x0's level) down, within a level by the MDP's
    /// level order and then by q; every successor has a larger id, the goal states come last.
    StateId numStates() const { return static_cast<StateId>(mdpState_.size()); }
    RowId numRows() const { return groupStart_.back(); }
    std::uint64_t numTransitions() const { return transitions_; }
    StateId initial() const { return initial_; }
    std::uint32_t numClasses() const { return pdfa_->numClasses(); }
    /// The reachable part of the MDP: its states (the termination state included) and their transitions.
    MdpSize reachableMdp() const { return reachableMdp_; }

    StateId mdpState(StateId x) const { return mdpState_[x]; }
    std::uint32_t pdfaState(StateId x) const { return pdfaState_[x]; }
    bool isGoal(StateId x) const { return mdpState_[x] == terminal_; }
    /// The class of goal state x.
    std::uint32_t goalClass(StateId x) const { return pdfa_->classOf(pdfaState_[x]); }
    /// Product state x owns the product rows [groupStart[x], groupStart[x + 1]), one per row of its MDP state.
    const std::vector<RowId>& groupStart() const { return groupStart_; }

    /// The PDFA states q with (s, q) reachable, as a bit mask; 0 when s is unreachable.
    std::uint64_t pdfaMask(StateId s) const { return perMdp_[s].mask; }
    /// The product state of the reachable pair (s, q).
    StateId index(StateId s, std::uint32_t q) const {
        const PerMdpState& m = perMdp_[s];
        return m.first + static_cast<StateId>(__builtin_popcountll(m.mask & ((std::uint64_t{1} << q) - 1)));
    }
    /// The PDFA state after entering s from q: delta(q, L(s)), and q itself at the termination state.
    std::uint32_t step(std::uint32_t q, StateId s) const {
        return s == terminal_ ? q : pdfa_->next(q, perMdp_[s].symbol);
    }
    /// The MDP's levels; product level l holds the product states of the MDP states of level l.
    const Levels& levels() const { return *levels_; }
    StateRange levelRange(std::size_t level) const { return levelRange_[level]; }
    /// The product transitions of the product states of level `level`.
    std::uint64_t levelTransitions(std::size_t level) const { return levelTransitions_[level]; }
    /// The bytes of the space's arrays.
    std::uint64_t bytes() const;

    /// The product successors of the product state (s, q) with MDP rows `rows` (those of s): out[e] for the e-th
    /// entry of the rows, in order.
    void successors(const StateRows& rows, std::uint32_t q, std::vector<StateId>& out) const;

    /// visit(chunk, s, rows) for one reachable MDP state s and its rows; its product states are (s, q) for q in
    /// pdfaMask(s).
    using VisitFn = std::function<void(std::size_t chunk, StateId s, const StateRows& rows)>;
    /// For each level from the bottom (the goal states) up: visit every reachable MDP state of the level, the
    /// level split into `chunks` ranges of its states run on up to `threads` threads (each range in order, on one
    /// thread, with its own RowScratch), then levelDone(level) on the calling thread. Successors lie on
    /// lower levels, so a visit may read what the visits of lower levels wrote.
    void forEachLevelUp(std::size_t threads, std::size_t chunks, const VisitFn& visit,
                        const std::function<void(std::size_t level)>& levelDone) const;

    /// Readable "(s, q)" name of product state x.
    std::string stateName(StateId x) const;

  private:
    void explore(const ProductOptions& options);
    void number(const ProductOptions& options);

    const MdpRows* mdp_;
    const Pdfa* pdfa_;
    const Levels* levels_;
    StateId terminal_;  // the MDP's termination state (MdpRows::terminal is virtual)
    // What the product keeps per MDP state, together: a successor's remapping reads all of it.
    struct PerMdpState {
        std::uint64_t mask = 0;    // the reachable q
        StateId first = 0;         // when reachable: the product state of its lowest q
        std::uint32_t symbol = 0;  // its label over the PDFA's propositions
    };
    std::vector<PerMdpState> perMdp_;
    std::vector<StateRange> levelRange_;
    std::vector<std::uint64_t> levelTransitions_;
    std::vector<StateId> mdpState_;
    std::vector<std::uint32_t> pdfaState_;
    std::vector<RowId> groupStart_{0};
    StateId initial_ = 0;
    std::uint64_t rows_ = 0, transitions_ = 0;
    MdpSize reachableMdp_;

  public:
    /// Bytes of the arrays per MDP state and per product state, for memory estimates.
    static constexpr std::size_t kBytesPerMdpState = sizeof(PerMdpState);
    static constexpr std::size_t kBytesPerState = sizeof(decltype(mdpState_)::value_type) +
                                                  sizeof(decltype(pdfaState_)::value_type) +
                                                  sizeof(decltype(groupStart_)::value_type);
};

/// Per PDFA state q (at most 64), the classes of the states reachable from q over any symbols (q's included): a
/// state whose mask has one bit always ends in that class.
std::vector<ClassMask> reachableClasses(const Pdfa& pdfa);

}  // namespace poplar::planner
