#pragma once
/// \file
/// The planner's objects for one model, built in one step: the stored product of a labeled MDP and a PDFA, the
/// objectives of a stochastic order and a weighted solver on them (for tools, benchmarks and tests that plan one
/// model; the planning job itself is makePlan, poplar/solve/plan.h).

#include "poplar/automata/pdfa.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/product/orders.h"
#include "poplar/product/product.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/solve/solver.h"

namespace poplar::planner {

/// The solver refers to the product and the objectives, so a ProductSolver is neither copied nor moved.
struct ProductSolver {
    Product product;
    Objectives objectives;
    WeightedSolver solver;

    ProductSolver(const LabeledMdp& mdp, const Pdfa& pdfa, StochasticOrder order = StochasticOrder::weak,
                  SolverOptions options = {});
    ProductSolver(const ProductSolver&) = delete;
    ProductSolver& operator=(const ProductSolver&) = delete;
};

}  // namespace poplar::planner
