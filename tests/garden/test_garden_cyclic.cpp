// The cyclic gardens (chargers restore the battery; steps fail with bee.failure): the planner's interval iteration
// against independent computations on its product: a direct sparse LU solve (Eigen) of the chain the returned
// policy induces, and plain value iteration for the optimum; the front and its mixtures; the Assumption 1 error
// for chargers without failures.
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "planned_garden.h"
#include "poplar/base/errors.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/plan.h"

using namespace poplar;
using planner::Product;
using planner::RowId;
using planner::StateId;
using test::PlannedGarden;
using test::repositoryScenario;

namespace {

/// The class distribution of a deterministic policy from x0: the non-goal states it reaches, then per class c the
/// solution of (I - P) x = b_c over them, b_c(s) = P(s -> a goal state of class c).
std::vector<double> chainOutcomes(const Product& p, const planner::Policy& policy) {
    const auto& m = p.model;
    std::vector<std::int64_t> unknown(m.numStates(), -1);
    std::vector<StateId> states{m.initial()};
    unknown[m.initial()] = 0;
    for (std::size_t i = 0; i < states.size(); ++i)
        for (StateId t : m.successors(policy.chosenRow(states[i])))
            if (!p.isGoal(t) && unknown[t] < 0) {
                unknown[t] = static_cast<std::int64_t>(states.size());
                states.push_back(t);
            }
    const auto n = static_cast<Eigen::Index>(states.size());
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, p.numClasses);
    for (Eigen::Index i = 0; i < n; ++i) {
        entries.emplace_back(i, i, 1.0);
        const RowId r = policy.chosenRow(states[static_cast<std::size_t>(i)]);
        for (std::size_t k = 0; k < m.successors(r).size(); ++k) {
            const StateId t = m.successors(r)[k];
            const double pr = m.probabilities(r)[k];
            if (p.isGoal(t))
                b(i, p.goalClass[t]) += pr;
            else
                entries.emplace_back(i, unknown[t], -pr);
        }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
    REQUIRE(lu.info() == Eigen::Success);
    const Eigen::MatrixXd x = lu.solve(b);
    std::vector<double> out(p.numClasses);
    for (std::uint32_t c = 0; c < p.numClasses; ++c) out[c] = x(0, c);
    return out;
}

/// The optimal weighted value at x0 by value iteration from 0. Every step but stop fails with probability
/// `failure` and stop ends the run, so after k sweeps no policy is still running with probability above
/// (1 - failure)^k: that many sweeps bring the value within 1e-11 of the optimum (rewards lie in [0, 1]).
double valueIteration(const Product& p, const planner::Objectives& o, const std::vector<double>& w, double failure) {
    const auto& m = p.model;
    std::vector<double> reward(p.numClasses, 0.0);
    for (std::size_t i = 0; i < o.size(); ++i)
        for (std::uint32_t c = 0; c < p.numClasses; ++c)
            if ((o.classes[i] >> c) & 1u) reward[c] += w[i];
    std::vector<double> v(m.numStates(), 0.0), next(m.numStates());
    for (StateId s = 0; s < m.numStates(); ++s)
        if (p.isGoal(s)) v[s] = reward[p.goalClass[s]];
    const auto sweeps = static_cast<int>(std::ceil(std::log(1e-11) / std::log(1 - failure)));
    for (int k = 0; k < sweeps; ++k) {
        for (StateId s = 0; s < m.numStates(); ++s) {
            if (p.isGoal(s)) {
                next[s] = v[s];
                continue;
            }
            double best = 0;
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                double q = 0;
                for (std::size_t e = 0; e < m.successors(r).size(); ++e)
                    q += m.probabilities(r)[e] * v[m.successors(r)[e]];
                best = std::max(best, q);
            }
            next[s] = best;
        }
        v.swap(next);
    }
    return v[m.initial()];
}

