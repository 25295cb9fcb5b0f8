// GardenRows (the garden's MDP generated on demand) against the stored GardenMdp, whose rows the other garden
// tests check against an independent enumerator of the spec: the same states, numbering, labels, names, levels
// (those levelsOf computes from the stored rows) and bit-equal rows, on the shipped acyclic scenarios and on
// random gardens with birds, obstacles, failures and rain; planning on it gives the stored product's outcomes,
// bit-identically for 1 and 2 threads. The states' discovery on 1, 2 and 3 threads numbers them as a textbook
// breadth-first search over the rows does.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/garden_rows.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/preferences.h"
#include "poplar/model/structure.h"
#include "poplar/solve/plan.h"

using poplar::base::CounterRng;
using poplar::planner::RowId;
using poplar::planner::SparseModel;
using poplar::planner::StateId;
using poplar::sim::Cell;
using poplar::sim::GardenMdp;
using poplar::sim::GardenRows;
using poplar::sim::Scenario;

namespace {

const std::string kSource = POPLAR_SOURCE_DIR;

/// Whether the regression suite marks a scenario slow (`expect.slow: true`, docs/regression.md): such a garden
/// (garden-32: 5.6 M states) is too large to discover in a unit test.
bool markedSlow(const std::filesystem::path& file) {
    const YAML::Node root = YAML::LoadFile(file.string());
    const YAML::Node expect = root["expect"];
    return expect && expect["slow"] && expect["slow"].as<bool>();
}

/// Every state, label, name, level and row of `rows` is the stored MDP's.
void checkSameMdp(const GardenRows& rows, const GardenMdp& garden) {
    const SparseModel& m = garden.mdp().model();
    REQUIRE(rows.numStates() == garden.mdp().numStates());
    CHECK(rows.initial() == garden.mdp().initial());
    CHECK(rows.terminal() == garden.mdp().terminal());
    CHECK(rows.propositions() == garden.mdp().propositions());
    CHECK(rows.actionNames() == m.actionNames());
    CHECK(rows.numRows() == m.numRows());
    REQUIRE(rows.storedSize().has_value());
    CHECK(rows.storedSize()->states == garden.mdp().numStates());
    CHECK(rows.storedSize()->transitions == m.numTransitions());

    const auto levels = poplar::planner::levelsOf(m);
    REQUIRE(levels.has_value());
    REQUIRE(rows.levels() != nullptr);
    REQUIRE(rows.levels()->start == levels->start);
    std::size_t orderMismatches = 0;
    for (std::size_t p = 0; p < rows.numStates(); ++p) orderMismatches += rows.levels()->state(p) != levels->state(p);
    CHECK(orderMismatches == 0);

    poplar::planner::RowScratch scratch;
    std::size_t mismatches = 0;
    for (StateId s = 0; s < rows.numStates(); ++s) {
        bool same = rows.label(s) == garden.mdp().label(s) && rows.stateName(s) == garden.mdp().stateName(s) &&
                    rows.numChoices(s) == m.numChoices(s);
        if (s != rows.terminal()) same = same && rows.find(garden.state(s)) == s && rows.state(s) == garden.state(s);
        const poplar::planner::StateRows r = rows.rows(s, scratch);
        same = same && r.numRows() == m.numChoices(s);
        for (std::size_t k = 0; same && k < r.numRows(); ++k) {
            const RowId row = m.rowBegin(s) + RowId(k);
            const auto succ = m.successors(row);
            const auto prob = m.probabilities(row);
            same = r.actions[k] == m.rowAction()[row] && r.rowStart[k + 1] - r.rowStart[k] == succ.size();
            for (std::size_t i = 0; same && i < succ.size(); ++i)
                same = r.successors[r.rowStart[k] + i] == succ[i] && r.probabilities[r.rowStart[k] + i] == prob[i];
        }
        mismatches += !same;
    }
    CHECK(mismatches == 0);
}

/// The states of `rows` other than s_bot are numbered in the order in which a breadth-first search from state 0
/// reaches them, successors taken in row and entry order.
void checkBreadthFirst(const GardenRows& rows) {
    std::vector<bool> seen(rows.numStates(), false);
    std::deque<StateId> queue{rows.initial()};
    seen[rows.initial()] = true;
    poplar::planner::RowScratch scratch;
    StateId next = 0;  // the state the search should reach next
    std::size_t misnumbered = 0;
    while (!queue.empty()) {
        const StateId s = queue.front();
        queue.pop_front();
        misnumbered += s != next++;
        const poplar::planner::StateRows r = rows.rows(s, scratch);
        for (std::uint32_t e = r.rowStart.front(); e < r.rowStart.back(); ++e) {
            const StateId t = r.successors[e];
            if (t == rows.terminal() || seen[t]) continue;
            seen[t] = true;
            queue.push_back(t);
        }
    }
    CHECK(misnumbered == 0);
    CHECK(next == rows.terminal());  // every state but s_bot reached
}

/// `a` and `b` have the same states in the same order, the same levels and sizes, and the same rows (of every
/// `stride`-th state).
void checkSameStates(const GardenRows& a, const GardenRows& b, StateId stride) {
    REQUIRE(a.numStates() == b.numStates());
    CHECK(a.numRows() == b.numRows());
    CHECK(a.storedSize()->transitions == b.storedSize()->transitions);
    std::size_t mismatches = 0;
    for (StateId s = 0; s < a.terminal(); ++s) mismatches += !(a.state(s) == b.state(s));
    CHECK(mismatches == 0);
    REQUIRE((a.levels() == nullptr) == (b.levels() == nullptr));
    if (a.levels()) {
        CHECK(a.levels()->start == b.levels()->start);
        CHECK(a.levels()->order == b.levels()->order);
    }
    poplar::planner::RowScratch scratchA, scratchB;
    for (StateId s = 0; s < a.numStates(); s += stride) {
        const poplar::planner::StateRows ra = a.rows(s, scratchA), rb = b.rows(s, scratchB);
        const std::uint32_t begin = ra.rowStart.front(), end = ra.rowStart.back();
        mismatches += !(std::ranges::equal(ra.actions, rb.actions) && std::ranges::equal(ra.rowStart, rb.rowStart) &&
                        std::equal(ra.successors + begin, ra.successors + end, rb.successors + begin) &&
                        std::equal(ra.probabilities + begin, ra.probabilities + end, rb.probabilities + begin));
    }
    CHECK(mismatches == 0);
}

/// A random garden: 2..5 x 2..4 cells, up to 3 obstacles, the paper's three flower kinds, 0..2 birds with random
/// regions, a random battery, actuation, failure and rain.
Scenario randomGarden(CounterRng& rng) {
    Scenario sc;
    sc.name = "random";
    sc.width = 2 + int(rng.below(4));
    sc.height = 2 + int(rng.below(3));
    auto randomCell = [&] {
        return Cell{int(rng.below(std::uint64_t(sc.width))), int(rng.below(std::uint64_t(sc.height)))};
    };
    sc.beeStart = randomCell();
    for (int k = int(rng.below(4)); k-- > 0;) {
        const Cell c = randomCell();
        if (!(c == sc.beeStart) && !sc.isObstacle(c)) sc.obstacles.push_back(c);
    }
    for (const char* kind : {"tulip", "daisy", "orchid"}) sc.flowers.push_back({kind, {randomCell()}});
    for (int b = int(rng.below(3)); b-- > 0;) {
        poplar::sim::Bird bird{randomCell(), {}};
        bird.region.push_back(bird.start);
        for (int k = int(rng.below(5)); k-- > 0;) {
            const Cell c = randomCell();
            if (!bird.roams(c)) bird.region.push_back(c);
        }
        sc.birds.push_back(bird);
    }
    sc.battery = int(rng.below(7));
    sc.intended = rng.below(2) == 0 ? 1.0 : 0.4 + 0.6 * rng.uniform();
    const std::uint64_t failure = rng.below(4);
    sc.failure = failure == 0 ? 0.0 : failure == 1 ? 1.0 : 0.1 * rng.uniform();
    sc.rainStart = {rng.uniform(), 1.0};
    sc.rainStop = {rng.below(2) == 0 ? 0.0 : rng.uniform(), 1.0};
    sc.preferences = kSource + "/scenarios/garden.pdfa.yaml";
    return sc;
}

/// The first policy's outcomes on the implicit product of `rows` and on the stored product agree within 1e-12,
/// with the same sizes; 1 and 2 threads give bit-identical results.
void checkPlans(const GardenRows& rows, const GardenMdp& garden, const poplar::planner::Pdfa& pdfa) {
    poplar::planner::PlanRequest request;
    request.weights = {std::vector<double>(pdfa.numClasses(), 1.0 / double(pdfa.numClasses())),
                       std::vector<double>(pdfa.numClasses(), 0.0)};
    request.weights[1][0] = 1.0;
    const poplar::planner::Plan stored = poplar::planner::makePlan(garden.mdp(), pdfa, request);
    std::vector<poplar::planner::Plan> implicit;
    for (std::size_t threads : {1, 2}) {
        request.productOptions.threads = request.solverOptions.threads = threads;
        implicit.push_back(poplar::planner::makePlan(rows, pdfa, request));
    }
    for (const poplar::planner::Plan& plan : implicit) {
        CHECK(plan.sizes.mdpStates == stored.sizes.mdpStates);
        CHECK(plan.sizes.mdpTransitions == stored.sizes.mdpTransitions);
        CHECK(plan.sizes.productStates == stored.sizes.productStates);
        CHECK(plan.sizes.productChoices == stored.sizes.productChoices);
        CHECK(plan.sizes.productTransitions == stored.sizes.productTransitions);
        for (std::size_t k = 0; k < request.weights.size(); ++k)
            for (std::size_t i = 0; i < stored.weighted[k].outcomes.size(); ++i) {
                CHECK(std::abs(plan.weighted[k].outcomes[i] - stored.weighted[k].outcomes[i]) < 1e-12);
                CHECK(std::abs(plan.weighted[k].value[i] - stored.weighted[k].value[i]) < 1e-12);
            }
    }
    for (std::size_t k = 0; k < request.weights.size(); ++k) {
        CHECK(implicit[0].weighted[k].outcomes == implicit[1].weighted[k].outcomes);
        CHECK(implicit[0].weighted[k].value == implicit[1].weighted[k].value);
    }
}

}  // namespace

