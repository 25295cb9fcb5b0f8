#pragma once
/// \file
/// The thin adapter from a plan's results to the generic scatter-plot matrix: the value vectors over the
/// non-constant objectives, exact-front vertices, random-weight and explicitly weighted policies in different
/// marks, one chosen policy highlighted. Used by `poplar plan --plot`.

#include <optional>
#include <string>
#include <vector>

#include "poplar/plot/scatter_matrix.h"
#include "poplar/product/product.h"
#include "poplar/solve/pareto.h"

namespace poplar::plot {

struct FrontPlotInput {
    const planner::Objectives* objectives = nullptr;                 ///< names the axes (required)
    const planner::Front* front = nullptr;                           ///< exact front, when computed
    const std::vector<planner::WeightedResult>* weighted = nullptr;  ///< policies of given weights
    const std::vector<planner::WeightedResult>* random = nullptr;    ///< policies of random weights
    std::optional<std::size_t> highlightWeighted;                    ///< index into *weighted of the chosen policy
    std::string title;
};

/// Axis name of objective i: for the weak order "P(c)" when Z_i is the single class c, else "P(c or better)";
/// for the others "P(name)", e.g. "P(not-down(p3))" or "P(up{p2,p3})".
std::string objectiveAxisName(const planner::Objectives& objectives, std::size_t i);

/// The objectives to plot: the front's free objectives when a front is given; otherwise those on which the
/// policies differ, or on which they agree on a value other than 0 and 1 (structurally constant objectives are
/// always 0 or 1).
std::vector<std::size_t> plottedObjectives(const FrontPlotInput& input);

/// The chart. Throws InputError when there is nothing to plot (no policy, or every objective constant).
ScatterMatrix frontScatterMatrix(const FrontPlotInput& input);

}  // namespace poplar::plot
