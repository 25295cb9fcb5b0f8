#include "poplar/solve/plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>

#include "poplar/base/errors.h"
#include "poplar/base/memory_ledger.h"
#include "poplar/product/orders.h"

namespace poplar::planner {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json outcomesJson(const std::vector<double>& outcomes, const Pdfa& pdfa) {
    nlohmann::json o = nlohmann::json::object();
    for (std::size_t c = 0; c < outcomes.size(); ++c) o[pdfa.classNames()[c]] = outcomes[c];
    return o;
}

nlohmann::json policyJson(const WeightedResult& r, const Pdfa& pdfa, const std::string& source, std::size_t index) {
    return {{"source", source},
            {"index", index},
            {"weights", r.weights},
            {"value", r.value},
            {"outcomes", outcomesJson(r.outcomes, pdfa)},
            {"exact", r.exact},
            {"gap", r.gap}};
}

/// The solver of a stored or implicit product, with `options`; an allocation that fails is a LimitError, and the
/// Assumption 1 error a ModelError, at the model's file and line.
template <class ProductModel>
WeightedSolver solverFor(const ProductModel& product, const Plan& plan, const PlanRequest& request,
                         const SolverOptions& options) {
    try {
        return WeightedSolver(product, plan.objectives, options);
    } catch (const base::ModelError& e) {  // Assumption 1: at the model's file and line
        if (!e.where().file.empty() || request.productOptions.source.file.empty()) throw;
        throw base::ModelError(request.productOptions.source, e.what());
    } catch (const std::bad_alloc&) {
        throw base::LimitError(request.productOptions.source,
                               "out of memory while preparing the solver for the product of " +
                                   std::to_string(plan.sizes.productStates) + " states and " +
                                   std::to_string(plan.sizes.productTransitions) +
                                   " transitions; use a smaller MDP or PDFA, or more memory");
    }
}

/// The request's policies, given the product and its objectives, counted in `memory` (the solver's) first; the
/// front counts its own.
void solveRequest(Plan& plan, const WeightedSolver& solver, const PlanRequest& request,
                  const base::MemoryLedger& memory) {
    solver.countResults(request.weights.size() + request.randomCount);
    auto t = std::chrono::steady_clock::now();
    plan.weighted = solver.solveMany(request.weights);
    plan.timings.weighted = secondsSince(t);
    t = std::chrono::steady_clock::now();
    if (request.randomCount > 0) plan.random = solveRandomWeights(solver, request.randomCount, request.seed);
    plan.timings.random = secondsSince(t);
    t = std::chrono::steady_clock::now();
    if (request.front || !request.targets.empty()) plan.front = computeFront(solver, request.frontOptions);
    for (const auto& target : request.targets) plan.mixtures.push_back(mixtureFor(*plan.front, target));
    plan.timings.front = secondsSince(t);
    plan.memory.peak = memory.peak();
}

}  // namespace

Plan makePlan(const LabeledMdp& mdp, const Pdfa& pdfa, const PlanRequest& request, double mdpSeconds) {
    Plan plan;
    plan.timings.mdp = mdpSeconds;
    auto t = std::chrono::steady_clock::now();
    plan.product = buildProduct(mdp, pdfa, request.productOptions);
    plan.objectives = makeObjectives(pdfa, request.order);
    plan.timings.product = secondsSince(t);
    const SparseModel& m = plan.product.model;
    plan.sizes = {mdp.numStates(), mdp.model().numTransitions(), m.numStates(), m.numRows(), m.numTransitions()};
    t = std::chrono::steady_clock::now();
    SolverOptions options = request.solverOptions;  // states named "(s, q)" in the Assumption 1 error
    if (!options.stateName) options.stateName = [&](StateId x) { return productStateName(plan.product, mdp, pdfa, x); };
    plan.memory.mdp = mdp.bytes();
    plan.memory.product = Product::kBytesPerState * m.numStates() + Product::kBytesPerRow * m.numRows() +
                          Product::kBytesPerTransition * m.numTransitions();
    base::MemoryLedger memory(request.productOptions.maxBytes, request.productOptions.source,
                              plan.memory.mdp + plan.memory.product);
    options.memory = &memory;
    const WeightedSolver solver = solverFor(plan.product, plan, request, options);
    plan.timings.setup = secondsSince(t);
    solveRequest(plan, solver, request, memory);
    return plan;
}

