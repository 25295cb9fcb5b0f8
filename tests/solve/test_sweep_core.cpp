// The acyclic sweep's dominance reduction, its vector-unit variants, the objective ranges and the
// value-only results of solveEach: each against the plain sweep or brute-force enumeration.
#include <catch2/catch.hpp>

#include "poplar/solve/pareto.h"
#include "poplar/solve/solver.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;
namespace test = poplar::test;

namespace {

std::size_t decisionStates(const Product& p) {
    std::size_t n = 0;
    for (StateId s = 0; s < p.model.numStates(); ++s) n += !p.isGoal(s);
    return n;
}

SolverOptions unreduced() {
    SolverOptions o;
    o.dominanceReduction = false;
    return o;
}

bool samePolicy(const Product& p, const Policy& a, const Policy& b) {
    for (StateId s = 0; s < p.model.numStates(); ++s)
        if (!p.isGoal(s) && a.chosenRow(s) != b.chosenRow(s)) return false;
    return true;
}

}  // namespace

TEST_CASE("dominance reduction, hand-solved: a dominating row fixes its state", "[core]") {
    // Chain c0 > c1 > c2. s1 --a--> g0 gives (1, 1, 1), s1 --b--> g1 gives (0, 1, 1): a dominates, s1 is fixed.
    // s0 --a--> s1 gives (1, 1, 1), s0 --b--> g2 gives (0, 0, 1): a dominates again, so x0 itself is fixed.
    Product p =
        test::makeProduct({{{"a", {{1, 1.0}}}, {"b", {{4, 1.0}}}}, {{"a", {{2, 1.0}}}, {"b", {{3, 1.0}}}}, {}, {}, {}},
                          {-1, -1, 0, 1, 2}, 3);
    Objectives o = test::makeObjectives({0b000, 0b001, 0b011});
    WeightedSolver solver(p, o);
    CHECK(solver.sweepSize().states == 0);
    const WeightedResult r = solver.solve({0.2, 0.3, 0.5});
    CHECK(r.outcomes == std::vector<double>{1, 0, 0});
    CHECK(r.policy.chosenRow(0) == p.model.rowBegin(0));
    CHECK(r.policy.chosenRow(1) == p.model.rowBegin(1));
    // A negative weight is outside the reduction's guarantee: the whole product is swept. With w = (-1, 0.1, 0)
    // the classes are worth -0.9, 0.1 and 0: s1 takes b (class 1, 0.1), and then s0 takes a (0.1 > 0).
    const WeightedResult neg = solver.solve({-1, 0.1, 0});
    CHECK(neg.outcomes == std::vector<double>{0, 1, 0});
    CHECK(neg.policy.chosenRow(0) == p.model.rowBegin(0));
    CHECK(neg.policy.chosenRow(1) == p.model.rowBegin(1) + 1);
}

TEST_CASE("dominance reduction, hand-solved: incomparable outcomes stay in the core", "[core]") {
    // c0 and c1 incomparable: s0 --a--> g0 gives (1, 0), s0 --b--> g1 gives (0, 1); neither dominates.
    Product p = test::makeProduct({{{"a", {{1, 1.0}}}, {"b", {{2, 1.0}}}}, {}, {}}, {-1, 0, 1}, 2);
    Objectives o = test::makeObjectives({0, 0});
    WeightedSolver solver(p, o);
    const SweepSize size = solver.sweepSize();
    CHECK(size.states == 1);
    CHECK(size.rows == 2);
    CHECK(size.entries == 0);  // both rows end in fixed (goal) states: constant masses only
    CHECK(solver.solve({0.4, 0.6}).outcomes == std::vector<double>{0, 1});
    CHECK(solver.solve({0.6, 0.4}).outcomes == std::vector<double>{1, 0});
}

TEST_CASE("dominance reduction changes no optimal value on random models", "[core]") {
    int reducedInstances = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        base::CounterRng rng(seed, 21);
        const std::size_t classes = 3 + rng.below(2);
        Product p = test::randomProduct(6 + rng.below(8), classes, false, rng);
        Objectives o = test::makeObjectives(test::randomOrder(classes, rng));
        INFO("seed " << seed);
        WeightedSolver reduced(p, o), full(p, o, unreduced());
        CHECK(full.sweepSize().states == decisionStates(p));
        reducedInstances += reduced.sweepSize().states < decisionStates(p);

        std::vector<std::vector<double>> weights = randomWeights(12, classes, seed);
        for (std::size_t i = 0; i < classes; ++i) {  // corners (the tie pass) and one negative weight
            weights.emplace_back(classes, 0.0);
            weights.back()[i] = 1.0;
        }
        weights.push_back(std::vector<double>(classes, 0.3));
        weights.back()[0] = -0.5;
        for (const auto& w : weights) {
            const WeightedResult a = reduced.solve(w), b = full.solve(w);
            CHECK(a.scalarValue == Approx(b.scalarValue).margin(1e-12));
            const Evaluation e = evaluatePolicy(p, o, a.policy);
            for (std::size_t i = 0; i < classes; ++i) CHECK(e.value[i] == Approx(a.value[i]).margin(1e-12));
        }

        // The fronts agree vertex for vertex.
        FrontOptions exact;
        exact.epsilon = 1e-12;
        const Front fa = computeFront(reduced, exact), fb = computeFront(full, exact);
        REQUIRE(fa.vertices.size() == fb.vertices.size());
        for (const auto& va : fa.vertices) {
            bool match = false;
            for (const auto& vb : fb.vertices) {
                double diff = 0;
                for (std::size_t i = 0; i < classes; ++i) diff = std::max(diff, std::abs(va.value[i] - vb.value[i]));
                match |= diff <= 1e-9;
            }
            CHECK(match);
        }
    }
    CHECK(reducedInstances >= 20);  // the instances exercise the reduction
}

