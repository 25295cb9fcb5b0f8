// Planning on a model that PRISM itself wrote (tests/data/prism-coin2, PRISM's consensus example coin2.nm with
// K = 2): the planner's extreme values against the exact values PRISM computes for it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/prism_io.h"
#include "poplar/product/orders.h"
#include "poplar/solve/plan.h"

using namespace poplar::planner;

namespace {

const std::filesystem::path kCoin2 = std::filesystem::path(POPLAR_SOURCE_DIR) / "tests" / "data" / "prism-coin2";

LabeledMdp coin2() {
    return importPrism((kCoin2 / "coin2_K2.tra").string(), (kCoin2 / "coin2_K2.lab").string(),
                       (kCoin2 / "coin2_K2.sta").string());
}

/// A PDFA that remembers which of the targets (guards over coin2's labels) the run has seen: one state and one
/// class "seen_<mask>" per subset, better when larger (the pairs of the inclusion's Hasse diagram). The
/// up-closure of the class of {i} is then exactly "target i was seen", so its objective is P(F target_i).
std::string seenTargetsPdfa(const std::vector<std::string>& targets) {
    const std::size_t n = targets.size();
    const std::size_t subsets = std::size_t{1} << n;
    auto name = [](std::size_t mask) { return "seen_" + std::to_string(mask); };
    std::string yaml = "propositions: [finished, all_coins_equal_0, all_coins_equal_1, agree]\nstates: [";
    for (std::size_t m = 0; m < subsets; ++m) yaml += (m ? ", " : "") + name(m);
    yaml += "]\ninitial: " + name(0) + "\ntransitions:\n";
    for (std::size_t from = 0; from < subsets; ++from) {
        // The label decides which targets hold now (the set `now`); the run moves to from | now.
        std::vector<std::string> guards(subsets);
        for (std::size_t now = 0; now < subsets; ++now) {
            std::string conjunction;
            for (std::size_t i = 0; i < n; ++i)
                conjunction += std::string(i ? " & " : "") + ((now >> i) & 1 ? "" : "!") + "(" + targets[i] + ")";
            std::string& g = guards[from | now];
            g += (g.empty() ? "" : " | ") + ("(" + conjunction + ")");
        }
        for (std::size_t to = 0; to < subsets; ++to)
            if (!guards[to].empty())
                yaml += "  - {from: " + name(from) + ", guard: \"" + guards[to] + "\", to: " + name(to) + "}\n";
    }
    yaml += "classes: {";
    for (std::size_t m = 0; m < subsets; ++m) yaml += (m ? ", " : "") + name(m) + ": [" + name(m) + "]";
    yaml += "}\nbetter:\n";
    for (std::size_t m = 0; m < subsets; ++m)
        for (std::size_t i = 0; i < n; ++i)
            if (!((m >> i) & 1)) yaml += "  - [" + name(m | (std::size_t{1} << i)) + ", " + name(m) + "]\n";
    return yaml;
}

/// The objective of the class "seen_<2^i>", i.e. P(F target_i) (objectives are in class order, class m is
/// "seen_<m>").
std::size_t objectiveOfTarget(std::size_t i) { return std::size_t{1} << i; }

}  // namespace

TEST_CASE("Pmax and Pmin on PRISM's coin2 (K = 2) are the values PRISM computes", "[prism]") {
    const LabeledMdp mdp = coin2();
    // Exact values from PRISM 4.10.2-dev's -exact engine (tests/data/prism-coin2/README.md). Pmin of
    // all_coins_equal_1 is not among PRISM's reference properties (NaN: not checked).
    struct Target {
        std::string guard;
        double pmax, pmin;
    };
    const std::vector<Target> targets = {
        {"finished", 1.0, 1.0},
        {"finished & all_coins_equal_0", 5.0 / 9.0, 49.0 / 128.0},
        {"finished & all_coins_equal_1", 5.0 / 9.0, 49.0 / 128.0},
        {"finished & !agree", 13.0 / 120.0, 0.0},
        {"all_coins_equal_1", 57.0 / 64.0, std::nan("")},
    };
    std::vector<std::string> guards;
    for (const Target& t : targets) guards.push_back(t.guard);
    const Pdfa pdfa = parsePdfa(seenTargetsPdfa(guards), "seen.pdfa.yaml");
    const Product product = buildProduct(mdp, pdfa);
    const Objectives objectives = makeObjectives(pdfa);
    const WeightedSolver solver(product, objectives);
    REQUIRE(!solver.acyclic());  // the protocol's coins can be flipped again and again
    const std::vector<ObjectiveRange> ranges = solver.objectiveRanges();
    for (std::size_t i = 0; i < targets.size(); ++i) {
        INFO("F " << targets[i].guard);
        CHECK(ranges[objectiveOfTarget(i)].max == Approx(targets[i].pmax).margin(1e-9));
        if (!std::isnan(targets[i].pmin))
            CHECK(ranges[objectiveOfTarget(i)].min == Approx(targets[i].pmin).margin(1e-9));
    }
}

TEST_CASE("The exact front on PRISM's coin2 (K = 2) reaches PRISM's Pmax of each target", "[prism][front]") {
    const LabeledMdp mdp = coin2();
    const std::vector<std::string> guards = {"finished & all_coins_equal_0", "finished & !agree", "all_coins_equal_1"};
    const std::vector<double> pmax = {5.0 / 9.0, 13.0 / 120.0, 57.0 / 64.0};
    const Pdfa pdfa = parsePdfa(seenTargetsPdfa(guards), "seen.pdfa.yaml");
    PlanRequest request;
    request.front = true;
    const Plan plan = makePlan(mdp, pdfa, request);
    REQUIRE(plan.front);
    REQUIRE(!plan.front->vertices.empty());
    for (std::size_t i = 0; i < guards.size(); ++i) {
        INFO("F " << guards[i]);
        double best = 0;
        for (const FrontVertex& v : plan.front->vertices) best = std::max(best, v.value[objectiveOfTarget(i)]);
        CHECK(best == Approx(pmax[i]).margin(1e-9));
    }
    // No policy sees both "finished & !agree" and "finished & all_coins_equal_0": a finished run agrees or not.
    for (const FrontVertex& v : plan.front->vertices)
        CHECK(v.value[objectiveOfTarget(0) | objectiveOfTarget(1)] == Approx(0).margin(1e-12));
}
