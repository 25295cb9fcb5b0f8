#pragma once
/// \file
/// Terminating labeled MDP (Definition 1 of the paper): a SparseModel with a unique termination state s_bot
/// (no actions, label epsilon) and labels as bitsets over at most 64 atomic propositions.

#include <cstdint>
#include <string>
#include <vector>

#include "poplar/model/sparse_model.h"

namespace poplar::planner {

/// Bitset over the atomic propositions (bit i = proposition i).
using Label = std::uint64_t;
inline constexpr std::size_t kMaxPropositions = 64;

/// A validated terminating labeled MDP. Construction throws ModelError on a violated requirement.
class LabeledMdp {
  public:
    /// Validates: probabilities in (0, 1], rows sum to 1 within 1e-9, exactly one state without actions (the
    /// terminal one), every other state has an action, terminal reachable from the initial state, at most 64
    /// propositions. `stateNames` may be empty (names are then the indices).
    LabeledMdp(SparseModel model, std::vector<std::string> propositions, std::vector<Label> labels, StateId terminal,
               std::vector<std::string> stateNames = {});

    const SparseModel& model() const { return model_; }
    const std::vector<std::string>& propositions() const { return propositions_; }
    Label label(StateId s) const { return labels_[s]; }
    const std::vector<Label>& labels() const { return labels_; }
    StateId terminal() const { return terminal_; }
    StateId initial() const { return model_.initial(); }
    StateId numStates() const { return model_.numStates(); }
    /// A readable name of state s (from the model's source, or its index).
    std::string stateName(StateId s) const;
    const std::vector<std::string>& stateNames() const { return stateNames_; }
    /// The bytes of its arrays (the sparse model, labels and state names), for memory budgets.
    std::uint64_t bytes() const;

  private:
    SparseModel model_;
    std::vector<std::string> propositions_;
    std::vector<Label> labels_;
    StateId terminal_;
    std::vector<std::string> stateNames_;
};

/// Names of the propositions set in `label`, joined by ','; "{}" for the empty set.
std::string labelToString(Label label, const std::vector<std::string>& propositions);

}  // namespace poplar::planner
