#include "poplar/solve/policy.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "poplar/base/errors.h"
#include "poplar/model/structure.h"

namespace poplar::planner {

Policy Policy::deterministic(const SparseModel& model, std::vector<RowId> choice) {
    POPLAR_ASSERT(choice.size() == model.numStates(), "one choice per state");
    for (StateId s = 0; s < model.numStates(); ++s) {
        if (model.numChoices(s) == 0) continue;
        POPLAR_ASSERT(choice[s] >= model.rowBegin(s) && choice[s] < model.rowEnd(s), "choice outside its group");
    }
    Policy p;
    p.choice_ = std::move(choice);
    return p;
}

Policy Policy::deterministic(const SparseModel& model, std::shared_ptr<const SharedChoices> shared,
                             std::vector<RowId> own) {
    return deterministic(model.groupStart(), std::move(shared), std::move(own));
}

Policy Policy::deterministic(std::span<const RowId> groupStart, std::shared_ptr<const SharedChoices> shared,
                             std::vector<RowId> own) {
    POPLAR_ASSERT(shared && shared->base.size() + 1 == groupStart.size() && own.size() == shared->states.size(),
                  "shared choices of this model, one own choice per slot");
    for (std::size_t k = 0; k < own.size(); ++k) {
        const StateId s = shared->states[k];
        POPLAR_ASSERT(own[k] >= groupStart[s] && own[k] < groupStart[s + 1], "choice outside its group");
    }
    Policy p;
    p.choice_ = std::move(own);
    p.shared_ = std::move(shared);
    return p;
}

Policy Policy::stochastic(const SparseModel& model, std::vector<double> rowProb) {
    POPLAR_ASSERT(rowProb.size() == model.numRows(), "one probability per row");
    std::vector<RowId> choice(model.numStates(), 0);
    bool oneHot = true;
    for (StateId s = 0; s < model.numStates(); ++s) {
        if (model.numChoices(s) == 0) continue;
        RowId best = model.rowBegin(s);
        for (RowId r = model.rowBegin(s); r < model.rowEnd(s); ++r) {
            if (rowProb[r] > rowProb[best]) best = r;
            oneHot &= rowProb[r] == 0.0 || rowProb[r] == 1.0;
        }
        choice[s] = best;
    }
    Policy p;
    p.choice_ = std::move(choice);
    if (!oneHot) p.rowProb_ = std::move(rowProb);
    return p;
}

RowId Policy::chosenRow(StateId s) const {
    POPLAR_ASSERT(isDeterministic(), "chosenRow of a stochastic policy");
    return row(s);
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

/// The unknowns (non-goal states reachable under the policy) and the LU factors of I - P_mu over them.
struct LinearSystem {
    std::vector<std::int64_t> unknown;  // state -> unknown index or -1
    std::vector<StateId> stateOf;
    Eigen::SparseLU<SpMat> lu;
};

/// Non-goal states reachable from x0 under the policy; throws ModelError when one of them cannot reach a goal.
std::vector<char> reachableProperStates(const Product& product, const Policy& policy) {
    const SparseModel& m = product.model;
    const StateId n = m.numStates();
    std::vector<char> reach(n, 0);
    std::vector<StateId> stack{m.initial()};
    reach[m.initial()] = 1;
    std::vector<std::vector<StateId>> pred(n);
    while (!stack.empty()) {
        const StateId s = stack.back();
        stack.pop_back();
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            if (policy.probability(s, r) == 0.0) continue;
            for (StateId t : m.successors(r)) {
                pred[t].push_back(s);
                if (!reach[t]) reach[t] = 1, stack.push_back(t);
            }
        }
    }
    std::vector<char> toGoal(n, 0);
    for (StateId s = 0; s < n; ++s)
        if (reach[s] && product.isGoal(s)) toGoal[s] = 1, stack.push_back(s);
    while (!stack.empty()) {
        const StateId t = stack.back();
        stack.pop_back();
        for (StateId s : pred[t])
            if (!toGoal[s]) toGoal[s] = 1, stack.push_back(s);
    }
    for (StateId s = 0; s < n; ++s)
        if (reach[s] && !toGoal[s])
            throw base::ModelError("the policy is not proper: from product state " + std::to_string(s) +
                                   " it never reaches a goal state");
    for (StateId s = 0; s < n; ++s)
        if (product.isGoal(s)) reach[s] = 0;
    return reach;
}

void factorise(const Product& product, const Policy& policy, bool transpose, LinearSystem& sys) {
    const SparseModel& m = product.model;
    const std::vector<char> unknownState = reachableProperStates(product, policy);
    sys.unknown.assign(m.numStates(), -1);
    for (StateId s = 0; s < m.numStates(); ++s)
        if (unknownState[s]) sys.unknown[s] = static_cast<std::int64_t>(sys.stateOf.size()), sys.stateOf.push_back(s);
    const auto n = static_cast<Eigen::Index>(sys.stateOf.size());
    std::vector<Eigen::Triplet<double>> t;
    for (Eigen::Index i = 0; i < n; ++i) {
        t.emplace_back(i, i, 1.0);
        const StateId s = sys.stateOf[i];
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            if (policy.probability(s, r) == 0.0) continue;
            const auto succ = m.successors(r);
            const auto prob = m.probabilities(r);
            for (std::size_t k = 0; k < succ.size(); ++k) {
                const auto j = sys.unknown[succ[k]];
                if (j < 0) continue;
                const double v = -policy.probability(s, r) * prob[k];
                if (transpose)
                    t.emplace_back(j, i, v);
                else
                    t.emplace_back(i, j, v);
            }
        }
    }
    SpMat a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    sys.lu.compute(a);
    POPLAR_ASSERT(sys.lu.info() == Eigen::Success, "a proper policy's linear system must be regular");
}

}  // namespace

