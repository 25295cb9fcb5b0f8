// Hand-solved small models for the weighted solver, policy evaluation and Assumption 1 checks.
#include <catch2/catch.hpp>

#include "poplar/base/errors.h"
#include "poplar/model/structure.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/solver.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;
using poplar::test::makeObjectives;
using poplar::test::makeProduct;
namespace test = poplar::test;

namespace {
// Three classes, preference c0 > c1 > c2 (a chain): Z0 = {c0}, Z1 = {c0, c1}, Z2 = all.
std::vector<ClassMask> chain3() { return {0b000, 0b001, 0b011}; }
}  // namespace

TEST_CASE("acyclic hand-solved model: values, outcomes and policy", "[solver]") {
    // s0 --a--> s1 (1.0); s0 --b--> g0 0.3, g2 0.7. s1 --a--> g0 0.5, g1 0.5; s1 --b--> g1 1.0.
    // Goals: s2 = g0 (class 0), s3 = g1 (class 1), s4 = g2 (class 2).
    Product p = makeProduct({{{"a", {{1, 1.0}}}, {"b", {{2, 0.3}, {4, 0.7}}}},
                             {{"a", {{2, 0.5}, {3, 0.5}}}, {"b", {{3, 1.0}}}},
                             {},
                             {},
                             {}},
                            {-1, -1, 0, 1, 2}, 3);
    Objectives o = makeObjectives(chain3());
    WeightedSolver solver(p, o);
    REQUIRE(solver.acyclic());

    // w = (1, 0, 0): maximise P(c0). s1: a gives 0.5, b gives 0; s0: a gives 0.5, b gives 0.3 -> a, a.
    WeightedResult r = solver.solve({1, 0, 0});
    CHECK(r.exact);
    CHECK(r.outcomes[0] == Approx(0.5).margin(1e-15));
    CHECK(r.outcomes[1] == Approx(0.5).margin(1e-15));
    CHECK(r.value == std::vector<double>{0.5, 1.0, 1.0});
    CHECK(r.policy.chosenRow(0) == p.model.rowBegin(0));
    CHECK(r.policy.chosenRow(1) == p.model.rowBegin(1));

    // w = (0.1, 0.9, 0): values: s1 a: 0.5*1.0 + 0.5*0.9 = 0.95, b: 0.9 -> a; s0 a: 0.95, b: 0.3 -> a.
    r = solver.solve({0.1, 0.9, 0});
    CHECK(r.scalarValue == Approx(0.95).margin(1e-15));

    // Evaluating a given policy reproduces it: take b at s0 -> outcomes (0.3, 0, 0.7).
    Policy pb = Policy::deterministic(p.model, {p.model.rowBegin(0) + 1, p.model.rowBegin(1), 0, 0, 0});
    Evaluation e = evaluatePolicy(p, o, pb);
    CHECK(e.outcomes[0] == Approx(0.3));
    CHECK(e.outcomes[2] == Approx(0.7));
    CHECK(e.value[1] == Approx(0.3));
    CHECK(e.value[2] == Approx(1.0));
}

TEST_CASE("zero-weight corner does not give a weakly dominated policy", "[solver]") {
    // s0 --a--> c0 0.5, c2 0.5 (value (0.5, 0.5, 1)); s0 --b--> c0 0.5, c1 0.5 (value (0.5, 1, 1)).
    // With w = (1, 0, 0) both tie on objective 0; the lowest action (a) would be weakly dominated by b.
    Product p = makeProduct({{{"a", {{1, 0.5}, {3, 0.5}}}, {"b", {{1, 0.5}, {2, 0.5}}}}, {}, {}, {}}, {-1, 0, 1, 2}, 3);
    Objectives o = makeObjectives(chain3());
    SolverOptions plain;
    plain.lexicographicTies = false;
    plain.dominanceReduction = false;  // b dominates a, so the reduction alone would pick b
    WeightedSolver naive(p, o, plain);
    WeightedResult bad = naive.solve({1, 0, 0});
    CHECK(bad.value == std::vector<double>{0.5, 0.5, 1.0});  // the trap: lowest index wins the tie

    WeightedSolver solver(p, o);
    WeightedResult good = solver.solve({1, 0, 0});
    CHECK(good.value == std::vector<double>{0.5, 1.0, 1.0});
    CHECK(dominates(good.value, bad.value));
    CHECK(solver.structurallyConstant() == std::vector<bool>{false, false, true});
}

