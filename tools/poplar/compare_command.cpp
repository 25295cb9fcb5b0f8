// poplar compare: plans two or more policies (--weights, --random, --front; --policy K picks some) or reads them
// (--policy-file, saved by plan --write-policies) and prints, for every pair, how their exact class distributions
// compare under each of the three stochastic orders, and with --fronts whether each policy is nondominated among
// all policies under each order; --json prints the same as one JSON document (docs/orders.md).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "model_source.h"
#include "plan_options.h"
#include "policy_file.h"
#include "policy_selection.h"
#include "poplar/base/errors.h"
#include "poplar/product/orders.h"
#include "poplar/solve/pareto.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

struct CompareOptions {
    ModelOptions model;
    PlanOptions plan;
    std::vector<std::size_t> policies;     // --policy K, 1-based within the one kind of policy planned
    std::vector<std::string> policyFiles;  // --policy-file FILE, compared after the planned ones
    bool fronts = false;
    bool json = false;

    bool plans() const { return !plan.weights.empty() || plan.random != 0 || plan.front; }
};

/// The planned policies to compare: all of the plan's, or those --policy picks from its one kind.
std::vector<PlannedPolicy> chosen(const planner::Plan& plan, const std::vector<std::size_t>& picks) {
    std::vector<PlannedPolicy> all = plannedPolicies(plan);
    if (picks.empty()) return all;
    std::vector<PlannedPolicy> picked;
    for (std::size_t k : picks) {
        checkPolicyNumber(sourcesOf(plan), k, false);
        picked.push_back(all[k - 1]);
    }
    return picked;
}

/// Throws InputError when fewer than two policies are to be compared.
void checkEnough(std::size_t policies) {
    if (policies < 2)
        throw base::InputError("compare needs two or more policies, got " + std::to_string(policies) +
                               ": give --weights twice or more, --random K or --front (and --policy K to pick), "
                               "or --policy-file");
}

/// The checks of the options that need only the PDFA (before the MDP is built): the plan options, --policy K
/// against the policies planned, and, when the count is known (no --front), that there are two or more policies.
void checkEarly(const CompareOptions& o, const LoadedModel& model) {
    if (!o.policies.empty() && !o.plans())
        throw base::InputError("--policy K picks among planned policies: give --weights, --random or --front");
    for (const std::string& file : o.policyFiles) checkPolicyFileName(file);
    checkPlanOptions(o.plan, model);
    const bool planned = o.plans() || o.policyFiles.empty();  // only policy files: no planned policy
    const std::vector<PolicySource> sources = planned ? plannedSources(o.plan) : std::vector<PolicySource>{};
    for (std::size_t k : o.policies) checkPolicyNumber(sources, k, false);
    if (o.plan.front) return;  // the number of vertices is not known yet
    std::size_t count = o.policies.size() + o.policyFiles.size();
    if (o.policies.empty())
        for (const PolicySource& s : sources) count += *s.count;
    checkEnough(count);
}

/// The policies read from --policy-file, evaluated exactly on the plan's product; `kept` owns them.
std::vector<PlannedPolicy> fromFiles(const std::vector<std::string>& files, const planner::Plan& plan,
                                     const LoadedModel& model, std::vector<planner::Policy>& kept) {
    std::vector<PlannedPolicy> out;
    kept.reserve(kept.size() + files.size());  // `out` points into it
    for (std::size_t k = 0; k < files.size(); ++k) {
        PolicyFromFile loaded = loadPolicyFile(files[k], plan.product, plan.objectives, model);
        kept.push_back(std::move(loaded.policy));
        out.push_back({"file",
                       k + 1,
                       policyFileLabel(files[k]),
                       {},
                       loaded.prediction.outcomes,
                       loaded.prediction.value,
                       &kept.back()});
    }
    return out;
}

/// "equal", "a dominates b", "b dominates a" or "incomparable" (a and b: the pair's first and second policy).
const char* relationName(planner::Comparison c) {
    switch (c) {
        case planner::Comparison::equal:
            return "equal";
        case planner::Comparison::better:
            return "a dominates b";
        case planner::Comparison::worse:
            return "b dominates a";
        case planner::Comparison::incomparable:
            return "incomparable";
    }
    POPLAR_ASSERT(false, "unknown comparison");
    return "";
}

/// The table's cell: "#a dominates" or "#b dominates" by policy number, else as relationName.
std::string relationCell(planner::Comparison c, std::size_t a, std::size_t b) {
    if (c == planner::Comparison::better) return "#" + std::to_string(a) + " dominates";
    if (c == planner::Comparison::worse) return "#" + std::to_string(b) + " dominates";
    return relationName(c);
}

/// Policies a < b (0-based) and their comparison under each order, in kStochasticOrders' order.
struct PairComparison {
    std::size_t a = 0, b = 0;
    std::vector<planner::Comparison> under;
};

