#pragma once
// Small products built directly (no PDFA), random instances, and brute-force references for the solver tests.

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <vector>

#include "../automata/class_orders.h"
#include "poplar/base/random.h"
#include "poplar/product/product.h"

namespace poplar::test {

using planner::ClassMask;
using planner::Objectives;
using planner::Product;
using planner::StateId;

/// One choice: action name and (successor, probability) entries.
struct Choice {
    std::string action;
    std::vector<std::pair<StateId, double>> to;
};

/// A product from per-state choice lists; goalClass[s] >= 0 marks goal states (they must have no choices).
inline Product makeProduct(const std::vector<std::vector<Choice>>& states, const std::vector<int>& goalClass,
                           std::uint32_t numClasses, StateId initial = 0) {
    planner::SparseModelBuilder b;
    for (const auto& choices : states) {
        b.startState();
        for (const auto& c : choices) {
            b.startRow(b.actionId(c.action));
            for (auto [t, p] : c.to) b.addEntry(t, p);
        }
    }
    Product p;
    p.model = std::move(b).build(initial);
    p.numClasses = numClasses;
    for (std::size_t s = 0; s < states.size(); ++s) {
        p.mdpState.push_back(StateId(s));
        p.pdfaState.push_back(0);
        p.goalClass.push_back(goalClass[s] < 0 ? Product::kNotGoal : std::uint32_t(goalClass[s]));
    }
    return p;
}

/// Objectives from "better" relations: better[c] = mask of classes strictly preferred to c (transitively closed).
inline Objectives makeObjectives(const std::vector<ClassMask>& better) {
    Objectives o;
    for (std::size_t c = 0; c < better.size(); ++c) {
        o.names.push_back("c" + std::to_string(c));
        o.classes.push_back((ClassMask{1} << c) | better[c]);
    }
    return o;
}

/// A random product: `n` decision states, then one goal state per class. Acyclic: rows go to higher states.
/// Cyclic: rows may go anywhere, but every row reaches a goal directly with probability >= 0.2 (all proper).
inline Product randomProduct(std::size_t n, std::size_t classes, bool cyclic, base::CounterRng& rng) {
    std::vector<std::vector<Choice>> states(n + classes);
    std::vector<int> goal(n + classes, -1);
    for (std::size_t c = 0; c < classes; ++c) goal[n + c] = int(c);
    for (std::size_t s = 0; s < n; ++s) {
        const std::size_t actions = 1 + rng.below(2) + (s == 0 ? 1 : 0);
        for (std::size_t a = 0; a < actions; ++a) {
            Choice ch{"a" + std::to_string(a), {}};
            std::vector<double> w;
            std::vector<StateId> t;
            const std::size_t k = 1 + rng.below(3);
            for (std::size_t j = 0; j < k; ++j) {
                StateId target;
                if (cyclic)
                    target = StateId(rng.below(n + classes));
                else
                    target = StateId(s + 1 + rng.below(n + classes - s - 1));
                t.push_back(target);
                w.push_back(0.1 + rng.uniform());
            }
            double sum = 0;
            for (double x : w) sum += x;
            const double scale = cyclic ? 0.8 : 1.0;
            for (std::size_t j = 0; j < k; ++j) ch.to.emplace_back(t[j], scale * w[j] / sum);
            if (cyclic) ch.to.emplace_back(StateId(n + rng.below(classes)), 0.2);
            states[s].push_back(ch);
        }
    }
    return makeProduct(states, goal, std::uint32_t(classes));
}

/// Every deterministic memoryless policy's outcome distribution, evaluated by a dense linear solve
/// (independent of the planner's evaluator).
inline std::vector<std::vector<double>> bruteForceOutcomes(const Product& p) {
    const auto& m = p.model;
    const StateId n = m.numStates();
    std::vector<std::uint32_t> choice(n, 0);
    std::vector<std::vector<double>> out;
    for (;;) {
        Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
        Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, p.numClasses);
        for (StateId s = 0; s < n; ++s) {
            if (p.isGoal(s)) {
                b(s, p.goalClass[s]) = 1.0;
                continue;
            }
            const auto r = m.rowBegin(s) + choice[s];
            const auto succ = m.successors(r);
            const auto prob = m.probabilities(r);
            for (std::size_t k = 0; k < succ.size(); ++k) a(s, succ[k]) -= prob[k];
        }
        Eigen::MatrixXd x = a.fullPivLu().solve(b);
        std::vector<double> d(p.numClasses);
        for (std::uint32_t c = 0; c < p.numClasses; ++c) d[c] = x(m.initial(), c);
        out.push_back(d);
        StateId s = 0;
        while (s < n && (p.isGoal(s) || ++choice[s] == m.numChoices(s))) {
            if (!p.isGoal(s)) choice[s] = 0;
            ++s;
        }
        if (s == n) break;
    }
    return out;
}

}  // namespace poplar::test
