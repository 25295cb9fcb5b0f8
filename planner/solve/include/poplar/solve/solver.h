#pragma once
/// \file
/// Weighted-sum solver of the multi-objective product MDP: maximise the expected goal value sum_{i: x in Z_i} w_i.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "poplar/base/memory_ledger.h"
#include "poplar/product/product.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/policy.h"
#include "poplar/solve/simd_level.h"

namespace poplar::planner {

namespace detail {
struct SweepCore;
}

struct SolverOptions {
    double tieTolerance = 1e-12;  ///< actions within this of the best are tied; the lowest row wins
    double precision = 1e-12;     ///< interval iteration stops when upper - lower <= precision (cyclic models)
    std::size_t maxIterations = 1'000'000;
    /// When some weight is zero (or always), break ties among optimal actions lexicographically by the sum of
    /// all objectives, so that corner weights never give a weakly dominated policy.
    bool lexicographicTies = true;
    std::size_t threads = 1;  ///< solveMany spreads batches of 8 weight vectors over this many threads
    /// Acyclic products: sweeps for nonnegative weights skip the states whose best row is the same for every
    /// such weight (one row's objective vector dominates every policy's, within tieTolerance); see
    /// docs/design.md. Weights with a negative entry always sweep the whole product.
    bool dominanceReduction = true;
    SimdLevel simd = SimdLevel::kBest;  ///< capped at what the CPU has
    /// Names product states in the Assumption 1 error (empty: by number); makePlan names them "(s, q)".
    std::function<std::string(StateId)> stateName{};
    /// Ends the Assumption 1 error: how the model's source can avoid the end component (e.g. the garden's
    /// GardenMdp::assumptionHint); "" for none.
    std::string assumptionHint{};
    /// Counts the solver's arrays before they are allocated (the sweep core, the topological order, the sweeps'
    /// buffers, the objective ranges' values), a LimitError when its budget would be exceeded; null: not counted.
    /// It must outlive the solver.
    base::MemoryLedger* memory = nullptr;
};

/// The part of an acyclic product that a sweep for nonnegative weights visits.
struct SweepSize {
    std::size_t states = 0;   ///< states whose best row depends on the weights
    std::size_t rows = 0;     ///< their rows
    std::size_t entries = 0;  ///< entries of those rows that lead to such states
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

/// The least and the greatest value of one objective over all policies.
struct ObjectiveRange {
    double min = 0, max = 0;
};

/// Solver bound to one product: analyses it once (acyclic? improper states?) and then solves many weights.
/// Policies are on the product's state and row numbering.
class WeightedSolver {
  public:
    /// Throws ModelError when an end component avoids the goal states (Assumption 1 violated), naming a few states
    /// of one (planner::endComponent) and how many states can avoid the goal, then options.assumptionHint.
    WeightedSolver(const Product& product, const Objectives& objectives, SolverOptions options = {});
    /// A solver on an implicit product (acyclic by construction): the reduction reads each product state's rows
    /// once, from the MDP, level by level on options.threads threads; the sweeps visit only the core. Every
    /// result equals the stored product's within rounding (the numbering of states and rows differs).
    WeightedSolver(const ProductSpace& space, const Objectives& objectives, SolverOptions options = {});
    ~WeightedSolver();
    WeightedSolver(const WeightedSolver&) = delete;
    WeightedSolver& operator=(const WeightedSolver&) = delete;