TEST_CASE("GardenRows: the shipped acyclic scenarios' MDPs, row by row", "[rows]") {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kSource + "/scenarios")) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".yaml" && name.find(".pdfa.") == std::string::npos &&
            name.find(".prefs.") == std::string::npos && !markedSlow(entry.path()))
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    std::size_t checked = 0;
    for (const std::filesystem::path& file : files) {
        INFO(file.filename().string());
        const Scenario sc = poplar::sim::loadScenario(file.string());
        if (!GardenRows::supports(sc)) {
            CHECK(GardenRows(sc).levels() == nullptr);  // chargers: cycles
            continue;
        }
        const GardenRows rows(sc);
        if (rows.storedSize()->transitions > 4'000'000) continue;  // too large to store twice in a test
        checkSameMdp(rows, GardenMdp(sc));
        ++checked;
    }
    CHECK(checked >= 8);
}

TEST_CASE("GardenRows: random gardens with birds, obstacles and failures, row by row and planned", "[rows]") {
    const poplar::planner::Pdfa pdfa = poplar::planner::loadPreferences(kSource + "/scenarios/garden.pdfa.yaml");
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        CounterRng rng(seed, 17);
        const Scenario sc = randomGarden(rng);
        DYNAMIC_SECTION("seed " << seed) {
            const GardenRows rows(sc);
            const GardenMdp garden(sc);
            checkSameMdp(rows, garden);
            checkPlans(rows, garden, pdfa);
        }
    }
}