TEST_CASE("cyclic hand-solved model: interval iteration brackets the exact value", "[solver]") {
    // s0 --a--> s0 0.5, g0 0.5 ; s0 --b--> s1 1.0 ; s1 --a--> s0 0.4, g1 0.6 ; s1 --b--> g0 0.2, g1 0.8.
    // Maximise P(c0) (w = (1, 0)): s0 a alone reaches g0 w.p. 1 (geometric), so V(s0) = 1.
    // w = (0, 1) with classes c0 ~ c1 incomparable (no order): maximise P(c1): at s1 b gives 0.8;
    // s1 a: 0.6 + 0.4 V(s0), s0 b: V(s1). With s0 b, s1 a: V1 = 0.6 + 0.4 V1 -> V1 = 1. So V = 1 via b, a.
    Product p = makeProduct({{{"a", {{0, 0.5}, {2, 0.5}}}, {"b", {{1, 1.0}}}},
                             {{"a", {{0, 0.4}, {3, 0.6}}}, {"b", {{2, 0.2}, {3, 0.8}}}},
                             {},
                             {}},
                            {-1, -1, 0, 1}, 2);
    Objectives o = makeObjectives({0, 0});
    // b at s0 and a at s1 loops s0 -> s1 -> s0 with probability 0.4 per round: proper. All policies are proper.
    WeightedSolver solver(p, o);
    REQUIRE_FALSE(solver.acyclic());
    WeightedResult r = solver.solve({1, 0});
    CHECK_FALSE(r.exact);
    CHECK(r.value[0] == Approx(1.0).margin(1e-9));
    CHECK(r.gap <= 1e-12);
    r = solver.solve({0, 1});
    CHECK(r.value[1] == Approx(1.0).margin(1e-9));
    // Mixed weights: w = (0.5, 0.5): any proper policy gives 0.5; every action ties.
    r = solver.solve({0.5, 0.5});
    CHECK(r.scalarValue == Approx(0.5).margin(1e-9));
    CHECK(r.lower <= 0.5 + 1e-12);
    CHECK(r.upper >= 0.5 - 1e-12);
}

TEST_CASE("an end component that avoids the goal violates Assumption 1", "[solver]") {
    // s0 --loop--> s0 (1.0) is an end component; s0 --stop--> g.
    Product p = makeProduct({{{"loop", {{0, 1.0}}}, {"stop", {{1, 1.0}}}}, {}}, {-1, 0}, 1);
    Objectives o = makeObjectives({0});
    CHECK(improperStates(p.model) == std::vector<StateId>{0});
    CHECK_THROWS_AS(WeightedSolver(p, o), base::ModelError);
    try {
        WeightedSolver s(p, o);
    } catch (const base::ModelError& e) {
        CHECK_THAT(e.what(), Catch::Contains("Assumption 1") && Catch::Contains("0"));
    }
    // The improper policy is refused by the evaluator too.
    Policy loop = Policy::deterministic(p.model, {p.model.rowBegin(0), 0});
    CHECK_THROWS_AS(evaluatePolicy(p, o, loop), base::ModelError);
}

