// The paper's garden experiment (Section V): model sizes, the equal-weight policies of both variants, and the
// qualitative claims about Table I and the front. docs/paper-reproduction.md discusses every number.
#include <algorithm>
#include <array>
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/product/orders.h"
#include "poplar/product/product.h"
#include "poplar/solve/pareto.h"
#include "poplar/solve/policy.h"
#include "poplar/solve/solver.h"

using poplar::planner::LabeledMdp;
using poplar::planner::Objectives;
using poplar::planner::Pdfa;
using poplar::planner::Product;
using poplar::planner::RowId;
using poplar::planner::StateId;
using poplar::planner::WeightedSolver;

namespace {

const std::string kSource = POPLAR_SOURCE_DIR;

/// Half a unit of the paper's last printed digit (two decimals), plus room for binary rounding.
constexpr double kPrinted = 0.005 + 1e-9;

/// A garden variant with its MDP, PDFA, product and objectives.
struct Garden {
    poplar::sim::Scenario scenario;
    poplar::sim::GardenMdp garden;
    Pdfa pdfa;
    Product product;
    Objectives objectives;

    explicit Garden(const std::string& file)
        : scenario(poplar::sim::loadScenario(kSource + "/scenarios/" + file)),
          garden(scenario),
          pdfa(poplar::planner::loadPreferences(scenario.preferences)),
          product(poplar::planner::buildProduct(garden.mdp(), pdfa)),
          objectives(poplar::planner::makeObjectives(pdfa)) {}
    const LabeledMdp& mdp() const { return garden.mdp(); }
};

/// The spec's PDFA (docs/garden.md, "Preferences"), written out by hand: q0..q5 on the flower seen, when the
/// label is a single flower ("" otherwise: the state stays).
int specStep(int q, const std::string& flower) {
    if (flower.empty()) return q;
    switch (q) {
        case 0:
            return flower == "tulip" ? 1 : flower == "daisy" ? 3 : 5;
        case 1:
            return flower == "tulip" ? 1 : 2;
        case 3:
            return flower == "daisy" ? 3 : 4;
        case 5:
            return flower == "orchid" ? 5 : 4;
        default:
            return q;  // q2, q4 absorb
    }
}

/// The flower of a label if it holds exactly one proposition, else "".
std::string singleFlower(const LabeledMdp& mdp, StateId s) {
    const auto label = mdp.label(s);
    return std::popcount(label) == 1 ? mdp.propositions()[std::countr_zero(label)] : "";
}

struct Sizes {
    std::size_t states = 0, transitions = 0;
};

/// The product's size without building it: propagate the set of automaton states with which each MDP state can
/// be entered to a fixed point; every MDP successor s' of (s, q) is one product successor (s', delta(q, L(s'))).
Sizes independentProductSize(const LabeledMdp& mdp) {
    const auto& m = mdp.model();
    std::vector<std::string> flower(mdp.numStates());
    for (StateId s = 0; s < mdp.numStates(); ++s) flower[s] = singleFlower(mdp, s);
    std::vector<std::uint8_t> reach(mdp.numStates(), 0);  // bit q: (s, q) is reachable
    reach[mdp.initial()] = std::uint8_t(1u << specStep(0, flower[mdp.initial()]));
    for (bool changed = true; changed;) {
        changed = false;
        for (StateId s = 0; s < mdp.numStates(); ++s)
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
                for (StateId t : m.successors(r))
                    for (int q = 0; q < 6; ++q) {
                        if (!((reach[s] >> q) & 1u)) continue;
                        const int next = t == mdp.terminal() ? q : specStep(q, flower[t]);
                        if ((reach[t] >> next) & 1u) continue;
                        reach[t] |= std::uint8_t(1u << next);
                        changed = true;
                    }
    }
    Sizes sizes;
    for (StateId s = 0; s < mdp.numStates(); ++s) {
        const auto pairs = static_cast<std::size_t>(std::popcount(reach[s]));
        sizes.states += pairs;
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) sizes.transitions += pairs * m.successors(r).size();
    }
    return sizes;
}

/// |ours[i] - paper[i]| <= half a unit of the last printed digit, for every class.
void requirePrintsAs(const std::vector<double>& ours, const std::vector<double>& paper) {
    REQUIRE(ours.size() == paper.size());
    for (std::size_t c = 0; c < ours.size(); ++c) {
        INFO("class p" << c + 1 << ": ours " << ours[c] << ", paper " << paper[c]);
        CHECK(std::abs(ours[c] - paper[c]) <= kPrinted);
    }
}

const std::vector<double> kEqual{0.25, 0.25, 0.25, 0.25};

