// The exact front, random weights and mixtures against brute-force enumeration of deterministic policies.
#include <catch2/catch.hpp>

#include "front_reference.h"
#include "poplar/base/errors.h"
#include "poplar/solve/pareto.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;

TEST_CASE("exact front equals the brute-force Pareto vertices on random models", "[front]") {
    const bool cyclic = GENERATE(false, true);
    int nontrivial = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        base::CounterRng rng(seed, cyclic ? 1 : 0);
        const std::size_t classes = 3 + rng.below(2);
        Product p = test::randomProduct(4 + rng.below(3), classes, cyclic, rng);
        Objectives o = test::makeObjectives(test::randomOrder(classes, rng));
        INFO("seed " << seed << (cyclic ? " cyclic" : " acyclic"));

        std::vector<std::vector<double>> brute;
        for (const auto& d : test::bruteForceOutcomes(p)) brute.push_back(o.valueOf(d));
        brute = test::distinct(brute);

        WeightedSolver solver(p, o);
        FrontOptions opt;
        opt.epsilon = 1e-12;
        Front front = computeFront(solver, opt);
        CHECK(front.gap <= 1e-9);

        nontrivial += test::checkFrontVertices(front, brute) > 2;
        for (const auto& v : front.vertices) {
            // The vertex's weight finds it again, and its policy evaluates to it.
            CHECK(test::near(solver.solve(v.weights).value, v.value, 1e-9));
            CHECK(test::near(evaluatePolicy(p, o, v.policy).value, v.value, 1e-9));
        }
        // Constant objectives really are constant over all deterministic policies.
        for (std::size_t k = 0; k < front.constantObjectives.size(); ++k)
            for (const auto& b : brute) CHECK(b[front.constantObjectives[k]] == Approx(front.constantValues[k]));

        // Random-weight policies are never dominated by any deterministic policy.
        for (const auto& r : solveRandomWeights(solver, 20, seed))
            for (const auto& b : brute) CHECK_FALSE(dominates(b, r.value, 1e-9));

        // Mixtures hit their targets: midpoints of vertex pairs and the vertices themselves.
        for (std::size_t a = 0; a < front.vertices.size(); ++a) {
            const auto& va = front.vertices[a].value;
            const auto& vb = front.vertices[(a + 1) % front.vertices.size()].value;
            std::vector<double> target(va.size());
            for (std::size_t i = 0; i < va.size(); ++i) target[i] = 0.5 * (va[i] + vb[i]);
            for (const auto& t : {va, target}) {
                Mixture mix = mixtureFor(front, t);
                CHECK(mix.vertex.size() <= front.freeObjectives.size() + 1);
                for (std::size_t i = 0; i < t.size(); ++i) CHECK(mix.value[i] >= t[i] - 1e-9);
                Policy sp = stochasticPolicyFor(p, front, mix);
                CHECK(test::near(evaluatePolicy(p, o, sp).value, mix.value, 1e-9));
            }
            CHECK(test::near(mixtureFor(front, va).value, va, 1e-9));
        }
    }
    CHECK(nontrivial >= 10);  // the instances exercise real fronts
}

TEST_CASE("exact fronts on 2 threads: the brute-force vertices, bit-identical to 1 thread", "[front]") {
    SolverOptions two;
    two.threads = 2;
    FrontOptions exact;
    exact.epsilon = 1e-12;
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
        base::CounterRng rng(seed, 2);
        const std::size_t classes = 3 + rng.below(2);
        Product p = test::randomProduct(4 + rng.below(3), classes, false, rng);
        Objectives o = test::makeObjectives(test::randomOrder(classes, rng));
        INFO("seed " << seed);
        std::vector<std::vector<double>> brute;
        for (const auto& d : test::bruteForceOutcomes(p)) brute.push_back(o.valueOf(d));
        const Front front = computeFront(WeightedSolver(p, o, two), exact);
        test::checkFrontVertices(front, test::distinct(brute));
        test::checkSameFront(front, computeFront(WeightedSolver(p, o), exact), p.model.numStates(),
                             [&](StateId x) { return p.isGoal(x); });
    }
}

TEST_CASE("a target above the front is refused", "[front]") {
    base::CounterRng rng(7, 0);
    Product p = test::randomProduct(5, 3, false, rng);
    Objectives o = test::makeObjectives({0, 0, 0});
    WeightedSolver solver(p, o);
    Front front = computeFront(solver);
    std::vector<double> t(3, 1.0);
    CHECK_THROWS_AS(mixtureFor(front, t), base::InputError);
}

TEST_CASE("dominance and random weights", "[front]") {
    CHECK(dominates({0.5, 1.0}, {0.5, 0.5}));
    CHECK_FALSE(dominates({0.5, 0.5}, {0.5, 0.5}));
    CHECK_FALSE(dominates({1.0, 0.0}, {0.0, 1.0}));
    auto pairs = dominatedPairs({{0.5, 1, 0.5, 1}, {0.5, 0.5, 1, 1}, {0.5, 0.5, 0.5, 1}});
    CHECK(pairs == std::vector<std::pair<std::size_t, std::size_t>>{{0, 2}, {1, 2}});
    auto w = randomWeights(1000, 4, 42);
    std::vector<double> mean(4, 0.0);
    for (const auto& v : w) {
        double s = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            s += v[i];
            mean[i] += v[i] / 1000;
            CHECK(v[i] >= 0);
        }
        CHECK(s == Approx(1.0));
    }
    for (double m : mean) CHECK(m == Approx(0.25).margin(0.02));  // uniform on the simplex: mean 1/4
    CHECK(randomWeights(3, 4, 42) == std::vector<std::vector<double>>(w.begin(), w.begin() + 3));
}
