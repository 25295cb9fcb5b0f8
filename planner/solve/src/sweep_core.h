#pragma once
// The part of an acyclic product that a weighted sweep has to visit. A state is "fixed" when one of its rows
// gives an objective vector that dominates every other policy's (within tol): then that row is optimal for
// every weight vector with nonnegative entries, and the state's class distribution is a constant. Goal states
// are fixed; a state is fixed when all its rows lead only to fixed states and one row dominates the others.
// The core keeps the other states, in sweep order (successors first), with their rows split into entries to
// core states and a constant class mass reached through fixed successors.

#include <cstdint>
#include <span>
#include <vector>

#include "poplar/base/memory_ledger.h"
#include "poplar/product/product.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/policy.h"

namespace poplar::planner::detail {

/// The rows of one product state: row k is product row firstRow + k, with the entries [rowStart[k] - rowStart[0],
/// rowStart[k + 1] - rowStart[0]) of succ and prob.
struct StateView {
    RowId firstRow = 0;
    std::span<const std::uint32_t> rowStart;
    const StateId* succ = nullptr;
    const double* prob = nullptr;

    std::size_t numRows() const { return rowStart.size() - 1; }
    std::uint32_t begin(std::size_t k) const { return rowStart[k] - rowStart[0]; }
    std::uint32_t end(std::size_t k) const { return rowStart[k + 1] - rowStart[0]; }
};

/// The rows of state s of a stored model.
inline StateView viewOf(const SparseModel& m, StateId s) {
    const RowId begin = m.rowBegin(s), end = m.rowEnd(s);
    const std::uint32_t first = m.rowStart()[begin];
    return {begin, {m.rowStart().data() + begin, end - begin + 1u}, m.column().data() + first, m.prob().data() + first};
}

/// The rows of product state x = (s, q) of an implicit product: the MDP rows of s with the successors
/// remapped into `successors` (see ProductSpace::successors).
inline StateView viewOf(const ProductSpace& space, StateId x, const StateRows& rows, std::vector<StateId>& successors) {
    space.successors(rows, space.pdfaState(x), successors);
    return {space.groupStart()[x], rows.rowStart, successors.data(), rows.probabilities + rows.rowStart.front()};
}

struct SweepCore {
    std::size_t numClasses = 0;
    // Core index = slot: choices->states[i] is core state i's product state (successors have smaller indices);
    // choices->base holds the dominating row of every fixed state. Every policy of the core shares it.
    std::shared_ptr<const SharedChoices> choices;
    std::vector<std::uint32_t> groupStart;        // core state i owns core rows [groupStart[i], groupStart[i + 1])
    std::vector<RowId> productRow;                // core row -> product row
    std::vector<std::uint32_t> entryStart;        // core row r owns entries [entryStart[r], entryStart[r + 1])
    std::vector<std::uint32_t> column;            // entry -> core index of the successor
    std::vector<double> prob;                     // entry -> probability
    std::vector<std::uint32_t> massStart;         // core row r owns masses [massStart[r], massStart[r + 1])
    std::vector<std::uint32_t> massClass;         // mass -> class
    std::vector<double> mass;                     // mass -> probability of ending in that class via fixed successors
    std::uint32_t root = SharedChoices::kNoSlot;  // core index of x0; kNoSlot when x0 is fixed
    std::vector<double> rootOutcomes;             // the class distribution at x0 when it is fixed

    std::size_t size() const { return choices->states.size(); }
    /// The bytes of its arrays (their capacities; rootOutcomes, nc doubles, aside).
    std::uint64_t bytes() const;
    std::size_t numRows() const { return productRow.size(); }
};

/// Builds the core of the acyclic product in topological `order`. With `reduce` false only goal states are
/// fixed (the core then serves any weights, negative ones too); with it true the dominance reduction runs,
/// valid for nonnegative weights only. Every array is counted in `memory` (when given) before it is allocated
/// (a LimitError when the budget would be exceeded); once built, it holds the core's bytes().
SweepCore buildSweepCore(const Product& product, const Objectives& objectives, const std::vector<StateId>& order,
                         bool reduce, double tol, base::MemoryLedger* memory = nullptr);

/// The same for an implicit product, level by level from the goal states up on up to `threads` threads (the core
/// does not depend on them). With the reduction, states whose PDFA state reaches a single class are fixed in it
/// without reading their rows.
/// `memory` as above; it also holds the buffers of the last level's chunks, freed on return (released then).
SweepCore buildSweepCore(const ProductSpace& space, const Objectives& objectives, bool reduce, double tol,
                         std::size_t threads, base::MemoryLedger* memory = nullptr);

/// The product policy of a core choice (a core row per core state) on a product with the row groups
/// `groupStart`: fixed states take their dominating row.
Policy productPolicy(std::span<const RowId> groupStart, const SweepCore& core,
                     const std::vector<std::uint32_t>& coreChoice);

/// The class distribution at x0 under the core choice: x0's probability mass pushed forward along the chosen
/// core rows; mass that reaches fixed states lands in their classes through the rows' constant masses.
std::vector<double> forwardOutcomes(const SweepCore& core, const std::vector<std::uint32_t>& coreChoice);

}  // namespace poplar::planner::detail
