// The planning job end to end on a small labeled MDP and PDFA: product, policies, front, mixtures, plan.json.
#include <catch2/catch.hpp>

#include "poplar/io/pdfa_yaml.h"
#include "poplar/solve/plan.h"

using namespace poplar;
using namespace poplar::planner;

namespace {

// s0 --a--> s1 (label a) 0.6, s2 (label b) 0.4 ; s0 --b--> s2 1.0 ; s1, s2 --stop--> s_bot (state 3).
LabeledMdp smallMdp() {
    SparseModelBuilder b;
    b.startState();
    b.startRow(b.actionId("a"));
    b.addEntry(1, 0.6);
    b.addEntry(2, 0.4);
    b.startRow(b.actionId("b"));
    b.addEntry(2, 1.0);
    for (int s = 1; s <= 2; ++s) {
        b.startState();
        b.startRow(b.actionId("stop"));
        b.addEntry(3, 1.0);
    }
    b.startState();
    return LabeledMdp(std::move(b).build(0), {"a", "b"}, {0, 1, 2, 0}, 3);
}

// Classes: A (saw a), B (saw b), N (nothing); A and B are incomparable, both better than N.
const char* kPdfa = R"(propositions: [a, b]
states: [n, sa, sb]
initial: n
transitions:
  - {from: n, guard: "a", to: sa}
  - {from: n, guard: "!a & b", to: sb}
  - {from: n, guard: "!a & !b", to: n}
  - {from: sa, guard: "true", to: sa}
  - {from: sb, guard: "true", to: sb}
classes: {A: [sa], B: [sb], N: [n]}
better:
  - [A, N]
  - [B, N]
)";

}  // namespace

TEST_CASE("makePlan: weights, random weights, front and mixtures", "[plan]") {
    const LabeledMdp mdp = smallMdp();
    const Pdfa pdfa = parsePdfa(kPdfa, "small.pdfa.yaml");
    PlanRequest req;
    req.weights = {{1, 0, 0}, {0, 1, 0}};
    req.randomCount = 10;
    req.targets = {{0.3, 0.7, 1.0}};
    const Plan plan = makePlan(mdp, pdfa, req);
    // Action a: P(A) = 0.6, P(B) = 0.4; action b: P(B) = 1.
    REQUIRE(plan.weighted.size() == 2);
    CHECK(plan.weighted[0].outcomes == std::vector<double>{0.6, 0.4, 0.0});
    CHECK(plan.weighted[1].outcomes == std::vector<double>{0.0, 1.0, 0.0});
    CHECK(plan.weighted[1].weights == std::vector<double>{0, 1, 0});  // normalised
    REQUIRE(plan.front);
    CHECK(plan.front->vertices.size() == 2);
    CHECK(plan.front->constantObjectives == std::vector<std::size_t>{2});  // Z_N holds every class
    // The target (0.3, 0.7) is the midpoint of the two vertices (0.6, 0.4) and (0, 1).
    REQUIRE(plan.mixtures.size() == 1);
    CHECK(plan.mixtures[0].value[0] == Approx(0.3));
    CHECK(plan.mixtures[0].value[1] == Approx(0.7));
    const RandomSummary rs = summariseRandom(plan.random);
    CHECK(rs.distinct <= 2);
    CHECK(rs.dominatedPairs == 0);

    const nlohmann::json j = planToJson(plan, pdfa, req);
    CHECK(j["model"]["mdp_states"] == 4);
    CHECK(j["model"]["product_states"] == plan.product.model.numStates());
    CHECK(j["classes"] == nlohmann::json({"A", "B", "N"}));
    CHECK(j["objectives"][2]["classes"] == nlohmann::json({"A", "B", "N"}));
    CHECK(j["policies"].size() == 12);
    CHECK(j["policies"][0]["outcomes"]["A"] == 0.6);
    CHECK(j["front"]["vertices"].size() == 2);
    CHECK(j["mixtures"][0]["vertices"].size() == 2);
}

TEST_CASE("makePlan on the implicit product: the stored plan's sizes, policies and front", "[plan]") {
    const LabeledMdp mdp = smallMdp();
    const Pdfa pdfa = parsePdfa(kPdfa, "small.pdfa.yaml");
    PlanRequest req;
    req.weights = {{1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
    req.front = true;
    const StoredMdpRows rows(mdp);
    const Plan stored = makePlan(mdp, pdfa, req), implicit = makePlan(rows, pdfa, req);
    REQUIRE(implicit.space);
    CHECK(implicit.product.model.numStates() == 0);  // nothing stored
    const nlohmann::json js = planToJson(stored, pdfa, req), ji = planToJson(implicit, pdfa, req);
    CHECK(ji["model"] == js["model"]);
    CHECK(js["model"]["product_transitions"] == stored.product.model.numTransitions());
    REQUIRE(implicit.weighted.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) CHECK(implicit.weighted[k].outcomes == stored.weighted[k].outcomes);
    REQUIRE(implicit.front);
    CHECK(implicit.front->vertices.size() == stored.front->vertices.size());
}

TEST_CASE("makePlan under the strong order: the up-sets as objectives, in plan.json", "[plan]") {
    const LabeledMdp mdp = smallMdp();
    const Pdfa pdfa = parsePdfa(kPdfa, "small.pdfa.yaml");
    PlanRequest req;
    req.order = StochasticOrder::strong;
    req.front = true;
    const Plan plan = makePlan(mdp, pdfa, req);
    // Up-sets of A, B > N: {A}, {B}, {A, B, N}, {A, B}, {}; every policy ends in A or B.
    REQUIRE(plan.front);
    CHECK(plan.front->vertices.size() == 2);  // action a (0.6, 0.4) and action b (0, 1) over ({A}, {B})
    CHECK(plan.front->constantObjectives == std::vector<std::size_t>{2, 3, 4});
    CHECK(plan.front->constantValues == std::vector<double>{1, 1, 0});

    const nlohmann::json j = planToJson(plan, pdfa, req);
    CHECK(j["order"] == "strong");
    REQUIRE(j["objectives"].size() == 5);
    CHECK(j["objectives"][3]["name"] == "up{A,B}");
    CHECK(j["objectives"][3]["classes"] == nlohmann::json({"A", "B"}));
    CHECK(j["objectives"][4]["classes"] == nlohmann::json::array());
    CHECK(j["front"]["constant_objectives"] == nlohmann::json({"up(N)", "up{A,B}", "up{}"}));
}
