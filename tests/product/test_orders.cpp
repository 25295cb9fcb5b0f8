// The weak, weak-star and strong stochastic orders: their objective sets on hand-made posets and against
// brute-force enumeration of subsets, and dominance against the definitions.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../automata/class_orders.h"
#include "order_definitions.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/product/orders.h"

using namespace poplar;
using namespace poplar::planner;
using test::bruteAntichains;
using test::bruteUpSets;
using test::classSet;
using test::definedDominance;
using test::downOf;
using test::upOf;

namespace {

using NamedSets = std::vector<std::pair<std::string, std::set<std::string>>>;

NamedSets describe(const Pdfa& pdfa, const Objectives& o) {
    NamedSets out;
    for (std::size_t i = 0; i < o.size(); ++i) out.emplace_back(o.names[i], classSet(pdfa, o.classes[i]));
    return out;
}

NamedSets describe(const Pdfa& pdfa, StochasticOrder order) { return describe(pdfa, makeObjectives(pdfa, order)); }

/// A random distribution over k classes in multiples of 1/8 (so that ties are exact).
std::vector<double> randomDistribution(std::size_t k, base::CounterRng& rng) {
    std::vector<double> p(k, 0.0);
    for (int unit = 0; unit < 8; ++unit) p[rng.below(k)] += 0.125;
    return p;
}

/// Moves 1/8 of p from a random class to a random class preferred to it (`up`) or that it is preferred to.
void moveUnit(std::vector<double>& p, const std::vector<ClassMask>& better, bool up, base::CounterRng& rng) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> moves;
    for (std::uint32_t from = 0; from < p.size(); ++from)
        for (std::uint32_t to = 0; to < p.size(); ++to)
            if (p[from] > 0 && ((up ? better[from] >> to : better[to] >> from) & 1u)) moves.emplace_back(from, to);
    if (moves.empty()) return;
    const auto [from, to] = moves[rng.below(moves.size())];
    p[from] -= 0.125;
    p[to] += 0.125;
}

bool sameDominance(Dominance a, Dominance b) { return a.weakly == b.weakly && a.strictly == b.strictly; }

}  // namespace

TEST_CASE("orders are named and parsed", "[orders]") {
    for (StochasticOrder order : kStochasticOrders) CHECK(parseStochasticOrder(toString(order)) == order);
    CHECK(std::string(toString(StochasticOrder::weakStar)) == "weak-star");
    CHECK_THROWS_WITH(parseStochasticOrder("weak*", {"s.yaml", 4, "order"}),
                      "s.yaml:4: order: 'weak*' is not a stochastic order (weak, weak-star or strong)");
}

TEST_CASE("objectives of a chain", "[orders]") {
    const Pdfa pdfa(test::classGraphSpec(3, {{0, 1}, {1, 2}}));  // k0 > k1 > k2
    CHECK(describe(pdfa, StochasticOrder::weak) ==
          NamedSets{{"k0", {"k0"}}, {"k1", {"k0", "k1"}}, {"k2", {"k0", "k1", "k2"}}});
    CHECK(describe(pdfa, StochasticOrder::weakStar) ==
          NamedSets{{"not-down(k0)", {}}, {"not-down(k1)", {"k0"}}, {"not-down(k2)", {"k0", "k1"}}});
    CHECK(describe(pdfa, StochasticOrder::strong) ==
          NamedSets{{"up(k0)", {"k0"}}, {"up(k1)", {"k0", "k1"}}, {"up(k2)", {"k0", "k1", "k2"}}, {"up{}", {}}});
}

