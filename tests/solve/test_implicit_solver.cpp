// The solver on an implicit product (ProductSpace) against the solver on the stored product of the same MDP and
// PDFA, on random models: the same core, values, outcomes, objective ranges and fronts within rounding, policies
// that the stored product's evaluator confirms, and bit-identical results for any number of threads.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "../product/random_models.h"
#include "front_reference.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/orders.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/solver.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;

namespace {

/// The random model with both products and their solvers.
struct Both {
    LabeledMdp mdp;
    Pdfa pdfa;
    StoredMdpRows rows{mdp};
    Product stored = buildProduct(mdp, pdfa);
    ProductSpace space;
    Objectives objectives = makeObjectives(pdfa);
    WeightedSolver storedSolver, implicitSolver;

    Both(LabeledMdp m, Pdfa p, const SolverOptions& options, std::size_t threads = 1)
        : mdp(std::move(m)),
          pdfa(std::move(p)),
          space(rows, pdfa, withThreads(ProductOptions{}, threads)),
          storedSolver(stored, objectives, options),
          implicitSolver(space, objectives, withThreads(options, threads)) {}

    template <class Options>
    static Options withThreads(Options o, std::size_t threads) {
        o.threads = threads;
        return o;
    }

    /// The implicit policy as a policy of the stored product (the same MDP row at the same (s, q)).
    Policy onStored(const Policy& implicit) const {
        std::map<std::pair<StateId, std::uint32_t>, StateId> index;
        for (StateId x = 0; x < space.numStates(); ++x) index[{space.mdpState(x), space.pdfaState(x)}] = x;
        std::vector<RowId> choice(stored.model.numStates(), 0);
        for (StateId y = 0; y < stored.model.numStates(); ++y) {
            if (stored.isGoal(y)) continue;
            const StateId x = index.at({stored.mdpState[y], stored.pdfaState[y]});
            choice[y] = stored.model.rowBegin(y) + (implicit.chosenRow(x) - space.groupStart()[x]);
        }
        return Policy::deterministic(stored.model, std::move(choice));
    }
};

std::vector<std::vector<double>> testWeights(std::size_t n, std::uint64_t seed) {
    std::vector<std::vector<double>> w = randomWeights(10, n, seed);
    for (std::size_t i = 0; i < n; ++i) {  // corners: the lexicographic tie pass
        w.emplace_back(n, 0.0);
        w.back()[i] = 1.0;
    }
    return w;
}

void checkClose(const std::vector<double>& a, const std::vector<double>& b, double tol) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == Approx(b[i]).margin(tol));
}

}  // namespace

TEST_CASE("implicit solver: the stored product's core, values and policies on random models", "[implicit]") {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        base::CounterRng rng(seed, 31);
        Both b(test::randomLayeredMdp(3 + rng.below(5), 2 + rng.below(8), rng), test::randomPdfa(rng), {});
        INFO("seed " << seed);
        const SweepSize si = b.implicitSolver.sweepSize(), ss = b.storedSolver.sweepSize();
        CHECK(si.states == ss.states);
        CHECK(si.rows == ss.rows);
        CHECK(si.entries == ss.entries);
        const std::size_t n = b.objectives.size();
        for (const auto& w : testWeights(n, seed)) {
            const WeightedResult ri = b.implicitSolver.solve(w), rs = b.storedSolver.solve(w);
            CHECK(ri.scalarValue == Approx(rs.scalarValue).margin(1e-12));
            checkClose(ri.outcomes, rs.outcomes, 1e-12);
            checkClose(ri.value, rs.value, 1e-12);
            const Evaluation e = evaluatePolicy(b.stored, b.objectives, b.onStored(ri.policy));
            checkClose(e.outcomes, ri.outcomes, 1e-12);
        }
        const auto ranges = b.implicitSolver.objectiveRanges(), expected = b.storedSolver.objectiveRanges();
        for (std::size_t i = 0; i < n; ++i) {
            CHECK(ranges[i].min == Approx(expected[i].min).margin(1e-12));
            CHECK(ranges[i].max == Approx(expected[i].max).margin(1e-12));
        }
    }
}