/// Table I's weight vectors as printed (rounded to two decimals).
const std::array<std::vector<double>, 10> kTableOneWeights{{{0.50, 0.17, 0.21, 0.12},
                                                            {0.08, 0.46, 0.38, 0.08},
                                                            {0.73, 0.13, 0.13, 0.01},
                                                            {0.67, 0.24, 0.02, 0.07},
                                                            {0.16, 0.11, 0.04, 0.69},
                                                            {0.26, 0.16, 0.03, 0.55},
                                                            {0.24, 0.46, 0.26, 0.04},
                                                            {0.22, 0.28, 0.13, 0.37},
                                                            {0.07, 0.65, 0.04, 0.25},
                                                            {0.18, 0.08, 0.01, 0.73}}};

}  // namespace

TEST_CASE("garden sizes: the paper's MDPs and products, and an independent product count", "[paper]") {
    const Garden det("garden.yaml");
    CHECK(det.mdp().numStates() == 10460);
    CHECK(det.mdp().model().numTransitions() == 280643);
    CHECK(det.product.model.numStates() == 36649);
    CHECK(det.product.model.numTransitions() == 946467);
    const Sizes detSizes = independentProductSize(det.mdp());
    CHECK(detSizes.states == 36649);
    CHECK(detSizes.transitions == 946467);

    const Garden sto("garden-stochastic.yaml");
    CHECK(sto.mdp().numStates() == 10460);
    CHECK(sto.mdp().model().numTransitions() == 779396);
    // Not published: our number, confirmed by the independent count (docs/paper-reproduction.md).
    CHECK(sto.product.model.numStates() == 36649);
    CHECK(sto.product.model.numTransitions() == 2635596);
    const Sizes stoSizes = independentProductSize(sto.mdp());
    CHECK(stoSizes.states == sto.product.model.numStates());
    CHECK(stoSizes.transitions == sto.product.model.numTransitions());
}

TEST_CASE("equal weights, deterministic bee: Section V's class probabilities", "[paper]") {
    const Garden det("garden.yaml");
    const WeightedSolver solver(det.product, det.objectives);
    const auto res = solver.solve(kEqual);
    requirePrintsAs(res.outcomes, {0.24, 0.05, 0.70, 0.01});
    // The reported outcomes are those of the returned policy.
    const auto eval = poplar::planner::evaluatePolicy(det.product, det.objectives, res.policy);
    for (std::size_t c = 0; c < 4; ++c) CHECK(eval.outcomes[c] == Approx(res.outcomes[c]).margin(1e-12));
}

// Issue 14 item 9: the same preferences as LTLf formulas (scenarios/garden-ltlf.yaml, whose preferences are
// scenarios/garden.prefs.yaml) give the paper's product sizes and, class by class (matched by name), the
// equal-weight outcomes of the hand-written automaton, solved here alongside.
TEST_CASE("the garden with its preferences as formulas: the same product and equal-weight outcomes", "[paper]") {
    const Garden handWritten("garden.yaml");
    const Garden formulas("garden-ltlf.yaml");
    CHECK(formulas.product.model.numStates() == 36649);
    CHECK(formulas.product.model.numTransitions() == 946467);
    const auto expected = WeightedSolver(handWritten.product, handWritten.objectives).solve(kEqual).outcomes;
    const auto got = WeightedSolver(formulas.product, formulas.objectives).solve(kEqual).outcomes;
    const auto& names = handWritten.pdfa.classNames();
    REQUIRE(formulas.pdfa.numClasses() == names.size());
    for (std::uint32_t c = 0; c < formulas.pdfa.numClasses(); ++c) {
        const auto k = std::find(names.begin(), names.end(), formulas.pdfa.classNames()[c]) - names.begin();
        INFO("class " << formulas.pdfa.classNames()[c]);
        REQUIRE(k < static_cast<std::ptrdiff_t>(names.size()));
        CHECK(got[c] == Approx(expected[k]).margin(1e-12));
    }
}

// A known mismatch, kept exact rather than loosened: our stochastic equal-weight policy gives [0.0050, 0.8225,
// 0.1137, 0.0588]; the next test shows that no policy of our model prints as the paper's row.
TEST_CASE("equal weights, stochastic bee: Section V's class probabilities", "[paper][!shouldfail]") {
    const Garden sto("garden-stochastic.yaml");
    const WeightedSolver solver(sto.product, sto.objectives);
    requirePrintsAs(solver.solve(kEqual).outcomes, {0.01, 0.82, 0.12, 0.05});
}

TEST_CASE("equal weights, stochastic bee: the paper's row is above our Pareto front", "[paper]") {
    // With equal weights the goal value of class c is 1/4 of (4, 2, 2, 1), so the weighted value of any policy is
    // (2 + 2 p1 - p4) / 4 (the classes sum to 1): the optimum maximises 2 p1 - p4 over all policies. Numbers that
    // print as the paper's [0.01, 0.82, 0.12, 0.05] have 2 p1 - p4 >= 2 * 0.005 - 0.055 = -0.045.
    const Garden sto("garden-stochastic.yaml");
    const WeightedSolver solver(sto.product, sto.objectives);
    const auto res = solver.solve(kEqual);
    const double best = 2 * res.outcomes[0] - res.outcomes[3];
    CHECK(res.scalarValue == Approx((2 + best) / 4).margin(1e-12));
    CHECK(best < 2 * (0.01 - 0.005) - (0.05 + 0.005));
    // The same argument holds if the paper's outcomes were derived from its rounded value vector [V1, V2, V3, 1]
    // = [0.01, 0.83, 0.13, 1]: then V1 + V2 + V3 >= 0.955, while our optimum of V1 + V2 + V3 is 4 * value - 1.
    CHECK(4 * res.scalarValue - 1 < 0.955);
}