TEST_CASE("every vector unit gives bit-identical results", "[core]") {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        base::CounterRng rng(seed, 22);
        Product p = test::randomProduct(40, 4, false, rng);
        Objectives o = test::makeObjectives(test::randomOrder(4, rng));
        std::vector<std::vector<double>> weights = randomWeights(13, 4, seed);  // lanes of 8, 4 and 1
        weights.push_back({0, 1, 0, 0});                                        // with the tie pass
        for (const bool reduce : {true, false}) {
            std::vector<std::vector<WeightedResult>> results;
            for (const SimdLevel level :
                 {SimdLevel::kBaseline, SimdLevel::kAvx2, SimdLevel::kAvx512, SimdLevel::kBest}) {
                SolverOptions opt;
                opt.simd = level;
                opt.dominanceReduction = reduce;
                results.push_back(WeightedSolver(p, o, opt).solveMany(weights));
            }
            for (std::size_t v = 1; v < results.size(); ++v)
                for (std::size_t k = 0; k < weights.size(); ++k) {
                    CHECK(results[v][k].scalarValue == results[0][k].scalarValue);
                    CHECK(results[v][k].outcomes == results[0][k].outcomes);
                    CHECK(samePolicy(p, results[v][k].policy, results[0][k].policy));
                }
        }
    }
}

TEST_CASE("objective ranges equal the brute-force extremes", "[core]") {
    for (const bool cyclic : {false, true})
        for (std::uint64_t seed = 0; seed < 30; ++seed) {
            base::CounterRng rng(seed, cyclic ? 24 : 23);
            Product p = test::randomProduct(5, 3, cyclic, rng);
            Objectives o = test::makeObjectives(test::randomOrder(3, rng));
            INFO("seed " << seed << (cyclic ? " cyclic" : " acyclic"));
            const std::vector<ObjectiveRange> ranges = WeightedSolver(p, o).objectiveRanges();
            for (std::size_t i = 0; i < o.size(); ++i) {
                double lo = 1, hi = 0;
                for (const auto& d : test::bruteForceOutcomes(p)) {
                    const double v = o.valueOf(d)[i];
                    lo = std::min(lo, v), hi = std::max(hi, v);
                }
                CHECK(ranges[i].min == Approx(lo).margin(1e-9));
                CHECK(ranges[i].max == Approx(hi).margin(1e-9));
            }
        }
}

TEST_CASE("solveEach visits in order and completes only the results asked for", "[core]") {
    base::CounterRng rng(5, 25);
    Product p = test::randomProduct(30, 4, false, rng);
    Objectives o = test::makeObjectives(test::randomOrder(4, rng));
    const std::vector<std::vector<double>> weights = randomWeights(19, 4, 5);
    SolverOptions two;
    two.threads = 2;
    WeightedSolver solver(p, o, two);
    const auto all = solver.solveMany(weights);
    std::vector<std::size_t> events;  // 2k: decide(k), 2k + 1: take(k)
    std::vector<WeightedResult> some(weights.size());
    solver.solveEach(
        weights,
        [&](std::size_t k, double scalar) {
            events.push_back(2 * k);
            CHECK(scalar == Approx(all[k].scalarValue).margin(1e-12));
            return k % 3 == 0;
        },
        [&](std::size_t k, WeightedResult&& r) {
            events.push_back(2 * k + 1);
            some[k] = std::move(r);
        });
    // Results are taken in index order, each decided after the one before was taken (the wanted ones may also be
    // decided earlier, while a wave of results is completed).
    std::vector<std::size_t> takes;
    std::size_t lastTake = 0;
    for (std::size_t e = 0; e < events.size(); ++e) {
        if (events[e] % 2 == 0) continue;
        const std::size_t k = events[e] / 2;
        takes.push_back(k);
        bool decided = false;
        for (std::size_t f = lastTake; f < e; ++f) decided |= events[f] == 2 * k;
        CHECK(decided);
        lastTake = e;
    }
    REQUIRE(takes.size() == weights.size());
    for (std::size_t k = 0; k < takes.size(); ++k) CHECK(takes[k] == k);
    for (std::size_t k = 0; k < weights.size(); ++k) {
        CHECK(some[k].weights == weights[k]);
        CHECK(some[k].scalarValue == Approx(all[k].scalarValue).margin(1e-12));
        if (k % 3 == 0) {
            CHECK(some[k].value == all[k].value);
            CHECK(some[k].outcomes == all[k].outcomes);
            CHECK(samePolicy(p, some[k].policy, all[k].policy));
        } else {
            CHECK(some[k].value.empty());
            CHECK(some[k].policy.numStates() == 0);
        }
    }
}
