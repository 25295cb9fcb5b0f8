#include "poplar/solve/product_solver.h"

namespace poplar::planner {

ProductSolver::ProductSolver(const LabeledMdp& mdp, const Pdfa& pdfa, StochasticOrder order, SolverOptions options)
    : product(buildProduct(mdp, pdfa)),
      objectives(makeObjectives(pdfa, order)),
      solver(product, objectives, std::move(options)) {}

}  // namespace poplar::planner