Evaluation evaluatePolicy(const Product& product, const Objectives& objectives, const Policy& policy) {
    const SparseModel& m = product.model;
    const std::size_t nc = product.numClasses;
    POPLAR_ASSERT(policy.numStates() == m.numStates(), "policy does not fit the model");
    Evaluation e;
    e.outcomes.assign(nc, 0.0);
    if (auto order = topologicalOrder(m)) {
        std::vector<double> dist(std::size_t(m.numStates()) * nc, 0.0);
        for (auto it = order->rbegin(); it != order->rend(); ++it) {
            const StateId s = *it;
            double* d = &dist[std::size_t(s) * nc];
            if (product.isGoal(s)) {
                d[product.goalClass[s]] = 1.0;
                continue;
            }
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                const double pr = policy.probability(s, r);
                if (pr == 0.0) continue;
                const auto succ = m.successors(r);
                const auto prob = m.probabilities(r);
                for (std::size_t k = 0; k < succ.size(); ++k) {
                    const double w = pr * prob[k];
                    const double* ds = &dist[std::size_t(succ[k]) * nc];
                    for (std::size_t c = 0; c < nc; ++c) d[c] += w * ds[c];
                }
            }
        }
        for (std::size_t c = 0; c < nc; ++c) e.outcomes[c] = dist[std::size_t(m.initial()) * nc + c];
    } else if (product.isGoal(m.initial())) {
        e.outcomes[product.goalClass[m.initial()]] = 1.0;
    } else {
        LinearSystem sys;
        factorise(product, policy, false, sys);
        const auto n = static_cast<Eigen::Index>(sys.stateOf.size());
        for (std::size_t c = 0; c < nc; ++c) {
            Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
            for (Eigen::Index i = 0; i < n; ++i) {
                const StateId s = sys.stateOf[i];
                for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                    if (policy.probability(s, r) == 0.0) continue;
                    const auto succ = m.successors(r);
                    const auto prob = m.probabilities(r);
                    for (std::size_t k = 0; k < succ.size(); ++k)
                        if (product.goalClass[succ[k]] == c) b[i] += policy.probability(s, r) * prob[k];
                }
            }
            Eigen::VectorXd x = sys.lu.solve(b);
            e.outcomes[c] = x[sys.unknown[m.initial()]];
        }
    }
    e.value = objectives.valueOf(e.outcomes);
    return e;
}

std::vector<double> occupationMeasure(const Product& product, const Policy& policy) {
    const SparseModel& m = product.model;
    std::vector<double> y(m.numStates(), 0.0);
    if (auto order = topologicalOrder(m)) {
        y[m.initial()] = 1.0;
        for (StateId s : *order) {
            if (y[s] == 0.0) continue;
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                const double pr = policy.probability(s, r);
                if (pr == 0.0) continue;
                const auto succ = m.successors(r);
                const auto prob = m.probabilities(r);
                for (std::size_t k = 0; k < succ.size(); ++k) y[succ[k]] += y[s] * pr * prob[k];
            }
        }
        return y;
    }
    if (product.isGoal(m.initial())) {
        y[m.initial()] = 1.0;
        return y;
    }
    LinearSystem sys;
    factorise(product, policy, true, sys);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sys.stateOf.size()));
    b[sys.unknown[m.initial()]] = 1.0;
    Eigen::VectorXd x = sys.lu.solve(b);
    for (std::size_t i = 0; i < sys.stateOf.size(); ++i) y[sys.stateOf[i]] = x[static_cast<Eigen::Index>(i)];
    // Goal states: inflow from the non-goal states.
    for (std::size_t i = 0; i < sys.stateOf.size(); ++i) {
        const StateId s = sys.stateOf[i];
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            const auto succ = m.successors(r);
            const auto prob = m.probabilities(r);
            for (std::size_t k = 0; k < succ.size(); ++k)
                if (product.isGoal(succ[k])) y[succ[k]] += y[s] * policy.probability(s, r) * prob[k];
        }
    }
    return y;
}

}  // namespace poplar::planner
