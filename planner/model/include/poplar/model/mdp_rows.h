#pragma once
/// \file
/// An MDP whose rows are read state by state, stored or generated on demand: the input of the implicit product
/// (poplar/product/product_space.h). A LabeledMdp is one (`StoredMdpRows`, no copies); a model with structure
/// (the garden's independent factors) generates its rows instead of storing them.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "poplar/model/labeled_mdp.h"
#include "poplar/model/sparse_model.h"
#include "poplar/model/structure.h"

namespace poplar::planner {

/// The rows of one state: row k has action actions[k] and the entries [rowStart[k], rowStart[k + 1]) of
/// `successors` and `probabilities` (offsets into those arrays, which may be a stored model's whole arrays).
struct StateRows {
    std::span<const ActionId> actions;
    std::span<const std::uint32_t> rowStart;  ///< actions.size() + 1 offsets
    const StateId* successors = nullptr;
    const double* probabilities = nullptr;

    std::size_t numRows() const { return actions.size(); }
    std::size_t numEntries() const { return rowStart.empty() ? 0 : rowStart.back() - rowStart.front(); }
};

/// Storage for rows that a source generates; one per thread, reused from state to state.
struct RowScratch {
    std::vector<ActionId> actions;
    std::vector<std::uint32_t> rowStart{0};
    std::vector<StateId> successors;
    std::vector<double> probabilities;

    /// Starts a new state (no rows).
    void clear();
    /// Opens a row with the given action.
    void startRow(ActionId action);
    /// Adds an entry to the open row.
    void add(StateId successor, double probability);
    /// The rows added since clear().
    StateRows rows() const { return {actions, rowStart, successors.data(), probabilities.data()}; }
};

/// A number of MDP states and transitions.
struct MdpSize {
    std::size_t states = 0;
    std::size_t transitions = 0;
};

/// A terminating labeled MDP read state by state (the rules of LabeledMdp hold; the source guarantees them).
/// Implementations must allow concurrent calls from several threads, each with its own RowScratch.
class MdpRows {
  public:
    virtual ~MdpRows() = default;

    /// States are 0 .. numStates() - 1; some may be unreachable from the initial state.
    virtual StateId numStates() const = 0;
    virtual StateId initial() const = 0;
    virtual StateId terminal() const = 0;
    virtual const std::vector<std::string>& propositions() const = 0;
    virtual Label label(StateId s) const = 0;
    virtual const std::vector<std::string>& actionNames() const = 0;
    virtual std::uint32_t numChoices(StateId s) const = 0;
    /// The rows of s, in `scratch` or in the source's own storage; valid until the next call with `scratch`.
    virtual StateRows rows(StateId s, RowScratch& scratch) const = 0;
    /// The levels of an acyclic MDP; nullptr when the MDP has a cycle.
    virtual const Levels* levels() const = 0;
    virtual std::string stateName(StateId s) const = 0;
    /// The number of states and transitions that plan.json reports: for a stored model all of them; empty when
    /// the source means its reachable part (the product's construction then counts it).
    virtual std::optional<MdpSize> storedSize() const = 0;
    /// The bytes the MDP keeps in memory (its arrays and levels), for memory budgets.
    virtual std::uint64_t bytes() const = 0;
};

/// A LabeledMdp as an MdpRows: its rows are spans into its arrays. Levels are computed once (longest path to
/// the termination state).
class StoredMdpRows final : public MdpRows {
  public:
    explicit StoredMdpRows(const LabeledMdp& mdp);

    StateId numStates() const override { return mdp_.numStates(); }
    StateId initial() const override { return mdp_.initial(); }
    StateId terminal() const override { return mdp_.terminal(); }
    const std::vector<std::string>& propositions() const override { return mdp_.propositions(); }
    Label label(StateId s) const override { return mdp_.label(s); }
    const std::vector<std::string>& actionNames() const override { return mdp_.model().actionNames(); }
    std::uint32_t numChoices(StateId s) const override { return mdp_.model().numChoices(s); }
    StateRows rows(StateId s, RowScratch& scratch) const override;
    const Levels* levels() const override { return levels_ ? &*levels_ : nullptr; }
    std::string stateName(StateId s) const override { return mdp_.stateName(s); }
    std::optional<MdpSize> storedSize() const override {
        return MdpSize{mdp_.numStates(), mdp_.model().numTransitions()};
    }
    std::uint64_t bytes() const override { return mdp_.bytes() + (levels_ ? levels_->bytes() : 0); }

  private:
    const LabeledMdp& mdp_;
    std::optional<Levels> levels_;
};

}  // namespace poplar::planner
