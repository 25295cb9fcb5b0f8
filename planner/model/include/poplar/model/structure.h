#pragma once
/// \file
/// Graph analyses of a model: topological order (acyclicity), levels, and end components that avoid the goal
/// states.

#include <optional>
#include <vector>

#include "poplar/model/sparse_model.h"

namespace poplar::planner {

/// A topological order of the states (every successor after its predecessor), ignoring nothing: a self-loop
/// makes the model cyclic. Empty optional when the model has a cycle.
std::optional<std::vector<StateId>> topologicalOrder(const SparseModel& model);

/// The states from which some policy can stay forever among non-goal states with probability 1 (the union of
/// the end components outside the absorbing states); empty when every policy is proper (Assumption 1).
std::vector<StateId> improperStates(const SparseModel& model);

/// The states of an acyclic model grouped into levels: every successor of a level-l state lies on a level below l
/// (states without rows on level 0). Level l holds the states at positions [start[l], start[l + 1]) of `order`;
/// an empty `order` stands for the identity (position i is state i).
struct Levels {
    std::vector<StateId> order;
    std::vector<std::size_t> start{0};

    std::size_t numLevels() const { return start.size() - 1; }
    StateId state(std::size_t position) const { return order.empty() ? StateId(position) : order[position]; }
    /// The bytes of its arrays.
    std::uint64_t bytes() const { return order.capacity() * sizeof(StateId) + start.capacity() * sizeof(std::size_t); }
};

/// The levels of an acyclic model (level 0: the states without rows; otherwise one more than the highest level
/// among the successors), the states of a level in increasing order; empty when the model has a cycle.
std::optional<Levels> levelsOf(const SparseModel& model);

/// An end component among the improper states (ascending; empty when there are none): states that some policy
/// never leaves once in, each with a row whose successors all lie among them, and strongly connected by those
/// rows. Of the bottom strongly connected components of the improper states under the rows that stay among them,
/// the one holding the smallest state.
std::vector<StateId> endComponent(const SparseModel& model);

}  // namespace poplar::planner
