// The exact front under each stochastic order against brute-force enumeration of deterministic policies: every
// vertex is nondominated by the order's definition, and the vertices are those of the brute-force points' hull.
#include <catch2/catch.hpp>
#include <vector>

#include "../automata/class_orders.h"
#include "../product/order_definitions.h"
#include "front_reference.h"
#include "poplar/product/orders.h"
#include "poplar/solve/pareto.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;

TEST_CASE("under every order the front's vertices are nondominated and span the brute-force hull", "[orders]") {
    const StochasticOrder order = GENERATE(StochasticOrder::weak, StochasticOrder::weakStar, StochasticOrder::strong);
    const bool cyclic = GENERATE(false, true);
    int nontrivial = 0, dominated = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        base::CounterRng rng(seed, cyclic ? 11 : 10);
        const std::size_t classes = 3 + rng.below(2);
        const Product p = test::randomProduct(4 + rng.below(3), classes, cyclic, rng);
        const std::vector<ClassMask> better = test::randomOrder(classes, rng);
        const Pdfa pdfa = test::pdfaOfOrder(better);
        const Objectives o = makeObjectives(pdfa, order);
        INFO(toString(order) << " seed " << seed << (cyclic ? " cyclic" : " acyclic"));

        const std::vector<std::vector<double>> outcomes = test::bruteForceOutcomes(p);
        std::vector<std::vector<double>> values;
        for (const auto& d : outcomes) values.push_back(o.valueOf(d));
        values = test::distinct(values);

        const WeightedSolver solver(p, o);
        FrontOptions opt;
        opt.epsilon = 1e-12;
        const Front front = computeFront(solver, opt);
        CHECK(front.gap <= 1e-9);
        nontrivial += test::checkFrontVertices(front, values) > 2;
        // No deterministic policy beats a vertex under the order's definition.
        for (const auto& v : front.vertices)
            for (const auto& d : outcomes) CHECK_FALSE(test::definedDominance(order, better, d, v.outcomes).strictly);
        // A mixture of vertices dominates a deterministic policy exactly when a convex combination of the
        // brute-force points beats it (clear cases: gain above 1e-6 or below 1e-8).
        for (std::size_t k = 0; k < values.size(); ++k) {
            const double gain = test::coverGain(values, k, front.freeObjectives, false).value();
            if (gain > 1e-6) CHECK(dominatingMixture(front, values[k], 1e-7).has_value());
            if (gain < 1e-8) CHECK_FALSE(dominatingMixture(front, values[k], 1e-7).has_value());
            dominated += gain > 1e-6;
        }
    }
    CHECK(nontrivial >= 10);
    CHECK(dominated >= 20);
}
