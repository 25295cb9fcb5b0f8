#include "policy_selection.h"

#include <sstream>

#include "number_list.h"
#include "policy_file.h"
#include "poplar/base/errors.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/plan.h"

namespace poplar::cli {

namespace {

/// "t1,...,tN": exactly `count` numbers in [0, 1].
std::vector<double> parseTarget(const std::string& text, std::size_t count) {
    std::vector<double> t = parseNumberList(text, count, "--mixture", "values");
    for (double x : t)
        if (x < 0 || x > 1) {
            std::ostringstream shown;
            shown << x;
            throw base::InputError("--mixture: target value " + shown.str() + " is not a probability in [0, 1]");
        }
    return t;
}

void selectMixture(SelectedPolicy& sel, const std::string& targetText, bool memoryless) {
    const planner::Plan& plan = sel.plan;
    const planner::Front& front = *plan.front;
    sel.target = parseTarget(targetText, plan.objectives.size());
    const planner::Mixture mix = planner::mixtureFor(front, sel.target);
    sel.source = "mixture";
    sel.name = "mixture";
    sel.mixtureVertices = mix.vertex;
    sel.mixtureWeights = mix.weight;
    sel.memoryless = memoryless;
    sel.value = mix.value;
    sel.outcomes.assign(plan.product.numClasses, 0.0);
    for (std::size_t j = 0; j < mix.vertex.size(); ++j)
        for (std::size_t c = 0; c < sel.outcomes.size(); ++c)
            sel.outcomes[c] += mix.weight[j] * front.vertices[mix.vertex[j]].outcomes[c];
    if (memoryless) {
        sel.components.push_back(planner::stochasticPolicyFor(plan.product, front, mix));
        sel.componentWeights = {1.0};
    } else {
        for (std::size_t v : mix.vertex) sel.components.push_back(front.vertices[v].policy);
        sel.componentWeights = mix.weight;
    }
}

void selectIndexed(SelectedPolicy& sel, std::size_t requested) {
    const planner::Plan& plan = sel.plan;
    const std::vector<PolicySource> sources = sourcesOf(plan);
    checkPolicyNumber(sources, requested, true);
    const PolicySource& source = sources.front();
    const std::size_t k = requested == 0 ? 1 : requested;
    sel.source = source.name;
    sel.index = k;
    sel.name = source.name + " " + std::to_string(k);
    auto take = [&](const std::vector<double>& weights, const std::vector<double>& outcomes,
                    const std::vector<double>& value, const planner::Policy& policy) {
        sel.weights = weights;
        sel.outcomes = outcomes;
        sel.value = value;
        sel.components = {policy};
        sel.componentWeights = {1.0};
    };
    if (source.name == "vertex") {
        const planner::FrontVertex& v = plan.front->vertices[k - 1];
        take(v.weights, v.outcomes, v.value, v.policy);
    } else {
        const planner::WeightedResult& r = (source.name == "weights" ? plan.weighted : plan.random)[k - 1];
        take(r.weights, r.outcomes, r.value, r.policy);
    }
}

void selectFile(SelectedPolicy& sel, const LoadedModel& model, const std::string& file) {
    PolicyFromFile loaded = loadPolicyFile(file, sel.plan.product, sel.plan.objectives, model);
    sel.source = "file";
    sel.name = policyFileLabel(file);
    sel.path = file;
    sel.outcomes = loaded.prediction.outcomes;
    sel.value = loaded.prediction.value;
    sel.components = {std::move(loaded.policy)};
    sel.componentWeights = {1.0};
}

}  // namespace

nlohmann::json perName(const std::vector<std::string>& names, const std::vector<double>& values) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i = 0; i < values.size(); ++i) j[names[i]] = values[i];
    return j;
}

std::vector<PlannedPolicy> plannedPolicies(const planner::Plan& plan) {
    std::vector<PlannedPolicy> out;
    const auto add = [&](const std::string& source, std::size_t k, const std::vector<double>& weights,
                         const std::vector<double>& outcomes, const std::vector<double>& value,
                         const planner::Policy& policy) {
        out.push_back({source, k + 1, source + " " + std::to_string(k + 1), weights, outcomes, value, &policy});
    };
    for (std::size_t k = 0; k < plan.weighted.size(); ++k) {
        const planner::WeightedResult& r = plan.weighted[k];
        add("weights", k, r.weights, r.outcomes, r.value, r.policy);
    }
    for (std::size_t k = 0; k < plan.random.size(); ++k) {
        const planner::WeightedResult& r = plan.random[k];
        add("random", k, r.weights, r.outcomes, r.value, r.policy);
    }
    if (plan.front)
        for (std::size_t k = 0; k < plan.front->vertices.size(); ++k) {
            const planner::FrontVertex& v = plan.front->vertices[k];
            add("vertex", k, v.weights, v.outcomes, v.value, v.policy);
        }
    return out;
}

void addPolicySelectionOptions(CLI::App& cmd, PolicySelectionOptions& o) {
    addPlanOptions(cmd, o.plan);
    cmd.add_option("--policy", o.policy,
                   "Run policy K (1-based, as numbered by plan) of the --weights, the --random ones or the --front "
                   "vertices")
        ->check(CLI::PositiveNumber);
    cmd.add_option("--mixture", o.mixture,
                   "Run a mixture of front vertices reaching the target values t1,...,tN (one per objective; "
                   "computes the front)");
    cmd.add_flag("--memoryless", o.memoryless,
                 "With --mixture: play it as one stochastic memoryless policy with the same state-action "
                 "frequencies instead of drawing a vertex policy per rollout");
    cmd.add_option("--policy-file", o.policyFile,
                   "Run a policy saved by plan --write-policies (policy-*.json or .csv) instead of planning one; it "
                   "must be for this model's product")
        ->check(CLI::ExistingFile);
}