TEST_CASE("objectives of an antichain", "[orders]") {
    const Pdfa pdfa(test::classGraphSpec(3, {}));
    CHECK(describe(pdfa, StochasticOrder::weak) == NamedSets{{"k0", {"k0"}}, {"k1", {"k1"}}, {"k2", {"k2"}}});
    CHECK(describe(pdfa, StochasticOrder::weakStar) ==
          NamedSets{{"not-down(k0)", {"k1", "k2"}}, {"not-down(k1)", {"k0", "k2"}}, {"not-down(k2)", {"k0", "k1"}}});
    CHECK(describe(pdfa, StochasticOrder::strong) == NamedSets{{"up(k0)", {"k0"}},
                                                               {"up(k1)", {"k1"}},
                                                               {"up(k2)", {"k2"}},
                                                               {"up{k0,k1}", {"k0", "k1"}},
                                                               {"up{k0,k2}", {"k0", "k2"}},
                                                               {"up{k1,k2}", {"k1", "k2"}},
                                                               {"up{k0,k1,k2}", {"k0", "k1", "k2"}},
                                                               {"up{}", {}}});
}

TEST_CASE("objectives of the garden's diamond", "[orders]") {
    const Pdfa pdfa = loadPdfa(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.pdfa.yaml");
    // p1 > p2 > p4 and p1 > p3 > p4; p2 and p3 incomparable.
    CHECK(describe(pdfa, StochasticOrder::weak) ==
          NamedSets{{"p1", {"p1"}}, {"p2", {"p1", "p2"}}, {"p3", {"p1", "p3"}}, {"p4", {"p1", "p2", "p3", "p4"}}});
    CHECK(describe(pdfa, StochasticOrder::weakStar) == NamedSets{{"not-down(p1)", {}},
                                                                 {"not-down(p2)", {"p1", "p3"}},
                                                                 {"not-down(p3)", {"p1", "p2"}},
                                                                 {"not-down(p4)", {"p1", "p2", "p3"}}});
    CHECK(describe(pdfa, StochasticOrder::strong) == NamedSets{{"up(p1)", {"p1"}},
                                                               {"up(p2)", {"p1", "p2"}},
                                                               {"up(p3)", {"p1", "p3"}},
                                                               {"up(p4)", {"p1", "p2", "p3", "p4"}},
                                                               {"up{p2,p3}", {"p1", "p2", "p3"}},
                                                               {"up{}", {}}});
}

TEST_CASE("objectives of a poset with six classes", "[orders]") {
    // k0 > k2, k1 > k2, k1 > k3, k2 > k4, k3 > k4 (so k0, k1 > k4); k5 incomparable to all. Antichains of
    // k0..k4: the empty one, five singletons, {k0,k1}, {k0,k3}, {k2,k3}; each with or without k5: 18.
    const Pdfa pdfa(test::classGraphSpec(6, {{0, 2}, {1, 2}, {1, 3}, {2, 4}, {3, 4}}));
    CHECK(describe(pdfa, StochasticOrder::weakStar) == NamedSets{{"not-down(k0)", {"k1", "k3", "k5"}},
                                                                 {"not-down(k1)", {"k0", "k5"}},
                                                                 {"not-down(k2)", {"k0", "k1", "k3", "k5"}},
                                                                 {"not-down(k3)", {"k0", "k1", "k2", "k5"}},
                                                                 {"not-down(k4)", {"k0", "k1", "k2", "k3", "k5"}},
                                                                 {"not-down(k5)", {"k0", "k1", "k2", "k3", "k4"}}});
    CHECK(describe(pdfa, StochasticOrder::strong) == NamedSets{{"up(k0)", {"k0"}},
                                                               {"up(k1)", {"k1"}},
                                                               {"up(k2)", {"k0", "k1", "k2"}},
                                                               {"up(k3)", {"k1", "k3"}},
                                                               {"up(k4)", {"k0", "k1", "k2", "k3", "k4"}},
                                                               {"up(k5)", {"k5"}},
                                                               {"up{k0,k1}", {"k0", "k1"}},
                                                               {"up{k0,k3}", {"k0", "k1", "k3"}},
                                                               {"up{k0,k5}", {"k0", "k5"}},
                                                               {"up{k1,k5}", {"k1", "k5"}},
                                                               {"up{k2,k3}", {"k0", "k1", "k2", "k3"}},
                                                               {"up{k2,k5}", {"k0", "k1", "k2", "k5"}},
                                                               {"up{k3,k5}", {"k1", "k3", "k5"}},
                                                               {"up{k4,k5}", {"k0", "k1", "k2", "k3", "k4", "k5"}},
                                                               {"up{k0,k1,k5}", {"k0", "k1", "k5"}},
                                                               {"up{k0,k3,k5}", {"k0", "k1", "k3", "k5"}},
                                                               {"up{k2,k3,k5}", {"k0", "k1", "k2", "k3", "k5"}},
                                                               {"up{}", {}}});
}

TEST_CASE("on random posets the objective sets are the definitions' and strong has one per antichain", "[orders]") {
    base::CounterRng rng(15, 0);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t k = 1 + rng.below(8);
        const std::vector<ClassMask> better = test::randomOrder(k, rng);
        const Pdfa pdfa = test::pdfaOfOrder(better);
        INFO("trial " << trial << ", " << k << " classes");
        const Objectives weak = makeObjectives(pdfa, StochasticOrder::weak);
        const Objectives star = makeObjectives(pdfa, StochasticOrder::weakStar);
        const Objectives strong = makeObjectives(pdfa, StochasticOrder::strong);
        CHECK((weak.order == StochasticOrder::weak && star.order == StochasticOrder::weakStar &&
               strong.order == StochasticOrder::strong));
        REQUIRE(weak.size() == k);
        REQUIRE(star.size() == k);
        for (std::uint32_t c = 0; c < k; ++c) {
            CHECK(weak.classes[c] == upOf(better, c));
            CHECK(star.classes[c] == (pdfa.allClasses() & ~downOf(better, c)));
        }

        const std::vector<ClassMask> up = bruteUpSets(better);
        CHECK(strong.size() == bruteAntichains(better));
        CHECK(std::set<ClassMask>(strong.classes.begin(), strong.classes.end()) ==
              std::set<ClassMask>(up.begin(), up.end()));
        CHECK(std::set<ClassMask>(strong.classes.begin(), strong.classes.end()).size() == strong.size());
        // Principal up-sets first in class order, the empty set last; each named after its minimal classes.
        for (std::uint32_t c = 0; c < k; ++c) CHECK(strong.classes[c] == upOf(better, c));
        CHECK(strong.classes.back() == 0);
        for (std::size_t i = 0; i < strong.size(); ++i) {
            std::string minimal;
            for (std::uint32_t c = 0; c < k; ++c)
                if ((strong.classes[i] >> c) & 1u && (downOf(better, c) & strong.classes[i]) == (ClassMask{1} << c))
                    minimal += (minimal.empty() ? "" : ",") + pdfa.classNames()[c];
            const bool single = i < k;
            CHECK(strong.names[i] == (single ? "up(" + minimal + ")" : "up{" + minimal + "}"));
        }
    }
}