    WeightedResult solve(const std::vector<double>& weights) const;
    /// Solves many weight vectors; on acyclic products up to 8 share one sweep. Each result equals solve()'s.
    std::vector<WeightedResult> solveMany(const std::vector<std::vector<double>>& weights) const;
    /// Decides from a result's index and its optimal weighted value at x0 whether it needs its policy.
    using DecideFn = std::function<bool(std::size_t index, double scalarValue)>;
    /// Receives result `index`.
    using TakeFn = std::function<void(std::size_t index, WeightedResult&& result)>;
    /// Solves every weight vector (the sweeps as in solveMany), then visits the results in index order:
    /// decide(k, optimal weighted value at x0) says whether result k needs its value vector, outcomes and
    /// policy, and take(k, result) receives it right after the last decide(k), so a decision may depend on the
    /// results taken before. decide(k) may also be asked early, before some results of lower index are taken
    /// (the wanted results are completed a few at a time, one per thread of options.threads); its answer for k
    /// may turn from true to false as results are taken, never the other way. On acyclic products a result not
    /// wanted carries only its weights and scalarValue (the rest stays empty), which saves the policy work when
    /// the value alone decides; completed results equal solve()'s. On cyclic products every result is complete.
    void solveEach(const std::vector<std::vector<double>>& weights, const DecideFn& decide, const TakeFn& take) const;
    bool acyclic() const { return space_ != nullptr || order_.has_value(); }
    /// Per objective, its least and greatest value at x0 over all policies: on acyclic products one backward
    /// pass that minimises and maximises every objective at once; otherwise two solves per objective.
    std::vector<ObjectiveRange> objectiveRanges() const;
    /// Objectives whose value is the same for every policy because of which classes the product can reach:
    /// Z_i contains all reachable goal classes (always 1) or none (always 0). Zero weights on them never
    /// trigger the lexicographic tie pass.
    const std::vector<bool>& structurallyConstant() const { return structurallyConstant_; }
    /// What an acyclic sweep for nonnegative weights visits (all zero on cyclic products).
    SweepSize sweepSize() const;
    /// The bytes its set-up's arrays hold (their capacities): the sweep core, the topological order, the
    /// reachable classes. With options.memory, these are counted there once it is built, and the sweeps' buffers
    /// beside them.
    std::uint64_t setupBytes() const;
    /// Counts `count` complete results (policy, value vector, outcomes) in options.memory (when given) before they
    /// are made: a LimitError when the budget would be exceeded. For callers that keep them (plans, fronts).
    void countResults(std::size_t count) const;
    const Objectives& objectives() const { return objectives_; }

  private:
    std::uint32_t numClasses() const { return product_ ? product_->numClasses : space_->numClasses(); }
    /// The core of the reduction (or without it) for this solver's product.
    detail::SweepCore buildCore(bool reduce) const;
    std::vector<ObjectiveRange> acyclicRanges() const;
    void setStructurallyConstant(ClassMask presentClasses);
    bool needsTiePass(const std::vector<double>& weights) const;
    /// Counts the sweeps' buffers in options_.memory (when given): one sweep per thread at a time.
    void countSweeps() const;
    /// The core a sweep of weights[begin, end) may use: the reduced one when all are nonnegative.
    const detail::SweepCore& coreFor(const std::vector<std::vector<double>>& weights, std::size_t begin,
                                     std::size_t end) const;
    void finish(WeightedResult& res) const;
    /// One batch of up to 8 acyclic lanes: its core, each lane's core choice and value at x0 (defined in the .cpp).
    struct Swept;
    /// Batches of up to 8 of `count` weight vectors.
    static std::size_t numChunks(std::size_t count);
    using ChunkFn = std::function<void(std::size_t chunk, std::size_t begin, std::size_t end)>;
    /// Runs `work` for every batch, on options_.threads threads; batch `chunk` is weights [begin, end).
    void forEachChunk(std::size_t count, const ChunkFn& work) const;
    Swept sweep(const std::vector<std::vector<double>>& weights, std::size_t begin, std::size_t end) const;
    /// The lexicographic tie pass for every lane of `swept` that still needs it (one sweep for all of them).
    void resolveTies(Swept& swept) const;
    /// Completes results `wave` (indices into `weights`, whose batches are `swept`) into `done`, on the threads.
    void completeWave(std::vector<Swept>& swept, const std::vector<std::vector<double>>& weights,
                      const std::vector<std::size_t>& wave, std::vector<WeightedResult>& done) const;
    /// The result of lane `lane` of `swept`, for weights w: value vector, outcomes and policy.
    WeightedResult complete(const Swept& swept, std::size_t lane, const std::vector<double>& w) const;
    WeightedResult solveCyclic(const std::vector<double>& weights) const;

    const Product* product_ = nullptr;     // the stored product, or
    const ProductSpace* space_ = nullptr;  // the implicit one
    const Objectives& objectives_;
    SolverOptions options_;
    std::optional<std::vector<StateId>> order_;  // stored and acyclic
    std::vector<bool> structurallyConstant_;
    std::vector<ClassMask> reachable_;               // cyclic only: per state, the goal classes it can reach
    std::unique_ptr<const detail::SweepCore> core_;  // acyclic only; reduced when options_.dominanceReduction
    mutable std::once_flag fullCoreOnce_;            // the unreduced core, built for the first negative weight
    mutable std::unique_ptr<const detail::SweepCore> fullCore_;
};

}  // namespace poplar::planner
