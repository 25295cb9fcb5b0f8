#pragma once
// Policies saved by `plan --write-policies` (policy-*.json or policy-*.csv), read back for simulate, validate,
// render and compare (--policy-file), checked against the product they are used on.

#include <filesystem>
#include <string>

#include "model_source.h"
#include "poplar/io/policy_io.h"
#include "poplar/product/product.h"
#include "poplar/solve/policy.h"

namespace poplar::cli {

/// The readable names of the product's states ("(s, q)"), as the policy files carry them.
planner::StateNameFn productStateNames(const planner::Product& product, const LoadedModel& model);

/// Throws InputError when `file` cannot be a policy file (its extension is neither .json nor .csv), before any
/// work.
void checkPolicyFileName(const std::filesystem::path& file);

/// The name commands give a policy read from `file`: "file policy-weights-1.json".
std::string policyFileLabel(const std::filesystem::path& file);

/// A policy read from a file, with the planner's exact prediction for it.
struct PolicyFromFile {
    planner::Policy policy;
    planner::Evaluation prediction;  ///< class probabilities and objective values from the initial state
};

/// Reads `file` (JSON or CSV, by extension) as a policy on `product`, the product of `model`'s MDP and PDFA:
/// state and choice counts, state names and action names must match, so that a policy saved for another model
/// (another scenario, PDFA or model size) is an InputError that says so. Evaluates it exactly.
PolicyFromFile loadPolicyFile(const std::filesystem::path& file, const planner::Product& product,
                              const planner::Objectives& objectives, const LoadedModel& model);

}  // namespace poplar::cli