std::vector<PairComparison> comparePairs(const std::vector<PlannedPolicy>& policies, const planner::Pdfa& pdfa) {
    std::vector<PairComparison> out;
    for (std::size_t a = 0; a < policies.size(); ++a)
        for (std::size_t b = a + 1; b < policies.size(); ++b) {
            PairComparison pair{a, b, {}};
            for (planner::StochasticOrder order : planner::kStochasticOrders)
                pair.under.push_back(
                    planner::compareDistributions(pdfa, order, policies[a].outcomes, policies[b].outcomes));
            out.push_back(std::move(pair));
        }
    return out;
}

/// A mixture of front vertices that dominates a policy: how many vertices, and its gain summed over the free
/// objectives.
struct Domination {
    std::size_t vertices = 0;
    double gain = 0;
};

/// One order's exact front and, per policy, a mixture of its vertices that dominates it (none: nondominated).
struct OrderVerdicts {
    planner::StochasticOrder order;
    std::size_t objectives = 0, freeObjectives = 0, vertices = 0;
    std::vector<std::optional<Domination>> policies;
};

std::vector<OrderVerdicts> frontVerdicts(const std::vector<PlannedPolicy>& policies, const planner::Plan& plan,
                                         const LoadedModel& model, const planner::PlanRequest& request,
                                         const GlobalOptions& global) {
    std::vector<OrderVerdicts> out;
    for (planner::StochasticOrder order : planner::kStochasticOrders) {
        const planner::Objectives objectives = planner::makeObjectives(*model.pdfa, order);
        const planner::WeightedSolver solver(plan.product, objectives, request.solverOptions);
        ProgressBar bar(std::string(toString(order)) + " front", global.quiet);
        planner::FrontOptions frontOptions = request.frontOptions;
        frontOptions.progress = bar.callback();
        const planner::Front front = planner::computeFront(solver, frontOptions);
        OrderVerdicts v{order, objectives.size(), front.freeObjectives.size(), front.vertices.size(), {}};
        for (const PlannedPolicy& p : policies) {
            const std::vector<double> value = objectives.valueOf(p.outcomes);
            const auto mix = planner::dominatingMixture(front, value, std::max(1e-9, front.epsilon));
            if (!mix) {
                v.policies.emplace_back();
                continue;
            }
            Domination d{mix->vertex.size(), 0.0};
            for (std::size_t i : front.freeObjectives) d.gain += mix->value[i] - value[i];
            v.policies.emplace_back(d);
        }
        out.push_back(std::move(v));
    }
    return out;
}

/// The width of the policy-name column.
int nameWidth(const std::vector<PlannedPolicy>& policies) {
    int width = 12;
    for (const PlannedPolicy& p : policies) width = std::max(width, static_cast<int>(p.name.size()));
    return width;
}

void printPolicies(const std::vector<PlannedPolicy>& policies, const planner::Pdfa& pdfa) {
    const int width = nameWidth(policies);
    std::printf("\n%-4s %-*s", "#", width, "policy");
    for (const std::string& c : pdfa.classNames()) std::printf(" %10s", c.c_str());
    std::printf("\n");
    for (std::size_t k = 0; k < policies.size(); ++k) {
        std::printf("%-4zu %-*s", k + 1, width, policies[k].name.c_str());
        for (double p : policies[k].outcomes) std::printf(" %10.4f", p);
        std::printf("\n");
    }
}

void printPairs(const std::vector<PairComparison>& pairs) {
    // One row per pair: its name, then one column per order.
    auto printRow = [](const std::string& first, const std::vector<std::string>& columns) {
        std::string line = first;
        line.resize(12, ' ');
        for (const std::string& c : columns) line += " " + c + std::string(c.size() < 16 ? 16 - c.size() : 0, ' ');
        line.erase(line.find_last_not_of(' ') + 1);
        std::printf("%s\n", line.c_str());
    };
    std::vector<std::string> header;
    for (planner::StochasticOrder order : planner::kStochasticOrders) header.push_back(toString(order));
    std::printf("\n");
    printRow("pair", header);
    for (const PairComparison& pair : pairs) {
        std::vector<std::string> columns;
        for (planner::Comparison c : pair.under) columns.push_back(relationCell(c, pair.a + 1, pair.b + 1));
        printRow("#" + std::to_string(pair.a + 1) + " vs #" + std::to_string(pair.b + 1), columns);
    }
}

void printFronts(const std::vector<PlannedPolicy>& policies, const std::vector<OrderVerdicts>& verdicts,
                 double epsilon) {
    std::printf(
        "\nnondominated among all policies (against each order's exact front; gains below its epsilon %g "
        "do not count):\n",
        epsilon);
    const int width = nameWidth(policies);
    for (const OrderVerdicts& v : verdicts) {
        std::printf("  %s: %zu objectives (%zu free), front of %zu vertices\n", toString(v.order), v.objectives,
                    v.freeObjectives, v.vertices);
        for (std::size_t k = 0; k < policies.size(); ++k) {
            const std::optional<Domination>& d = v.policies[k];
            if (!d)
                std::printf("    #%zu %-*s nondominated\n", k + 1, width, policies[k].name.c_str());
            else
                std::printf(
                    "    #%zu %-*s dominated by a mixture of %zu front vertices (objectives gain %.3g in all)\n", k + 1,
                    width, policies[k].name.c_str(), d->vertices, d->gain);
        }
    }
}

