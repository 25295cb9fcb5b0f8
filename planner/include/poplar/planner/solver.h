#pragma once
/// \file
/// Weighted-sum solver of the multi-objective product MDP: maximise the expected goal value sum_{i: x in Z_i} w_i.

#include <optional>
#include <vector>

#include "poplar/planner/policy.h"
#include "poplar/planner/product.h"

namespace poplar::planner {

struct SolverOptions {
    double tieTolerance = 1e-12;  ///< actions within this of the best are tied; the lowest row wins
    double precision = 1e-12;     ///< interval iteration stops when upper - lower <= precision (cyclic models)
    std::size_t maxIterations = 1'000'000;
    /// When some weight is zero (or always), break ties among optimal actions lexicographically by the sum of
    /// all objectives, so that corner weights never give a weakly dominated policy.
    bool lexicographicTies = true;
    std::size_t threads = 1;  ///< solveMany spreads batches of 8 weight vectors over this many threads
};

/// Result of one weighted solve.
struct WeightedResult {
    std::vector<double> weights;
    Policy policy;                 ///< deterministic memoryless
    std::vector<double> value;     ///< V_i per objective
    std::vector<double> outcomes;  ///< probability of each class
    double scalarValue = 0;        ///< sum_i w_i V_i at x0
    double gap = 0;                ///< interval-iteration gap (0 for the exact acyclic sweep)
    double lower = 0, upper = 0;   ///< bounds on the optimal weighted value at x0 (equal for the exact sweep)
    bool exact = true;             ///< solved by one backward sweep
    std::size_t iterations = 0;
};

/// Solver bound to one product: analyses it once (acyclic? improper states?) and then solves many weights.
class WeightedSolver {
  public:
    /// Throws ModelError naming states when an end component avoids the goal states (Assumption 1 violated).
    WeightedSolver(const Product& product, const Objectives& objectives, SolverOptions options = {});

    WeightedResult solve(const std::vector<double>& weights) const;
    /// Solves many weight vectors; on acyclic products up to 8 share one sweep. Each result equals solve()'s.
    std::vector<WeightedResult> solveMany(const std::vector<std::vector<double>>& weights) const;
    bool acyclic() const { return order_.has_value(); }
    /// Objectives whose value is the same for every policy because of which classes the product can reach:
    /// Z_i contains all reachable goal classes (always 1) or none (always 0). Zero weights on them never
    /// trigger the lexicographic tie pass.
    const std::vector<bool>& structurallyConstant() const { return structurallyConstant_; }
    const Product& product() const { return product_; }
    const Objectives& objectives() const { return objectives_; }

  private:
    bool needsTiePass(const std::vector<double>& weights) const;
    void finish(WeightedResult& res) const;
    void solveAcyclic(const std::vector<std::vector<double>>& weights, std::size_t begin, std::size_t end,
                      std::vector<WeightedResult>& out) const;
    WeightedResult solveCyclic(const std::vector<double>& weights) const;

    const Product& product_;
    const Objectives& objectives_;
    SolverOptions options_;
    std::optional<std::vector<StateId>> order_;
    std::vector<bool> structurallyConstant_;
};

}  // namespace poplar::planner
