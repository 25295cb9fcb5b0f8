#include "plan_table.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "policy_selection.h"
#include "poplar/base/format.h"

namespace poplar::cli {

namespace {

/// The columns of a policy's row, after an optional first column (the objective it is the best for).
void header(const char* first) {
    std::printf("%s%-11s %-34s %-34s %s\n", first, "policy", "weights", "value vector", "outcomes");
}

void row(const std::string& first, const PlannedPolicy& p) {
    std::printf("%s%-11s %-34s %-34s %s\n", first.c_str(), p.name.c_str(), base::formatVector(p.weights, 2).c_str(),
                base::formatVector(p.value).c_str(), base::formatVector(p.outcomes).c_str());
}

/// `policies` as rows.
void printRows(const std::vector<PlannedPolicy>& policies, std::size_t count) {
    std::printf("\n");
    header("");
    for (std::size_t k = 0; k < count; ++k) row("", policies[k]);
}

void printCounts(const planner::Plan& plan) {
    std::printf("\npolicies: %zu for --weights, %zu for random weights", plan.weighted.size(), plan.random.size());
    if (!plan.random.empty()) {
        const planner::RandomSummary r = planner::summariseRandom(plan.random);
        std::printf(" (%zu distinct value vectors, %zu dominated pairs)", r.distinct, r.dominatedPairs);
    }
    std::printf("\n");
    if (const auto& f = plan.front)
        std::printf("exact front: %zu vertices, gap %.3g (epsilon %.3g), %zu solves\n", f->vertices.size(), f->gap,
                    f->epsilon, f->solves);
}

/// For each objective, the policy of highest value (the first of equals): among the front's vertices when there
/// is a front, else among all. The front's constant objectives have no best policy.
void printExtremes(const planner::Plan& plan, const std::vector<PlannedPolicy>& all) {
    std::vector<const PlannedPolicy*> candidates;
    for (const PlannedPolicy& p : all)
        if (!plan.front || p.source == "vertex") candidates.push_back(&p);
    std::printf("\nhighest value of each objective (of %zu %s):\n", candidates.size(),
                plan.front ? "front vertices" : "policies");
    header("objective  ");
    const std::vector<std::size_t> none;
    const std::vector<std::size_t>& constant = plan.front ? plan.front->constantObjectives : none;
    for (std::size_t i = 0; i < plan.objectives.size(); ++i) {
        if (const auto c = std::find(constant.begin(), constant.end(), i); c != constant.end()) {
            std::printf("%-10s (the same value %.4f for every policy)\n", plan.objectives.names[i].c_str(),
                        plan.front->constantValues[c - constant.begin()]);
            continue;
        }
        const PlannedPolicy* best = candidates.front();
        for (const PlannedPolicy* p : candidates)
            if (p->value[i] > best->value[i]) best = p;
        char first[16];
        std::snprintf(first, sizeof first, "%-10s ", plan.objectives.names[i].c_str());
        row(first, *best);
    }
}

}  // namespace

void printPolicies(const planner::Plan& plan, const std::string& table) {
    const std::vector<PlannedPolicy> all = plannedPolicies(plan);
    printCounts(plan);
    if (table == "all") return printRows(all, all.size());
    if (!plan.weighted.empty()) printRows(all, plan.weighted.size());  // they come first
    if (all.size() > plan.weighted.size()) printExtremes(plan, all);
    std::printf("\n(every policy: --table all, and plan.json)\n");
}

}  // namespace poplar::cli