/// The comparison as one JSON document (docs/orders.md, "poplar compare").
nlohmann::json compareJson(const CompareOptions& o, const planner::Plan& plan, const planner::Pdfa& pdfa,
                           const std::vector<PlannedPolicy>& policies, const std::vector<PairComparison>& pairs,
                           const std::vector<OrderVerdicts>& verdicts, double epsilon) {
    nlohmann::json doc = {{"order", toString(plan.objectives.order)}, {"classes", pdfa.classNames()}};
    nlohmann::json& list = doc["policies"] = nlohmann::json::array();
    for (std::size_t k = 0; k < policies.size(); ++k) {
        const PlannedPolicy& p = policies[k];
        nlohmann::json j = {{"number", k + 1},
                            {"source", p.source},
                            {"index", p.index},
                            {"name", p.name},
                            {"outcomes", perName(pdfa.classNames(), p.outcomes)}};
        if (p.source == "file")
            j["file"] = o.policyFiles[p.index - 1];
        else
            j["weights"] = p.weights;
        list.push_back(std::move(j));
    }
    nlohmann::json& pairList = doc["pairs"] = nlohmann::json::array();
    for (const PairComparison& pair : pairs) {
        nlohmann::json j = {{"a", pair.a + 1}, {"b", pair.b + 1}};
        for (std::size_t i = 0; i < pair.under.size(); ++i)
            j[toString(planner::kStochasticOrders[i])] = relationName(pair.under[i]);
        pairList.push_back(std::move(j));
    }
    if (!o.fronts) return doc;
    nlohmann::json& fronts = doc["fronts"] = nlohmann::json::array();
    for (const OrderVerdicts& v : verdicts) {
        nlohmann::json j = {{"order", toString(v.order)}, {"epsilon", epsilon},
                            {"objectives", v.objectives}, {"free_objectives", v.freeObjectives},
                            {"vertices", v.vertices},     {"policies", nlohmann::json::array()}};
        for (std::size_t k = 0; k < v.policies.size(); ++k) {
            nlohmann::json pj = {{"number", k + 1}, {"nondominated", !v.policies[k].has_value()}};
            if (v.policies[k]) {
                pj["mixture_vertices"] = v.policies[k]->vertices;
                pj["gain"] = v.policies[k]->gain;
            }
            j["policies"].push_back(std::move(pj));
        }
        fronts.push_back(std::move(j));
    }
    return doc;
}

void run(const CompareOptions& o, const GlobalOptions& global) {
    LoadedModel model = loadModel(o.model, [&](const LoadedModel& m) { checkEarly(o, m); });
    const planner::Plan plan = [&] {
        ProgressBar bar("product", global.quiet);
        // With only policy files, just the product and the objectives.
        return planFor(model, o.plan, bar.callback(), o.plans() || o.policyFiles.empty());
    }();
    std::vector<PlannedPolicy> policies = chosen(plan, o.policies);
    std::vector<planner::Policy> filePolicies;
    for (PlannedPolicy& p : fromFiles(o.policyFiles, plan, model, filePolicies)) policies.push_back(std::move(p));
    checkEnough(policies.size());
    const std::vector<PairComparison> pairs = comparePairs(policies, *model.pdfa);
    const planner::PlanRequest request = makeRequest(o.plan, model);
    const std::vector<OrderVerdicts> verdicts =
        o.fronts ? frontVerdicts(policies, plan, model, request, global) : std::vector<OrderVerdicts>{};
    const double epsilon = request.frontOptions.epsilon;
    if (o.json) {
        std::printf("%s\n", compareJson(o, plan, *model.pdfa, policies, pairs, verdicts, epsilon).dump(2).c_str());
        return;
    }
    std::printf("planned under the %s order: %zu policies, compared by their exact class distributions\n",
                toString(plan.objectives.order), policies.size());
    printPolicies(policies, *model.pdfa);
    printPairs(pairs);
    if (o.fronts) printFronts(policies, verdicts, epsilon);
}

}  // namespace

void registerCompare(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Compare two or more policies under the weak, weak-star and strong stochastic orders");
    addModelOptions(*cmd, options->model);
    addPlanOptions(*cmd, options->plan);
    cmd->add_option("--policy", options->policies,
                    "Compare only policy K (repeatable; 1-based, as numbered by plan) of the one kind planned")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--policy-file", options->policyFiles,
                    "Also compare a policy saved by plan --write-policies (policy-*.json or .csv; repeatable); it "
                    "must be for this model's product")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--json", options->json,
                  "Print the comparison as one JSON document (policies, their class distributions, each pair under "
                  "each order, and with --fronts the verdicts) instead of the tables");
    cmd->add_flag("--fronts", options->fronts,
                  "Also compute each order's exact front and say whether each policy is nondominated among all "
                  "policies (mixtures included) under each order");
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
