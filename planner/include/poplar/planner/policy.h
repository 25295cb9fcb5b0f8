#pragma once
/// \file
/// Memoryless policies on a SparseModel, and their exact evaluation.

#include <cstdint>
#include <vector>

#include "poplar/planner/product.h"
#include "poplar/planner/sparse_model.h"

namespace poplar::planner {

/// A memoryless policy on a SparseModel: deterministic (one chosen row per state, compact) or stochastic (a
/// probability per row, summing to 1 over each state's rows). Goal states have no rows and no choice.
class Policy {
  public:
    Policy() = default;
    /// The policy choosing row `choice[s]` (a global row id inside s's group) in every state with rows.
    static Policy deterministic(const SparseModel& model, std::vector<RowId> choice);
    /// The policy with probability rowProb[r] on row r; one-hot rows are stored deterministically.
    static Policy stochastic(const SparseModel& model, std::vector<double> rowProb);

    bool isDeterministic() const { return rowProb_.empty(); }
    /// mu(s)[r] for a row r of state s.
    double probability(StateId s, RowId r) const { return rowProb_.empty() ? (choice_[s] == r) : rowProb_[r]; }
    /// The chosen row of s (deterministic policies only).
    RowId chosenRow(StateId s) const;
    /// Number of states the policy covers.
    std::size_t numStates() const { return choice_.size(); }

  private:
    std::vector<RowId> choice_;    // per state (all policies: the most likely row)
    std::vector<double> rowProb_;  // per row; empty for deterministic policies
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
