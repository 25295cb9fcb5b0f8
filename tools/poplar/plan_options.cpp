#include "plan_options.h"

#include "number_list.h"
#include "poplar/product/orders.h"
#include "poplar/rollout/threads.h"

namespace poplar::cli {

void addPlanOptions(CLI::App& cmd, PlanOptions& o) {
    cmd.add_option("--order", o.order,
                   "Stochastic order whose objectives to plan for: weak (one per class, the paper's), weak-star (one "
                   "per class) or strong (one per up-set); default the scenario's order:, else weak")
        ->check(CLI::IsMember({"weak", "weak-star", "strong"}));
    cmd.add_option("--weights", o.weights, "Weight vector w1,...,wN (one per objective, normalised; repeatable)")
        ->take_all();
    cmd.add_option("--random", o.random, "The paper's method: this many weight vectors drawn from the simplex")
        ->check(CLI::Range(std::size_t{0}, std::size_t{100'000}));
    cmd.add_option("--seed", o.seed, "Seed of the random weights");
    cmd.add_flag("--front", o.front, "Compute the exact convex Pareto front");
    cmd.add_option("--epsilon", o.epsilon, "Front: stop when no weight improves by more than this")
        ->check(CLI::Range(0.0, 1.0));
    cmd.add_option("--max-states", o.maxStates, "Refuse products with more states than this")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 32));
}

planner::StochasticOrder orderFor(const PlanOptions& o, const LoadedModel& model) {
    if (!o.order.empty()) return planner::parseStochasticOrder(o.order, {"", 0, "--order"});
    if (model.scenario && model.scenario->order) return *model.scenario->order;
    return planner::StochasticOrder::weak;
}

std::size_t objectiveCount(const PlanOptions& o, const LoadedModel& model) {
    return planner::makeObjectives(*model.pdfa, orderFor(o, model)).size();
}

std::size_t weightedCount(const PlanOptions& o) {
    const bool nothingAsked = o.weights.empty() && o.random == 0 && !o.front;
    return nothingAsked ? 1 : o.weights.size();
}

namespace {

/// The weight vectors of the weighted policies, parsed against `n` objectives.
std::vector<std::vector<double>> weightVectors(const PlanOptions& o, std::size_t n) {
    std::vector<std::vector<double>> out;
    for (const auto& w : o.weights) out.push_back(parseWeights(w, n));
    if (out.size() < weightedCount(o)) out.push_back(std::vector<double>(n, 1.0 / double(n)));  // the equal weights
    return out;
}

}  // namespace

void checkPlanOptions(const PlanOptions& o, const LoadedModel& model) { weightVectors(o, objectiveCount(o, model)); }

planner::PlanRequest makeRequest(const PlanOptions& o, const LoadedModel& model) {
    planner::PlanRequest r;
    r.order = orderFor(o, model);
    if (model.scenario) r.solverOptions.assumptionHint = sim::GardenMdp::assumptionHint(*model.scenario);
    r.weights = weightVectors(o, objectiveCount(o, model));
    r.randomCount = o.random;
    r.seed = o.seed;
    r.front = o.front;
    r.frontOptions.epsilon = o.epsilon;
    r.productOptions.maxStates = o.maxStates;
    limitProduct(model, r.productOptions);
    r.solverOptions.threads = static_cast<std::size_t>(sim::defaultThreads());
    r.productOptions.threads = r.solverOptions.threads;
    return r;
}

}  // namespace poplar::cli