TEST_CASE("implicit solver: unreduced and with a negative weight", "[implicit]") {
    SolverOptions unreduced;
    unreduced.dominanceReduction = false;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        base::CounterRng rng(seed, 32);
        for (const SolverOptions& options : {SolverOptions{}, unreduced}) {
            Both b(test::randomLayeredMdp(4, 6, rng), test::randomPdfa(rng), options);
            INFO("seed " << seed << " reduction " << options.dominanceReduction);
            std::vector<double> w(b.objectives.size(), 0.4);
            w[0] = -0.7;
            for (const auto& weights : {w, std::vector<double>(b.objectives.size(), 0.25)}) {
                const WeightedResult ri = b.implicitSolver.solve(weights), rs = b.storedSolver.solve(weights);
                CHECK(ri.scalarValue == Approx(rs.scalarValue).margin(1e-12));
                checkClose(ri.outcomes, rs.outcomes, 1e-12);
            }
        }
    }
}

TEST_CASE("implicit solver: the stored product's exact fronts", "[implicit]") {
    for (std::uint64_t seed = 0; seed < 15; ++seed) {
        base::CounterRng rng(seed, 33);
        Both b(test::randomLayeredMdp(5, 6, rng), test::randomPdfa(rng), {});
        INFO("seed " << seed);
        FrontOptions exact;
        exact.epsilon = 1e-9;
        const Front fi = computeFront(b.implicitSolver, exact), fs = computeFront(b.storedSolver, exact);
        REQUIRE(fi.vertices.size() == fs.vertices.size());
        for (std::size_t k = 0; k < fi.vertices.size(); ++k)
            checkClose(fi.vertices[k].value, fs.vertices[k].value, 1e-9);
    }
}

TEST_CASE("implicit solver: fronts are the brute-force Pareto vertices on small models", "[implicit]") {
    int checked = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        base::CounterRng rng(seed, 35);
        Both b(test::randomLayeredMdp(3, 3, rng), test::randomPdfa(rng), {});
        double policies = 1;  // deterministic policies of the stored product
        for (StateId x = 0; x < b.stored.model.numStates(); ++x)
            if (!b.stored.isGoal(x)) policies *= b.stored.model.numChoices(x);
        if (policies > 20000) continue;
        INFO("seed " << seed);
        std::vector<std::vector<double>> brute;
        for (const auto& d : test::bruteForceOutcomes(b.stored)) brute.push_back(b.objectives.valueOf(d));
        FrontOptions exact;
        exact.epsilon = 1e-12;
        test::checkFrontVertices(computeFront(b.implicitSolver, exact), test::distinct(brute));
        ++checked;
    }
    CHECK(checked >= 10);
}

TEST_CASE("implicit solver: bit-identical for 1 and 2 threads (solves, fronts, ranges)", "[implicit]") {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
        base::CounterRng rng(seed, 34), again(seed, 34);
        Both one(test::randomLayeredMdp(10, 60, rng), test::randomPdfa(rng), {}, 1);
        Both two(test::randomLayeredMdp(10, 60, again), test::randomPdfa(again), {}, 2);
        const auto weights = testWeights(one.objectives.size(), seed);
        const auto a = one.implicitSolver.solveMany(weights), b = two.implicitSolver.solveMany(weights);
        for (std::size_t k = 0; k < weights.size(); ++k) {
            CHECK(a[k].outcomes == b[k].outcomes);
            CHECK(a[k].value == b[k].value);
            for (StateId x = 0; x < one.space.numStates(); ++x)
                if (!one.space.isGoal(x)) CHECK(a[k].policy.chosenRow(x) == b[k].policy.chosenRow(x));
        }
        FrontOptions exact;
        exact.epsilon = 1e-9;
        test::checkSameFront(computeFront(one.implicitSolver, exact), computeFront(two.implicitSolver, exact),
                             one.space.numStates(), [&](StateId x) { return one.space.isGoal(x); });
        const auto ra = one.implicitSolver.objectiveRanges(), rb = two.implicitSolver.objectiveRanges();
        for (std::size_t i = 0; i < ra.size(); ++i) CHECK((ra[i].min == rb[i].min && ra[i].max == rb[i].max));
    }
}
