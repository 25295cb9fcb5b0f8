#pragma once
/// \file
/// Memoryless policies on a SparseModel, and their exact evaluation.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "poplar/model/sparse_model.h"
#include "poplar/product/product.h"

namespace poplar::planner {

/// Choices that many deterministic policies of one model have in common: a base row for every state and, for
/// the states where the policies differ, a slot in each policy's own choices.
struct SharedChoices {
    static constexpr std::uint32_t kNoSlot = UINT32_MAX;
    std::vector<RowId> base;          ///< per state: the row taken unless the state has a slot
    std::vector<std::uint32_t> slot;  ///< per state: index into a policy's own choices, or kNoSlot
    std::vector<StateId> states;      ///< slot -> state
};

/// A memoryless policy on a SparseModel: deterministic (one chosen row per state, compact) or stochastic (a
/// probability per row, summing to 1 over each state's rows). Goal states have no rows and no choice.
class Policy {
  public:
    Policy() = default;
    /// The policy choosing row `choice[s]` (a global row id inside s's group) in every state with rows.
    static Policy deterministic(const SparseModel& model, std::vector<RowId> choice);
    /// The deterministic policy taking shared->base[s], except at the slotted states: own[slot] there. Stores
    /// only `own`, so that many policies that differ at few states are cheap.
    static Policy deterministic(const SparseModel& model, std::shared_ptr<const SharedChoices> shared,
                                std::vector<RowId> own);
    /// The same on a model whose state s owns the rows [groupStart[s], groupStart[s + 1]) (a model whose rows
    /// are not stored, such as an implicit product).
    static Policy deterministic(std::span<const RowId> groupStart, std::shared_ptr<const SharedChoices> shared,
                                std::vector<RowId> own);
    /// The policy with probability rowProb[r] on row r; one-hot rows are stored deterministically.
    static Policy stochastic(const SparseModel& model, std::vector<double> rowProb);

    bool isDeterministic() const { return rowProb_.empty(); }
    /// mu(s)[r] for a row r of state s.
    double probability(StateId s, RowId r) const { return rowProb_.empty() ? (row(s) == r) : rowProb_[r]; }
    /// The chosen row of s (deterministic policies only).
    RowId chosenRow(StateId s) const;
    /// Number of states the policy covers.
    std::size_t numStates() const { return shared_ ? shared_->base.size() : choice_.size(); }

  private:
    RowId row(StateId s) const {
        if (!shared_) return choice_[s];
        const std::uint32_t k = shared_->slot[s];
        return k == SharedChoices::kNoSlot ? shared_->base[s] : choice_[k];
    }
    std::vector<RowId> choice_;                    // per state, or per slot of shared_ (the most likely row)
    std::shared_ptr<const SharedChoices> shared_;  // deterministic policies only
    std::vector<double> rowProb_;                  // per row; empty for deterministic policies
};

/// Outcome of evaluating a policy: the probability of ending in each class, and V_i for every objective.
struct Evaluation {
    std::vector<double> outcomes;  ///< per class
    std::vector<double> value;     ///< per objective
};

/// Exact evaluation from the product's initial state: a backward sweep on acyclic products, a sparse LU solve
/// (Eigen) of the policy's linear equations otherwise. Throws ModelError if the policy is not proper.
Evaluation evaluatePolicy(const Product& product, const Objectives& objectives, const Policy& policy);

/// Expected number of visits of every state from x0 under the policy (the occupation measure).
std::vector<double> occupationMeasure(const Product& product, const Policy& policy);

}  // namespace poplar::planner