TEST_CASE("Table I weights: P(p4) < 0.05 in every row, and no row dominates another", "[paper]") {
    const Garden det("garden.yaml");
    const WeightedSolver solver(det.product, det.objectives);
    std::vector<std::vector<double>> values;
    for (const auto& w : kTableOneWeights) {
        double sum = 0;
        for (double x : w) sum += x;
        std::vector<double> normalised;
        for (double x : w) normalised.push_back(x / sum);
        const auto res = solver.solve(normalised);
        INFO("weights " << w[0] << ", " << w[1] << ", " << w[2] << ", " << w[3]);
        CHECK(res.outcomes[3] < 0.05);
        values.push_back(res.value);
    }
    CHECK(poplar::planner::dominatedPairs(values).empty());
}

TEST_CASE("deterministic bee: P(p1) < 0.25 on every vertex of the exact front", "[paper]") {
    const Garden det("garden.yaml");
    const WeightedSolver solver(det.product, det.objectives);
    const auto front = poplar::planner::computeFront(solver);
    REQUIRE(front.vertices.size() > 1);
    CHECK(front.constantObjectives == std::vector<std::size_t>{3});  // Z4 holds every class
    std::vector<std::vector<double>> values;
    double maxP1 = 0;
    for (const auto& v : front.vertices) {
        CHECK(v.outcomes[0] < 0.25);
        maxP1 = std::max(maxP1, v.outcomes[0]);
        values.push_back(v.value);
    }
    CHECK(poplar::planner::dominatedPairs(values).empty());
    // The largest P(p1) of any policy (weight on Z1 only, ties broken towards the other objectives) is a vertex.
    CHECK(maxP1 == Approx(solver.solve({1, 0, 0, 0}).outcomes[0]).margin(1e-12));
}

TEST_CASE("the dominance reduction on the garden: the same optima from a core of q0 states", "[paper]") {
    // After the first flower only one trade-off is left (q1: P(p1) alone; q3, q5: P(p2) alone) and q2, q4 absorb,
    // so every product state whose PDFA state is not q0 has a dominating row: the core lies within the q0 states.
    const std::uint32_t q0 = 0;
    poplar::planner::SolverOptions off;
    off.dominanceReduction = false;
    for (const char* file : {"garden.yaml", "garden-stochastic.yaml"}) {
        const Garden g(file);
        INFO(file);
        REQUIRE(g.pdfa.initial() == q0);
        std::size_t q0States = 0;
        for (StateId x = 0; x < g.product.model.numStates(); ++x)
            q0States += !g.product.isGoal(x) && g.product.pdfaState[x] == q0;
        const WeightedSolver reduced(g.product, g.objectives), full(g.product, g.objectives, off);
        const auto size = reduced.sweepSize();
        CHECK(size.states > 0);
        CHECK(size.states <= q0States);
        CHECK(size.entries < g.product.model.numTransitions() / 5);
        const auto weights = poplar::planner::randomWeights(24, 4, 3);
        const auto a = reduced.solveMany(weights), b = full.solveMany(weights);
        for (std::size_t k = 0; k < weights.size(); ++k) {
            CHECK(a[k].scalarValue == Approx(b[k].scalarValue).margin(1e-12));
            for (std::size_t c = 0; c < 4; ++c) CHECK(a[k].outcomes[c] == Approx(b[k].outcomes[c]).margin(1e-12));
        }
    }
}

TEST_CASE("deterministic bee, epsilon 0: the front's vertices cover every random-weight policy", "[paper]") {
    // At epsilon 0 the front has thousands of tiny facets; a point found twice would make both copies fail the
    // vertex test and open a hole in the front. No policy may beat the vertices by more than the certified gap.
    const Garden det("garden.yaml");
    const WeightedSolver solver(det.product, det.objectives);
    poplar::planner::FrontOptions exact;
    exact.epsilon = 0;
    const auto front = poplar::planner::computeFront(solver, exact);
    REQUIRE(front.vertices.size() > 2000);
    for (const auto& r : poplar::planner::solveRandomWeights(solver, 100, 1)) {
        double best = -1;
        for (const auto& v : front.vertices) {
            double s = 0;
            for (std::size_t i = 0; i < 4; ++i) s += r.weights[i] * v.value[i];
            best = std::max(best, s);
        }
        CHECK(r.scalarValue <= best + front.gap + 1e-12);
    }
}