TEST_CASE("GardenRows: the paper's stochastic garden planned as on its stored product", "[rows]") {
    const Scenario sc = poplar::sim::loadScenario(kSource + "/scenarios/garden-stochastic.yaml");
    const GardenRows rows(sc);
    const GardenMdp garden(sc);
    checkPlans(rows, garden, poplar::planner::loadPreferences(sc.preferences));
}

TEST_CASE("GardenRows: a garden whose index would exceed the memory limit is refused before allocation", "[rows]") {
    Scenario sc = poplar::sim::loadScenario(kSource + "/scenarios/garden.yaml");
    sc.sourceFile = "g.yaml";
    sc.gardenLine = 2;
    CHECK_THROWS_AS(GardenRows(sc, 1000), poplar::base::LimitError);
    CHECK_THROWS_WITH(GardenRows(sc, 1000),
                      Catch::Matchers::Contains("g.yaml:2") && Catch::Matchers::Contains("--max-memory"));
}

TEST_CASE("GardenRows: discovery on 1, 2 and 3 threads numbers random gardens' states breadth-first", "[rows]") {
    for (std::uint64_t seed = 0; seed < 80; ++seed) {
        CounterRng rng(seed / 2, 17);
        Scenario sc = randomGarden(rng);
        // Every other garden starts rain with the least positive double: some products of probabilities round to
        // 0, and the rows leave those entries out.
        if (seed % 2 == 1) sc.rainStart[0] = std::numeric_limits<double>::denorm_min();
        DYNAMIC_SECTION("seed " << seed / 2 << (seed % 2 ? ", rain start 5e-324" : "")) {
            const GardenRows one(sc, UINT64_MAX, 1);
            checkBreadthFirst(one);
            for (std::size_t threads : {2, 3}) {
                INFO(threads << " threads");
                const GardenRows rows(sc, UINT64_MAX, threads);
                checkBreadthFirst(rows);
                checkSameStates(rows, one, 1);
                checkSameMdp(rows, GardenMdp(sc, UINT64_MAX, threads));
            }
        }
    }
}

TEST_CASE("GardenRows: discovery on 1, 2 and 3 threads numbers garden-16's states breadth-first", "[rows]") {
    const Scenario sc = poplar::sim::loadScenario(kSource + "/scenarios/garden-16.yaml");
    const GardenRows one(sc, UINT64_MAX, 1);
    checkBreadthFirst(one);
    for (std::size_t threads : {2, 3}) {
        INFO(threads << " threads");
        checkSameStates(GardenRows(sc, UINT64_MAX, threads), one, 101);
    }
}
