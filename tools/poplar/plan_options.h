#pragma once
// The planning options shared by plan, compare, simulate, validate and render.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "model_source.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/solve/plan.h"

namespace poplar::cli {

struct PlanOptions {
    std::string order;                 ///< --order; empty when not given
    std::vector<std::string> weights;  ///< each "w1,...,wN"
    std::size_t random = 0;
    std::uint64_t seed = 1;
    bool front = false;
    double epsilon = 1e-6;
    std::size_t maxStates = 50'000'000;
};

void addPlanOptions(CLI::App& cmd, PlanOptions& options);

/// The order to plan for: --order when given, else the scenario's `order:`, else weak.
planner::StochasticOrder orderFor(const PlanOptions& options, const LoadedModel& model);

/// The number of objectives of the order the options plan for (known from the PDFA alone).
std::size_t objectiveCount(const PlanOptions& options, const LoadedModel& model);

/// How many weighted policies the options ask for: one per --weights, or the equal-weight one when they ask for
/// nothing (no --weights, --random or --front).
std::size_t weightedCount(const PlanOptions& options);

/// Checks the options against the model's PDFA, before the MDP is built: the order, and each --weights against
/// the number of objectives. Throws InputError naming the option.
void checkPlanOptions(const PlanOptions& options, const LoadedModel& model);

/// The request for these options (weights parsed against the order's number of objectives; the model's memory limit).
planner::PlanRequest makeRequest(const PlanOptions& options, const LoadedModel& model);

}  // namespace poplar::cli