std::vector<PolicySource> sourcesOf(const planner::Plan& plan) {
    std::vector<PolicySource> out;
    if (!plan.weighted.empty()) out.push_back({"weights", plan.weighted.size()});
    if (!plan.random.empty()) out.push_back({"random", plan.random.size()});
    if (plan.front) out.push_back({"vertex", plan.front->vertices.size()});
    return out;
}

std::vector<PolicySource> plannedSources(const PlanOptions& o) {
    std::vector<PolicySource> out;
    if (const std::size_t weighted = weightedCount(o)) out.push_back({"weights", weighted});
    if (o.random != 0) out.push_back({"random", o.random});
    if (o.front) out.push_back({"vertex", std::nullopt});
    return out;
}

void checkPolicyNumber(const std::vector<PolicySource>& sources, std::size_t k, bool one) {
    std::size_t total = 0;
    bool known = true;
    std::string listing;
    for (const PolicySource& s : sources) {
        total += s.count.value_or(1);
        known &= s.count.has_value();
        listing += (listing.empty() ? "" : ", ") + (s.count ? std::to_string(*s.count) : "the front's") + " " + s.name;
    }
    if (k == 0 && one && (known ? total != 1 : sources.size() > 1))
        throw base::InputError("the plan has " + (known ? std::to_string(total) : "several") + " policies (" + listing +
                               "): choose one with --policy K or a point with --mixture");
    if (k != 0 && sources.size() != 1)
        throw base::InputError(
            "--policy K indexes one kind of policy: give exactly one of --weights, --random, --front (the "
            "plan has " +
            listing + ")");
    if (k != 0 && sources.front().count && k > *sources.front().count)
        throw base::InputError("--policy " + std::to_string(k) + ": the plan has only " +
                               std::to_string(*sources.front().count) + " " + sources.front().name + " policies");
}

void checkSelection(const PolicySelectionOptions& o, const LoadedModel& model, bool one) {
    const bool mixture = !o.mixture.empty();
    if (mixture && o.policy != 0) throw base::InputError("give either --policy or --mixture, not both");
    if (o.memoryless && !mixture) throw base::InputError("--memoryless needs --mixture");
    if (!o.policyFile.empty()) {
        if (!o.plan.weights.empty() || o.plan.random != 0 || o.plan.front || o.policy != 0 || mixture)
            throw base::InputError(
                "--policy-file runs a saved policy: give it without --weights, --random, --front, --policy and "
                "--mixture");
        checkPolicyFileName(o.policyFile);
    }
    checkPlanOptions(o.plan, model);
    if (mixture)
        parseTarget(o.mixture, objectiveCount(o.plan, model));
    else if (o.policyFile.empty() && (one || o.policy != 0))
        checkPolicyNumber(plannedSources(o.plan), o.policy, true);
}

planner::Plan planFor(const LoadedModel& model, const PlanOptions& options, const planner::ProgressFn& progress,
                      bool policies) {
    planner::PlanRequest request = makeRequest(options, model);
    if (!policies) request.weights.clear();  // the product and objectives only
    request.productOptions.progress = progress;
    request.frontOptions.progress = progress;
    return planner::makePlan(model.mdp(), *model.pdfa, request, model.mdpSeconds);
}

SelectedPolicy selectPolicy(const LoadedModel& model, const PolicySelectionOptions& o,
                            const planner::ProgressFn& progress) {
    const bool mixture = !o.mixture.empty();
    PlanOptions planOptions = o.plan;
    planOptions.front |= mixture;
    SelectedPolicy sel;
    if (!o.policyFile.empty()) {
        sel.plan = planFor(model, planOptions, progress, false);
        selectFile(sel, model, o.policyFile);
    } else {
        sel.plan = planFor(model, planOptions, progress);
        if (mixture)
            selectMixture(sel, o.mixture, o.memoryless);
        else
            selectIndexed(sel, o.policy);
    }
    return sel;
}

sim::RolloutPolicy SelectedPolicy::rolloutPolicy() const {
    std::vector<const planner::Policy*> policies;
    for (const planner::Policy& p : components) policies.push_back(&p);
    return sim::RolloutPolicy(plan.product, policies, componentWeights);
}

nlohmann::json SelectedPolicy::toJson(const planner::Pdfa& pdfa) const {
    nlohmann::json j = {{"source", source},
                        {"index", index},
                        {"name", name},
                        {"weights", weights},
                        {"predicted_outcomes", perName(pdfa.classNames(), outcomes)},
                        {"predicted_value", perName(plan.objectives.names, value)}};
    if (source == "file") j["file"] = path;
    if (source == "mixture") {
        std::vector<std::size_t> numbers;
        for (std::size_t v : mixtureVertices) numbers.push_back(v + 1);
        j["mixture"] = {
            {"target", target}, {"vertices", numbers}, {"weights", mixtureWeights}, {"memoryless", memoryless}};
    }
    return j;
}

}  // namespace poplar::cli
