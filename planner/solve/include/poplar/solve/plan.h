#pragma once
/// \file
/// The planning job: product, objectives, and the requested policies (given weights, random weights, exact
/// front), with sizes and timings, and its JSON form (plan.json).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/pareto.h"

namespace poplar::planner {

struct PlanRequest {
    StochasticOrder order = StochasticOrder::weak;  ///< whose objectives the policies are planned for
    std::vector<std::vector<double>> weights;       ///< explicit weight vectors (one per objective each)
    std::size_t randomCount = 0;                    ///< the paper's method: this many random weights
    std::uint64_t seed = 1;
    bool front = false;                        ///< compute the exact convex front
    std::vector<std::vector<double>> targets;  ///< points on or below the front to realise (needs front)
    FrontOptions frontOptions;
    SolverOptions solverOptions;
    ProductOptions productOptions;
};

/// Wall-clock seconds of each phase; `setup` is the solver's analysis of the product (the dominance reduction).
struct PlanTimings {
    double mdp = 0, product = 0, setup = 0, weighted = 0, random = 0, front = 0;
};

/// The sizes of the MDP and of the product as buildProduct builds it, counted also when the product's
/// transitions are never stored.
struct ModelSizes {
    std::size_t mdpStates = 0, mdpTransitions = 0;
    std::size_t productStates = 0, productChoices = 0;
    std::uint64_t productTransitions = 0;
};

/// The bytes a plan's arrays held, counted against request.productOptions.maxBytes (--max-memory) in one
/// base::MemoryLedger: the MDP and the product (stored: its arrays; implicit: the space's), held when the solver
/// starts, then the solver's set-up (per-state records, sweep core, topological order), the policies and the
/// objective ranges, each counted before it is allocated.
struct PlanMemory {
    std::uint64_t mdp = 0;      ///< the MDP's arrays (MdpRows::bytes, LabeledMdp::bytes)
    std::uint64_t product = 0;  ///< the product's arrays
    std::uint64_t peak = 0;     ///< the most counted at once, the MDP and the product included
};

/// Everything a plan computed; owns its product so policies stay meaningful.
struct Plan {
    Product product;                    ///< the stored product (makePlan on a LabeledMdp), else empty
    std::optional<ProductSpace> space;  ///< the implicit product (makePlan on MdpRows); policies are on it
    Objectives objectives;
    std::vector<WeightedResult> weighted;  ///< one per requested weight vector, in order
    std::vector<WeightedResult> random;    ///< one per random weight vector
    std::optional<Front> front;
    std::vector<Mixture> mixtures;  ///< one per target: vertex policies to mix
    PlanTimings timings;
    ModelSizes sizes;
    PlanMemory memory;
};

/// Runs the request on the stored product. `mdpSeconds` is the time the caller spent building the MDP (reported).
Plan makePlan(const LabeledMdp& mdp, const Pdfa& pdfa, const PlanRequest& request, double mdpSeconds = 0);
/// Runs the request on the implicit product of `mdp` (ProductSpace::supports(mdp, pdfa) must hold): the
/// product's transitions are never stored, and every result equals the stored product's within rounding. The
/// plan refers to `mdp` and `pdfa`, which must outlive it.
Plan makePlan(const MdpRows& mdp, const Pdfa& pdfa, const PlanRequest& request, double mdpSeconds = 0);

/// plan.json: model sizes, classes, the order and its objectives (name and classes), policies (weights, value,
/// outcomes, source), the front, timings.
nlohmann::json planToJson(const Plan& plan, const Pdfa& pdfa, const PlanRequest& request);

/// The paper's check on random-weight policies: how many distinct value vectors, and how many ordered pairs
/// of them where one dominates the other (Theorem 1 says none).
struct RandomSummary {
    std::size_t distinct = 0;
    std::size_t dominatedPairs = 0;
};
RandomSummary summariseRandom(const std::vector<WeightedResult>& results);

}  // namespace poplar::planner