TEST_CASE("the Assumption 1 error names the states of one end component", "[solver]") {
    // s0 --a--> s1 or --stop--> g; s1 --a--> s2; s2 --a--> s1. Every state can avoid g forever, but only {s1, s2}
    // is an end component: s0 cannot come back once it left.
    Product p = makeProduct({{{"a", {{1, 1.0}}}, {"stop", {{3, 1.0}}}}, {{"a", {{2, 1.0}}}}, {{"a", {{1, 1.0}}}}, {}},
                            {-1, -1, -1, 0}, 1);
    CHECK(improperStates(p.model) == std::vector<StateId>{0, 1, 2});
    CHECK(endComponent(p.model) == std::vector<StateId>{1, 2});
    SolverOptions named;
    named.stateName = [](StateId x) { return "x" + std::to_string(x); };
    named.assumptionHint = "try harder";
    CHECK_THROWS_WITH(WeightedSolver(p, makeObjectives({0}), named),
                      Catch::Contains("holds the product states x1; x2; 3 product states can avoid the goal") &&
                          Catch::EndsWith(". try harder"));
    // Without improper states there is no end component to name.
    Product fine = makeProduct({{{"stop", {{1, 1.0}}}}, {}}, {-1, 0}, 1);
    CHECK(endComponent(fine.model).empty());
}

TEST_CASE("topological order and occupation measure", "[solver]") {
    Product p = makeProduct({{{"a", {{1, 0.5}, {2, 0.5}}}}, {{"a", {{2, 1.0}}}}, {}}, {-1, -1, 0}, 1);
    auto order = topologicalOrder(p.model);
    REQUIRE(order);
    CHECK(*order == std::vector<StateId>{0, 1, 2});
    Policy pol = Policy::deterministic(p.model, {0, 1, 0});
    // Visits: s0 once, s1 half the time, the goal once.
    CHECK(occupationMeasure(p, pol) == std::vector<double>{1.0, 0.5, 1.0});
}

TEST_CASE("batched solves equal single solves exactly, for any thread count", "[solver]") {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        base::CounterRng rng(seed, 5);
        Product p = test::randomProduct(8, 4, seed % 4 == 3, rng);
        Objectives o = makeObjectives(test::randomOrder(4, rng));
        std::vector<std::vector<double>> weights = randomWeights(13, 4, seed);
        weights.push_back({1, 0, 0, 0});  // corner weights take the lexicographic tie pass
        weights.push_back({0, 0.5, 0.5, 0});
        SolverOptions two;
        two.threads = 2;
        WeightedSolver one(p, o), many(p, o, two);
        const auto batched = many.solveMany(weights);
        REQUIRE(batched.size() == weights.size());
        for (std::size_t k = 0; k < weights.size(); ++k) {
            const WeightedResult single = one.solve(weights[k]);
            CHECK(batched[k].value == single.value);
            CHECK(batched[k].outcomes == single.outcomes);
            for (StateId s = 0; s < p.model.numStates(); ++s)
                if (!p.isGoal(s)) CHECK(batched[k].policy.chosenRow(s) == single.policy.chosenRow(s));
        }
    }
}

TEST_CASE("interval iteration agrees with a direct linear solve of every policy", "[solver]") {
    // On random cyclic models, the optimum over all deterministic policies, each evaluated by a dense Eigen solve
    // of its linear equations, lies within interval iteration's bounds, and so does the extracted policy's value.
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
        base::CounterRng rng(seed, 11);
        Product p = test::randomProduct(5, 3, true, rng);
        Objectives o = makeObjectives({0, 0, 0});
        WeightedSolver solver(p, o);
        REQUIRE_FALSE(solver.acyclic());
        const auto all = test::bruteForceOutcomes(p);
        for (const auto& w : randomWeights(4, 3, seed)) {
            double best = -1.0;
            for (const auto& d : all) best = std::max(best, w[0] * d[0] + w[1] * d[1] + w[2] * d[2]);
            const WeightedResult r = solver.solve(w);
            CHECK(r.lower <= best + 1e-12);
            CHECK(r.upper >= best - 1e-12);
            CHECK(r.upper - r.lower <= 1e-12);
            CHECK(r.scalarValue == Approx(best).margin(1e-9));
        }
    }
}