void checkAgainstIndependentSolves(const PlannedGarden& g) {
    INFO(g.scenario.name);
    REQUIRE_FALSE(g.solver.acyclic());
    for (const std::vector<double>& w : {std::vector<double>{0.25, 0.25, 0.25, 0.25},
                                         {0.4, 0.3, 0.2, 0.1},
                                         {0.1, 0.1, 0.7, 0.1},
                                         {0.1, 0.6, 0.1, 0.2},
                                         {1, 0, 0, 0}}) {
        const planner::WeightedResult r = g.solver.solve(w);
        CAPTURE(w[0], w[1], w[2], w[3]);
        CHECK_FALSE(r.exact);
        CHECK(r.upper - r.lower <= 1e-12);
        const std::vector<double> chain = chainOutcomes(g.product, r.policy);
        for (std::size_t c = 0; c < chain.size(); ++c) CHECK(r.outcomes[c] == Approx(chain[c]).margin(1e-9));
        const double optimum = valueIteration(g.product, g.objectives, w, g.scenario.failure);
        CHECK(r.scalarValue == Approx(optimum).margin(1e-9));
        CHECK(r.lower <= optimum + 1e-9);
        CHECK(r.upper >= optimum - 1e-9);
    }
}

}  // namespace

TEST_CASE("a small charging garden: interval iteration against a linear solve and value iteration", "[cyclic]") {
    const PlannedGarden g(repositoryScenario("tests/data/scenarios/small-charger.yaml"));
    checkAgainstIndependentSolves(g);
    // The front and the mixtures work on it: every vertex's outcomes are its policy's, and the mixture for the
    // vertices' mean reaches it.
    const planner::Front front = planner::computeFront(g.solver, {});
    REQUIRE(front.vertices.size() >= 2);
    std::vector<double> mean(g.objectives.size(), 0.0);
    for (const planner::FrontVertex& v : front.vertices) {
        const std::vector<double> chain = chainOutcomes(g.product, v.policy);
        for (std::size_t c = 0; c < chain.size(); ++c) CHECK(v.outcomes[c] == Approx(chain[c]).margin(1e-9));
        for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += v.value[i] / double(front.vertices.size());
    }
    const planner::Mixture mixture = planner::mixtureFor(front, mean);
    for (std::size_t i = 0; i < mean.size(); ++i) CHECK(mixture.value[i] >= mean[i] - 1e-9);
}

// One test per scenario, so that ctest runs them side by side.
TEST_CASE("garden-charger: interval iteration against a linear solve and value iteration", "[cyclic]") {
    checkAgainstIndependentSolves(PlannedGarden(repositoryScenario("scenarios/garden-charger.yaml")));
}

TEST_CASE("garden-world: interval iteration against a linear solve and value iteration", "[cyclic]") {
    checkAgainstIndependentSolves(PlannedGarden(repositoryScenario("scenarios/garden-world.yaml")));
}

TEST_CASE("chargers without failures violate Assumption 1: the error names states and bee.failure", "[cyclic]") {
    sim::Scenario sc = repositoryScenario("tests/data/scenarios/small-charger.yaml");
    CHECK(sim::GardenMdp::assumptionHint(sc).empty());  // failure 0.1
    sc.failure = 0;
    const std::string hint = sim::GardenMdp::assumptionHint(sc);
    CHECK_THAT(hint, Catch::Contains("bee.failure") && Catch::Contains(sc.sourceFile));
    const sim::GardenMdp garden(sc);
    const planner::Pdfa pdfa = planner::loadPreferences(sc.preferences);
    planner::PlanRequest request;
    request.weights = {{0.25, 0.25, 0.25, 0.25}};
    request.solverOptions.assumptionHint = hint;
    // The bee can charge at (0, 0) forever (T, then C): the named states are product states (s, q) of one end
    // component, and the message ends with the hint.
    CHECK_THROWS_AS(planner::makePlan(garden.mdp(), pdfa, request), base::ModelError);
    CHECK_THROWS_WITH(planner::makePlan(garden.mdp(), pdfa, request),
                      Catch::Contains("Assumption 1 violated") && Catch::Contains("(bee(") &&
                          Catch::Contains("an end component") && Catch::EndsWith(hint));
    sim::Scenario paper = repositoryScenario("scenarios/garden.yaml");
    CHECK(sim::GardenMdp::assumptionHint(paper).empty());  // no chargers
}
