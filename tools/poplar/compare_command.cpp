// poplar compare: plans two or more policies (--weights, --random, --front; --policy K picks some) and prints,
// for every pair, how their exact class distributions compare under each of the three stochastic orders, and with
// --fronts whether each policy is nondominated among all policies under each order (docs/orders.md).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "model_source.h"
#include "plan_options.h"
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
    std::vector<std::size_t> policies;  // --policy K, 1-based within the one kind of policy planned
    bool fronts = false;
};

/// The policies to compare: all of the plan's, or those --policy picks from its one kind.
std::vector<PlannedPolicy> chosen(const planner::Plan& plan, const std::vector<std::size_t>& picks) {
    std::vector<PlannedPolicy> all = plannedPolicies(plan);
    if (!picks.empty()) {
        for (const PlannedPolicy& p : all)
            if (p.source != all.front().source)
                throw base::InputError(
                    "--policy K indexes one kind of policy: give only one of --weights, --random, --front");
        std::vector<PlannedPolicy> picked;
        for (std::size_t k : picks) {
            if (k > all.size())
                throw base::InputError("--policy " + std::to_string(k) + ": the plan has only " +
                                       std::to_string(all.size()) + " " + all.front().source + " policies");
            picked.push_back(all[k - 1]);
        }
        all = std::move(picked);
    }
    if (all.size() < 2)
        throw base::InputError("compare needs two or more policies, got " + std::to_string(all.size()) +
                               ": give --weights twice or more, --random K or --front (and --policy K to pick)");
    return all;
}

std::string relation(planner::Comparison c, std::size_t a, std::size_t b) {
    switch (c) {
        case planner::Comparison::equal:
            return "equal";
        case planner::Comparison::better:
            return "#" + std::to_string(a) + " dominates";
        case planner::Comparison::worse:
            return "#" + std::to_string(b) + " dominates";
        case planner::Comparison::incomparable:
            return "incomparable";
    }
    POPLAR_ASSERT(false, "unknown comparison");
    return "";
}

void printPolicies(const std::vector<PlannedPolicy>& policies, const planner::Pdfa& pdfa) {
    std::printf("\n%-4s %-12s", "#", "policy");
    for (const std::string& c : pdfa.classNames()) std::printf(" %10s", c.c_str());
    std::printf("\n");
    for (std::size_t k = 0; k < policies.size(); ++k) {
        std::printf("%-4zu %-12s", k + 1, policies[k].name.c_str());
        for (double p : policies[k].outcomes) std::printf(" %10.4f", p);
        std::printf("\n");
    }
}

void printPairs(const std::vector<PlannedPolicy>& policies, const planner::Pdfa& pdfa) {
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
    for (std::size_t a = 0; a < policies.size(); ++a)
        for (std::size_t b = a + 1; b < policies.size(); ++b) {
            std::vector<std::string> columns;
            for (planner::StochasticOrder order : planner::kStochasticOrders)
                columns.push_back(
                    relation(planner::compareDistributions(pdfa, order, policies[a].outcomes, policies[b].outcomes),
                             a + 1, b + 1));
            printRow("#" + std::to_string(a + 1) + " vs #" + std::to_string(b + 1), columns);
        }
}

/// Under each order, its exact front on the plan's product, and for each policy whether a mixture of the front's
/// vertices dominates it.
void printFronts(const std::vector<PlannedPolicy>& policies, const planner::Plan& plan, const LoadedModel& model,
                 const planner::PlanRequest& request, const GlobalOptions& global) {
    std::printf(
        "\nnondominated among all policies (against each order's exact front; gains below its epsilon %g "
        "do not count):\n",
        request.frontOptions.epsilon);
    for (planner::StochasticOrder order : planner::kStochasticOrders) {
        const planner::Objectives objectives = planner::makeObjectives(*model.pdfa, order);
        const planner::WeightedSolver solver(plan.product, objectives, request.solverOptions);
        ProgressBar bar(std::string(toString(order)) + " front", global.quiet);
        planner::FrontOptions frontOptions = request.frontOptions;
        frontOptions.progress = bar.callback();
        const planner::Front front = planner::computeFront(solver, frontOptions);
        std::printf("  %s: %zu objectives (%zu free), front of %zu vertices\n", toString(order), objectives.size(),
                    front.freeObjectives.size(), front.vertices.size());
        for (std::size_t k = 0; k < policies.size(); ++k) {
            const std::vector<double> value = objectives.valueOf(policies[k].outcomes);
            const auto mix = planner::dominatingMixture(front, value, std::max(1e-9, front.epsilon));
            if (!mix) {
                std::printf("    #%zu %-12s nondominated\n", k + 1, policies[k].name.c_str());
                continue;
            }
            double gain = 0;
            for (std::size_t i : front.freeObjectives) gain += mix->value[i] - value[i];
            std::printf("    #%zu %-12s dominated by a mixture of %zu front vertices (objectives gain %.3g in all)\n",
                        k + 1, policies[k].name.c_str(), mix->vertex.size(), gain);
        }
    }
}

void run(const CompareOptions& o, const GlobalOptions& global) {
    LoadedModel model = loadModel(o.model);
    const planner::Plan plan = [&] {
        ProgressBar bar("product", global.quiet);
        return planFor(model, o.plan, bar.callback());
    }();
    const std::vector<PlannedPolicy> policies = chosen(plan, o.policies);
    std::printf("planned under the %s order: %zu policies, compared by their exact class distributions\n",
                toString(plan.objectives.order), policies.size());
    printPolicies(policies, *model.pdfa);
    printPairs(policies, *model.pdfa);
    if (o.fronts) printFronts(policies, plan, model, makeRequest(o.plan, model), global);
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
    cmd->add_flag("--fronts", options->fronts,
                  "Also compute each order's exact front and say whether each policy is nondominated among all "
                  "policies (mixtures included) under each order");
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
