#pragma once
/// \file
/// The three stochastic orders that lift the PDFA's preference over outcome classes to distributions over the
/// classes (issue 15), each as the reachability objectives of a multi-objective product MDP:
///  - weak: for every class c, P(up(c)), the probability of ending in c or a class preferred to it (the paper's);
///  - weak-star: for every class c, P(not down(c)), the probability of ending in a class that is neither c nor
///    one that c is preferred to (maximising it minimises P(down(c)));
///  - strong: for every up-set U (a set of classes closed under "preferred to"), P(U).
/// Every up(c) is an up-set, and so is the complement of every down(c): strong dominance implies weak and
/// weak-star dominance.

#include <cstddef>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/product/product.h"
#include "poplar/product/stochastic_order.h"

namespace poplar::planner {

/// The strong order has one objective per antichain of the preference order (up to 2^classes); more than this
/// many is refused with a LimitError.
inline constexpr std::size_t kMaxStrongObjectives = 1024;

/// The objectives of `order`, in a fixed order and without duplicates:
///  - weak: up(c) for every class c in class (file) order, named after the class (as before the other orders
///    existed, so plans, expectations and exports keep their names);
///  - weak-star: the complement of down(c) for every class c in class order, named `not-down(c)`; it is empty, hence
///    always 0, for a class preferred to every other;
///  - strong: every up-set, found from its antichain of minimal classes without enumerating subsets; the
///    principal up-sets first in class order (named `up(c)`), then those with 2, 3, ... minimal classes in
///    lexicographic order of their class indices (named `up{a,b}`), last the empty set (`up{}`).
/// Objectives that are constant on a particular product (the empty set, or all classes on a terminating model)
/// stay in the list; the front and the reports treat them as constant. Throws LimitError (naming the PDFA's file)
/// when the strong order has more than kMaxStrongObjectives up-sets.
Objectives makeObjectives(const Pdfa& pdfa, StochasticOrder order = StochasticOrder::weak);

/// How one class distribution compares with another under one order.
struct Dominance {
    bool weakly = false;    ///< at least as good: every objective of the order is >= (within the tolerance)
    bool strictly = false;  ///< weakly, and better in at least one objective by more than the tolerance
};

/// Whether distribution `a` (over the PDFA's classes) dominates distribution `b` under `order`.
Dominance dominance(const Pdfa& pdfa, StochasticOrder order, const std::vector<double>& a, const std::vector<double>& b,
                    double tol = 1e-9);

/// How distribution a relates to distribution b under one order.
enum class Comparison {
    equal,         ///< each weakly dominates the other: the same value under every objective
    better,        ///< a strictly dominates b
    worse,         ///< b strictly dominates a
    incomparable,  ///< neither weakly dominates the other
};

/// The relation of `a` to `b` under `order`, from dominance in both directions.
Comparison compareDistributions(const Pdfa& pdfa, StochasticOrder order, const std::vector<double>& a,
                                const std::vector<double>& b, double tol = 1e-9);

/// The same comparison on two value vectors over the same objectives.
Dominance compareValues(const std::vector<double>& a, const std::vector<double>& b, double tol);

}  // namespace poplar::planner
