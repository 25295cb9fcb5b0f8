#pragma once
// Which single policy a command runs (simulate, validate, render): the plan options of `plan` (--weights,
// --random K --seed S, --front) plus --policy K (1-based, as numbered in plan's table), --mixture t1,...,tN (a
// target point on the exact front, reached by a mixture of vertex policies) or --policy-file FILE (a policy saved
// by plan --write-policies).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model_source.h"
#include "plan_options.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/solve/plan.h"
#include "poplar/solve/policy.h"

namespace poplar::cli {

struct PolicySelectionOptions {
    PlanOptions plan;
    std::size_t policy = 0;   ///< --policy K, 1-based; 0 when not given
    std::string mixture;      ///< --mixture t1,...,tN: one target value per objective
    bool memoryless = false;  ///< --memoryless: play the mixture as one stochastic memoryless policy
    std::string policyFile;   ///< --policy-file FILE: a saved policy instead of planning one
};

/// Adds the plan options and --policy, --mixture, --memoryless, --policy-file to a subcommand.
void addPolicySelectionOptions(CLI::App& cmd, PolicySelectionOptions& options);

/// The chosen policy with its plan and the planner's prediction for it.
struct SelectedPolicy {
    planner::Plan plan;
    std::string source;            ///< "weights", "random", "vertex", "mixture" or "file"
    std::size_t index = 0;         ///< 1-based within its source (0 for a mixture or a file)
    std::string name;              ///< e.g. "weights 1", "random 3", "vertex 7", "mixture", "file p.json"
    std::vector<double> weights;   ///< the weight vector it was solved for (empty for a mixture or a file)
    std::vector<double> outcomes;  ///< predicted probability of each class
    std::vector<double> value;     ///< predicted V_i per objective
    // A mixture: its target, its vertices (0-based into plan.front->vertices) and their weights.
    std::vector<double> target;
    std::vector<std::size_t> mixtureVertices;
    std::vector<double> mixtureWeights;
    bool memoryless = false;
    std::string path;  ///< the policy file, for source "file"
    /// The policies played: one, or the mixture's components (a rollout draws one with componentWeights).
    std::vector<planner::Policy> components;
    std::vector<double> componentWeights;

    /// The compiled rollout policy on plan.product.
    sim::RolloutPolicy rolloutPolicy() const;
    /// JSON description: source, index, name, weights, predicted outcomes and value, for a mixture its target,
    /// vertices (1-based, as numbered by plan) and weights, and for a file its path.
    nlohmann::json toJson(const planner::Pdfa& pdfa) const;
};

/// {names[i]: values[i]} as a JSON object.
nlohmann::json perName(const std::vector<std::string>& names, const std::vector<double>& values);

/// One policy of a plan, named as plan numbers it (or, for compare, one read from a policy file).
struct PlannedPolicy {
    std::string source;     ///< "weights", "random" or "vertex" (compare: "file")
    std::size_t index = 0;  ///< 1-based within its source
    std::string name;       ///< e.g. "weights 1", "random 3", "vertex 7"
    std::vector<double> weights, outcomes, value;
    const planner::Policy* policy = nullptr;  ///< into the plan
};

/// Every policy of the plan: the --weights ones, then the --random ones, then the front's vertices.
std::vector<PlannedPolicy> plannedPolicies(const planner::Plan& plan);

/// The plan the options ask for (the product, its objectives and, with `policies`, every policy of --weights,
/// --random, --front), with progress reported while the product and the front are built.
planner::Plan planFor(const LoadedModel& model, const PlanOptions& options, const planner::ProgressFn& progress = {},
                      bool policies = true);

/// A kind of policy a plan holds (its name as in "weights 2": "weights", "random" or "vertex"), and how many; no
/// count for the front's vertices before the front is computed.
struct PolicySource {
    std::string name;
    std::optional<std::size_t> count;
};

/// The kinds of policy the plan holds, with their counts.
std::vector<PolicySource> sourcesOf(const planner::Plan& plan);

/// The kinds of policy the options plan, as far as they are known before planning.
std::vector<PolicySource> plannedSources(const PlanOptions& options);

/// Throws InputError unless policy K (1-based; 0: not given) can be picked from `sources`: K needs exactly one
/// kind of policy and at most that many; without K and with `one`, the plan must hold exactly one policy. A
/// source without a count passes the checks that need it.
void checkPolicyNumber(const std::vector<PolicySource>& sources, std::size_t k, bool one);

/// Throws InputError when the options contradict each other (e.g. --policy with --mixture, --policy-file with
/// planning options) or the model's PDFA (the number of --weights or --mixture values, --policy K beyond the
/// --weights or --random policies). `one`: the command runs one policy, so the options must name one. Needs only
/// the PDFA: call it (in loadModel's early check) before the MDP is built.
void checkSelection(const PolicySelectionOptions& options, const LoadedModel& model, bool one);

/// Plans per the options and picks one policy; with --policy-file, builds only the product and reads the policy
/// (loadPolicyFile). Expects options that passed checkSelection. Throws InputError when the options name no single
/// policy (e.g. --front without --policy or --mixture, or K out of range) or the file does not fit the product.
SelectedPolicy selectPolicy(const LoadedModel& model, const PolicySelectionOptions& options,
                            const planner::ProgressFn& progress = {});

}  // namespace poplar::cli
