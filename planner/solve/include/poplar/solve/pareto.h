#pragma once
/// \file
/// Pareto fronts of the multi-objective product MDP: the paper's random-weight method, the exact convex front
/// (optimistic linear support), dominance queries, and a policy for any point on or below the front.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "poplar/solve/solver.h"

namespace poplar::planner {

/// a Pareto-dominates b: a >= b in every objective and > in one (within `tol`). On value vectors over the
/// up-closures this is weak-stochastic dominance of the outcome distributions.
bool dominates(const std::vector<double>& a, const std::vector<double>& b, double tol = 1e-12);
/// Indices (i, j) such that value i dominates value j.
std::vector<std::pair<std::size_t, std::size_t>> dominatedPairs(const std::vector<std::vector<double>>& values,
                                                                double tol = 1e-12);

/// K weight vectors drawn uniformly from the simplex over `dims` objectives, reproducible from `seed`.
std::vector<std::vector<double>> randomWeights(std::size_t count, std::size_t dims, std::uint64_t seed);

/// The paper's method: one policy per weight vector.
std::vector<WeightedResult> solveRandomWeights(const WeightedSolver& solver, std::size_t count, std::uint64_t seed);

struct FrontOptions {
    double epsilon = 1e-6;            ///< stop when no corner weight improves by more than this
    std::size_t maxSolves = 100'000;  ///< safety limit
    double constantTolerance = 1e-12;
    ProgressFn progress;
};

/// One vertex of the convex Pareto front.
struct FrontVertex {
    std::vector<double> value;     ///< over all objectives
    std::vector<double> outcomes;  ///< per class
    std::vector<double> weights;   ///< a weight (over all objectives) whose solve finds this vertex
    Policy policy;                 ///< deterministic memoryless
};

struct Front {
    std::vector<FrontVertex> vertices;
    std::vector<std::size_t> constantObjectives;  ///< objectives with one value for every policy (left out)
    std::vector<double> constantValues;           ///< their values
    std::vector<std::size_t> freeObjectives;      ///< the others: the geometry's axes
    double epsilon = 0;                           ///< requested
    double gap = 0;  ///< certified: no policy beats the front's upper surface by more than this at any weight
    std::size_t solves = 0;
};

/// The exact convex Pareto front (all vertices) by optimistic linear support over the free objectives.
Front computeFront(const WeightedSolver& solver, const FrontOptions& options = {});

/// A mixture of vertex policies: pick component j with probability weight[j] once, then follow it.
struct Mixture {
    std::vector<std::size_t> vertex;  ///< indices into Front::vertices (at most free objectives + 1)
    std::vector<double> weight;
    std::vector<double> value;  ///< sum_j weight[j] * value of vertex j
};

/// A mixture whose value is >= target in every objective and lies on the front (equal to the target when the
/// target is on the front). Throws InputError when the target is above the front (not achievable).
Mixture mixtureFor(const Front& front, const std::vector<double>& target);

/// A mixture of vertex policies that Pareto-dominates `value` (>= within `tol` in every objective, > by more than
/// `tol` in one), or nothing when none does: then `value` lies on the front's upper surface (within `tol`). Use a
/// `tol` of at least the front's epsilon, below which the front itself is not exact.
std::optional<Mixture> dominatingMixture(const Front& front, const std::vector<double>& value, double tol = 1e-9);

/// The stochastic memoryless policy with the mixture's state-action frequencies (hence its value).
Policy stochasticPolicyFor(const Product& product, const Front& front, const Mixture& mixture);

}  // namespace poplar::planner
