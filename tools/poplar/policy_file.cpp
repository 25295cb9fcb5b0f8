#include "policy_file.h"

#include "poplar/base/errors.h"

namespace poplar::cli {

planner::StateNameFn productStateNames(const planner::Product& product, const LoadedModel& model) {
    return [&product, &model](planner::StateId x) {
        return planner::productStateName(product, model.mdp(), *model.pdfa, x);
    };
}

void checkPolicyFileName(const std::filesystem::path& file) {
    const std::string extension = file.extension().string();
    if (extension != ".json" && extension != ".csv")
        throw base::InputError(
            base::SourceLocation{file.string(), 0, "--policy-file"},
            "expected a policy file written by plan --write-policies (.json or .csv), not '" + extension + "'");
}

std::string policyFileLabel(const std::filesystem::path& file) { return "file " + file.filename().string(); }

PolicyFromFile loadPolicyFile(const std::filesystem::path& file, const planner::Product& product,
                              const planner::Objectives& objectives, const LoadedModel& model) {
    checkPolicyFileName(file);
    const planner::StateNameFn names = productStateNames(product, model);
    PolicyFromFile out;
    out.policy = file.extension() == ".json" ? planner::readPolicyJson(file, product.model, names)
                                             : planner::readPolicyCsv(file, product.model, names);
    out.prediction = planner::evaluatePolicy(product, objectives, out.policy);
    return out;
}

}  // namespace poplar::cli