TEST_CASE("the strong order refuses more than the documented number of objectives", "[orders]") {
    // An antichain of n classes has 2^n up-sets.
    CHECK(makeObjectives(Pdfa(test::classGraphSpec(10, {})), StochasticOrder::strong).size() == kMaxStrongObjectives);
    PdfaSpec spec = test::classGraphSpec(11, {});
    spec.source = "wide.pdfa.yaml";
    CHECK_THROWS_AS(makeObjectives(Pdfa(spec), StochasticOrder::strong), base::LimitError);
    CHECK_THROWS_WITH(makeObjectives(Pdfa(spec), StochasticOrder::strong),
                      Catch::StartsWith("wide.pdfa.yaml: better: the strong order of these preferences has more than "
                                        "1024 up-sets"));
    CHECK(makeObjectives(Pdfa(spec), StochasticOrder::weakStar).size() == 11);
}

TEST_CASE("dominance of known pairs on the garden's diamond", "[orders]") {
    const Pdfa pdfa = loadPdfa(std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden.pdfa.yaml");
    auto check = [&](const std::vector<double>& a, const std::vector<double>& b, StochasticOrder order, bool aOverB,
                     bool bOverA) {
        INFO(toString(order));
        CHECK(dominance(pdfa, order, a, b).strictly == aOverB);
        CHECK(dominance(pdfa, order, b, a).strictly == bOverA);
    };
    // Half best and half worst against half p2 and half p3: better by P(p1) under weak, worse by P(p4) under
    // weak-star, incomparable under strong (the up-set {p1,p2,p3} favours the second).
    const std::vector<double> extremes = {0.5, 0, 0, 0.5}, middles = {0, 0.5, 0.5, 0};
    check(extremes, middles, StochasticOrder::weak, true, false);
    check(extremes, middles, StochasticOrder::weakStar, false, true);
    check(extremes, middles, StochasticOrder::strong, false, false);
    CHECK(compareDistributions(pdfa, StochasticOrder::weak, extremes, middles) == Comparison::better);
    CHECK(compareDistributions(pdfa, StochasticOrder::weakStar, extremes, middles) == Comparison::worse);
    CHECK(compareDistributions(pdfa, StochasticOrder::strong, extremes, middles) == Comparison::incomparable);
    CHECK(compareDistributions(pdfa, StochasticOrder::strong, middles, middles) == Comparison::equal);
    CHECK(compareDistributions(pdfa, StochasticOrder::strong, {0, 1, 0, 0}, {0, 0, 1, 0}) == Comparison::incomparable);
    for (StochasticOrder order : kStochasticOrders) {
        check({1, 0, 0, 0}, {0, 0.5, 0.5, 0}, order, true, false);          // all on the best class
        check({0, 1, 0, 0}, {0, 0, 1, 0}, order, false, false);             // p2 against p3
        check({0.25, 0.75, 0, 0}, {0, 0.75, 0, 0.25}, order, true, false);  // mass moved from p4 to p1
        const Dominance same = dominance(pdfa, order, middles, middles);
        CHECK(same.weakly);
        CHECK_FALSE(same.strictly);
    }
}

TEST_CASE("dominance agrees with the definitions, and strong implies weak and weak-star", "[orders]") {
    base::CounterRng rng(15, 1);
    int strongPairs = 0, disagreements = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const std::size_t k = 2 + rng.below(5);
        const std::vector<ClassMask> better = test::randomOrder(k, rng);
        const Pdfa pdfa = test::pdfaOfOrder(better);
        std::vector<double> a = randomDistribution(k, rng), b = randomDistribution(k, rng);
        // Mostly b = a with units moved: one to a preferred class (strongly better), then in odd trials one to a
        // less preferred class (often better in one order only).
        if (trial % 4 != 3) {
            b = a;
            moveUnit(b, better, true, rng);
            if (trial % 2 == 1) moveUnit(b, better, false, rng);
        }
        INFO("trial " << trial);
        std::vector<Dominance> got;
        for (StochasticOrder order : kStochasticOrders)
            for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
                const Dominance d = dominance(pdfa, order, x, y);
                CHECK(sameDominance(d, definedDominance(order, better, x, y)));
                got.push_back(d);
            }
        // got: weak (a,b), (b,a); weak-star (a,b), (b,a); strong (a,b), (b,a).
        for (int dir = 0; dir < 2; ++dir) {
            if (got[4 + dir].weakly) CHECK((got[dir].weakly && got[2 + dir].weakly));
            strongPairs += got[4 + dir].strictly;
            disagreements +=
                got[dir].strictly != got[4 + dir].strictly || got[2 + dir].strictly != got[4 + dir].strictly;
        }
    }
    CAPTURE(strongPairs, disagreements);
    CHECK(strongPairs >= 50);  // the cases exercise strict dominance and the orders' differences
    CHECK(disagreements >= 5);
}

TEST_CASE("on a chain the three orders agree", "[orders]") {
    const Pdfa pdfa(test::classGraphSpec(4, {{0, 1}, {1, 2}, {2, 3}}));
    base::CounterRng rng(15, 2);
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<double> a = randomDistribution(4, rng), b = randomDistribution(4, rng);
        const Dominance weak = dominance(pdfa, StochasticOrder::weak, a, b);
        CHECK(sameDominance(weak, dominance(pdfa, StochasticOrder::weakStar, a, b)));
        CHECK(sameDominance(weak, dominance(pdfa, StochasticOrder::strong, a, b)));
    }
}