Plan makePlan(const MdpRows& mdp, const Pdfa& pdfa, const PlanRequest& request, double mdpSeconds) {
    Plan plan;
    plan.timings.mdp = mdpSeconds;
    auto t = std::chrono::steady_clock::now();
    const ProductSpace& space = plan.space.emplace(mdp, pdfa, request.productOptions);
    plan.objectives = makeObjectives(pdfa, request.order);
    plan.timings.product = secondsSince(t);
    const MdpSize size = mdp.storedSize().value_or(space.reachableMdp());
    plan.sizes = {size.states, size.transitions, space.numStates(), space.numRows(), space.numTransitions()};
    t = std::chrono::steady_clock::now();
    plan.memory.mdp = mdp.bytes();
    plan.memory.product = space.bytes();
    base::MemoryLedger memory(request.productOptions.maxBytes, request.productOptions.source,
                              plan.memory.mdp + plan.memory.product);
    SolverOptions options = request.solverOptions;
    options.memory = &memory;
    const WeightedSolver solver = solverFor(space, plan, request, options);
    plan.timings.setup = secondsSince(t);
    solveRequest(plan, solver, request, memory);
    return plan;
}

nlohmann::json planToJson(const Plan& plan, const Pdfa& pdfa, const PlanRequest& request) {
    nlohmann::json j;
    j["model"] = {{"mdp_states", plan.sizes.mdpStates},
                  {"mdp_transitions", plan.sizes.mdpTransitions},
                  {"product_states", plan.sizes.productStates},
                  {"product_choices", plan.sizes.productChoices},
                  {"product_transitions", plan.sizes.productTransitions}};
    j["classes"] = pdfa.classNames();
    j["order"] = toString(plan.objectives.order);
    j["objectives"] = nlohmann::json::array();
    for (std::size_t i = 0; i < plan.objectives.size(); ++i) {
        std::vector<std::string> members;
        for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c)
            if ((plan.objectives.classes[i] >> c) & 1u) members.push_back(pdfa.classNames()[c]);
        j["objectives"].push_back({{"name", plan.objectives.names[i]}, {"classes", members}});
    }
    j["policies"] = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.weighted.size(); ++k)
        j["policies"].push_back(policyJson(plan.weighted[k], pdfa, "weights", k));
    for (std::size_t k = 0; k < plan.random.size(); ++k)
        j["policies"].push_back(policyJson(plan.random[k], pdfa, "random", k));
    if (!plan.random.empty()) {
        const RandomSummary r = summariseRandom(plan.random);
        j["random"] = {{"count", plan.random.size()},
                       {"seed", request.seed},
                       {"distinct_policies", r.distinct},
                       {"dominated_pairs", r.dominatedPairs}};
    }
    if (plan.front) {
        const Front& f = *plan.front;
        nlohmann::json v = nlohmann::json::array();
        for (const auto& vertex : f.vertices)
            v.push_back({{"value", vertex.value},
                         {"weights", vertex.weights},
                         {"outcomes", outcomesJson(vertex.outcomes, pdfa)}});
        std::vector<std::string> constant;
        for (std::size_t i : f.constantObjectives) constant.push_back(plan.objectives.names[i]);
        j["front"] = {{"vertices", v},
                      {"epsilon", f.epsilon},
                      {"gap", f.gap},
                      {"solves", f.solves},
                      {"constant_objectives", constant},
                      {"constant_values", f.constantValues}};
    }
    j["mixtures"] = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.mixtures.size(); ++k) {
        const Mixture& m = plan.mixtures[k];
        j["mixtures"].push_back(
            {{"target", request.targets[k]}, {"vertices", m.vertex}, {"weights", m.weight}, {"value", m.value}});
    }
    j["timings_seconds"] = {
        {"mdp", plan.timings.mdp},           {"product", plan.timings.product}, {"solver_setup", plan.timings.setup},
        {"weighted", plan.timings.weighted}, {"random", plan.timings.random},   {"front", plan.timings.front}};
    return j;
}

RandomSummary summariseRandom(const std::vector<WeightedResult>& results) {
    std::vector<std::vector<double>> values;
    for (const auto& r : results) {
        bool seen = false;
        for (const auto& v : values) {
            double diff = 0.0;
            for (std::size_t i = 0; i < v.size(); ++i) diff = std::max(diff, std::abs(v[i] - r.value[i]));
            seen |= diff <= 1e-12;
        }
        if (!seen) values.push_back(r.value);
    }
    return {values.size(), dominatedPairs(values).size()};
}

}  // namespace poplar::planner
