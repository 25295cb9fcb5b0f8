#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"

using poplar::planner::Label;
using poplar::planner::RowId;
using poplar::planner::SparseModel;
using poplar::planner::StateId;
using poplar::sim::Bird;
using poplar::sim::Cell;
using poplar::sim::GardenMdp;
using poplar::sim::GardenState;
using poplar::sim::Scenario;
using poplar::sim::Weather;

namespace {

const std::string kSource = POPLAR_SOURCE_DIR;

Scenario scenario(const std::string& relative) { return poplar::sim::loadScenario(kSource + "/" + relative); }

/// Σ over rows of the number of distinct successors with positive probability (the spec's counting).
std::size_t countTransitions(const SparseModel& m) {
    std::size_t total = 0;
    for (RowId r = 0; r < m.numRows(); ++r) {
        std::set<StateId> distinct;
        for (std::size_t i = 0; i < m.successors(r).size(); ++i)
            if (m.probabilities(r)[i] > 0) distinct.insert(m.successors(r)[i]);
        total += distinct.size();
    }
    return total;
}

/// The successor distribution of state s under the action named `action` ("" if s lacks that action).
std::map<StateId, double> row(const GardenMdp& g, StateId s, const std::string& action) {
    const SparseModel& m = g.mdp().model();
    std::map<StateId, double> out;
    for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
        if (m.actionName(r) == action)
            for (std::size_t i = 0; i < m.successors(r).size(); ++i) out[m.successors(r)[i]] += m.probabilities(r)[i];
    return out;
}

std::vector<std::string> actionsOf(const GardenMdp& g, StateId s) {
    const SparseModel& m = g.mdp().model();
    std::vector<std::string> out;
    for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) out.push_back(m.actionName(r));
    return out;
}

StateId idOf(const GardenMdp& g, const GardenState& s) {
    const auto id = g.find(s);
    REQUIRE(id.has_value());
    return *id;
}

GardenState gs(Cell bee, Cell bird, bool raining, int count, int battery) {
    return GardenState{bee, {bird}, Weather{raining, count}, battery};
}

// ---------------------------------------------------------------------------------------------------------------
// A deliberately simple, independent enumerator of the spec: recursive, map-based, recomputing everything.

using BfCell = std::pair<int, int>;
// bee, birds (in file order), raining, count, battery
using BfState = std::tuple<BfCell, std::vector<BfCell>, bool, int, int>;
const BfState kBfTerminal{{-1, -1}, {}, false, -1, -1};
using BfDist = std::map<BfState, double>;

struct BruteForce {
    const Scenario& sc;
    std::map<BfState, std::map<std::string, BfDist>> rows;  // reachable non-terminal state -> action -> successors
    std::map<BfState, Label> labels;

    bool inGrid(int x, int y) const { return x >= 0 && x < sc.width && y >= 0 && y < sc.height; }
    // The bee may be in a cell inside the grid that is no obstacle.
    bool open(int x, int y) const {
        for (Cell c : sc.obstacles)
            if (c.x == x && c.y == y) return false;
        return inGrid(x, y);
    }

    // The bee's cell distribution for a move (dx, dy): each compass direction d gets p if it is the intended
    // one, (1 - p) / 3 if it is perpendicular, 0 if opposite; staying gets (1 - p) / 3; walls and obstacles keep
    // the bee.
    std::map<std::pair<int, int>, double> beeMoves(int x, int y, int dx, int dy) const {
        std::map<std::pair<int, int>, double> out;
        if (dx == 0 && dy == 0) return {{{x, y}, 1.0}};
        const int dirs[4][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}};
        for (const auto& d : dirs) {
            double p = 0;
            if (d[0] == dx && d[1] == dy)
                p = sc.intended;
            else if (d[0] * dx + d[1] * dy == 0)
                p = (1 - sc.intended) / 3;
            const int nx = open(x + d[0], y + d[1]) ? x + d[0] : x;
            const int ny = open(x + d[0], y + d[1]) ? y + d[1] : y;
            out[{nx, ny}] += p;
        }
        out[{x, y}] += (1 - sc.intended) / 3;
        return out;
    }

    // Bird b: uniform over its region's cells at Manhattan distance <= 1.
    std::vector<BfCell> birdMoves(std::size_t b, BfCell at) const {
        std::vector<BfCell> out;
        for (Cell c : sc.birds[b].region)
            if (std::abs(c.x - at.first) + std::abs(c.y - at.second) <= 1) out.emplace_back(c.x, c.y);
        return out;
    }

    // All birds at once, each independently: every combination with the product of the birds' probabilities.
    std::map<std::vector<BfCell>, double> allBirdMoves(const std::vector<BfCell>& birds) const {
        std::map<std::vector<BfCell>, double> out{{{}, 1.0}};
        for (std::size_t b = 0; b < birds.size(); ++b) {
            std::map<std::vector<BfCell>, double> next;
            const auto moves = birdMoves(b, birds[b]);
            for (const auto& [prefix, p] : out)
                for (const BfCell& m : moves) {
                    std::vector<BfCell> longer = prefix;
                    longer.push_back(m);
                    next[longer] += p / double(moves.size());
                }
            out = next;
        }
        return out;
    }

    // The weather: change with probability array[count], otherwise count + 1, capped at the last index.
    std::vector<std::tuple<bool, int, double>> weatherMoves(bool raining, int count) const {
        const std::vector<double>& a = raining ? sc.rainStop : sc.rainStart;
        const int next = count + 1 < int(a.size()) ? count + 1 : count;
        return {{!raining, 0, a[count]}, {raining, next, 1 - a[count]}};
    }

    void explore(const BfState& s) {
        if (rows.count(s)) return;
        auto& actions = rows[s];
        const auto [bee, birds, raining, count, battery] = s;
        const auto [bx, by] = bee;
        int flower = -1;
        for (std::size_t k = 0; k < sc.flowers.size(); ++k)
            for (Cell c : sc.flowers[k].cells)
                if (c.x == bx && c.y == by) flower = int(k);
        const bool birdOnBee = std::find(birds.begin(), birds.end(), bee) != birds.end();
        labels[s] = (!raining && !birdOnBee && flower >= 0) ? Label{1} << flower : 0;

        actions["stop"] = {{kBfTerminal, 1.0}};
        // Every other action: a bee move (dx, dy), or a charge (the bee stays, the battery is full again).
        struct Step {
            int dx = 0, dy = 0;
            bool charge = false;
        };
        std::map<std::string, Step> steps;
        if (battery > 0) steps["T"] = {};
        if (battery > 0 && !birdOnBee) {
            steps["N"] = {0, 1};
            steps["S"] = {0, -1};
            steps["E"] = {1, 0};
            steps["W"] = {-1, 0};
        }
        const bool onCharger = std::find(sc.chargers.begin(), sc.chargers.end(), Cell{bx, by}) != sc.chargers.end();
        if (onCharger && (battery == 0 || battery < sc.battery)) steps["C"] = {0, 0, true};
        for (const auto& [name, step] : steps) {
            BfDist dist;
            const int next = step.charge ? sc.battery : battery - 1;
            for (const auto& [to, pb] : beeMoves(bx, by, step.dx, step.dy))
                for (const auto& [flock, pf] : allBirdMoves(birds))
                    for (const auto& [r, c, pw] : weatherMoves(raining, count)) {
                        const double p = pb * pf * pw * (1 - sc.failure);  // the step does not fail
                        if (p > 0) dist[{to, flock, r, c, next}] += p;
                    }
            if (sc.failure > 0) dist[kBfTerminal] += sc.failure;  // it fails: the run ends
            actions[name] = dist;
        }
        for (const auto& [name, dist] : std::map<std::string, BfDist>(actions))
            for (const auto& [t, p] : dist)
                if (t != kBfTerminal) explore(t);
    }
};

std::vector<BfCell> toBf(const std::vector<Cell>& cells) {
    std::vector<BfCell> out;
    for (Cell c : cells) out.emplace_back(c.x, c.y);
    return out;
}

BfState toBf(const GardenState& s) {
    return {{s.bee.x, s.bee.y}, toBf(s.birds), s.weather.raining, s.weather.count, s.battery};
}

/// Compares the builder's MDP with the brute-force enumeration, state by state and row by row.
void crossCheck(const Scenario& sc) {
    const GardenMdp g(sc);
    BruteForce bf{sc, {}, {}};
    const BfState start{{sc.beeStart.x, sc.beeStart.y}, toBf(sc.birdStarts()), false, 0, sc.battery};
    bf.explore(start);

    const auto& mdp = g.mdp();
    const SparseModel& m = mdp.model();
    REQUIRE(mdp.numStates() == bf.rows.size() + 1);
    CHECK(toBf(g.state(mdp.initial())) == start);
    std::set<BfState> seen;
    for (StateId s = 0; s < mdp.numStates(); ++s) {
        if (s == mdp.terminal()) continue;
        const BfState key = toBf(g.state(s));
        REQUIRE(bf.rows.count(key) == 1);
        REQUIRE(seen.insert(key).second);
        CHECK(mdp.label(s) == bf.labels.at(key));
        const auto& expected = bf.rows.at(key);
        REQUIRE(m.numChoices(s) == expected.size());
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            REQUIRE(expected.count(m.actionName(r)) == 1);
            const BfDist& want = expected.at(m.actionName(r));
            BfDist got;
            for (std::size_t i = 0; i < m.successors(r).size(); ++i) {
                const StateId t = m.successors(r)[i];
                got[t == mdp.terminal() ? kBfTerminal : toBf(g.state(t))] += m.probabilities(r)[i];
            }
            REQUIRE(got.size() == want.size());
            REQUIRE(m.successors(r).size() == want.size());  // no duplicate successors in a row
            for (const auto& [t, p] : want) {
                REQUIRE(got.count(t) == 1);
                CHECK(got.at(t) == Approx(p).margin(1e-12));
            }
        }
    }
}

}  // namespace

TEST_CASE("the garden MDP has the paper's sizes", "[garden]") {
    const GardenMdp det(scenario("scenarios/garden.yaml"));
    CHECK(det.mdp().numStates() == 10460);
    CHECK(countTransitions(det.mdp().model()) == 280643);
    CHECK(det.mdp().model().numTransitions() == 280643);

    const GardenMdp sto(scenario("scenarios/garden-stochastic.yaml"));
    CHECK(sto.mdp().numStates() == 10460);
    CHECK(countTransitions(sto.mdp().model()) == 779396);
    CHECK(sto.mdp().model().numTransitions() == 779396);
}

TEST_CASE("the garden MDP is counted before it is allocated and refused above the memory limit", "[garden]") {
    const Scenario sc = scenario("scenarios/garden.yaml");
    const GardenMdp built(sc);
    const SparseModel& m = built.mdp().model();
    // The spec's sizes (above), so the count that the limit is checked against is the built model's.
    const std::uint64_t bytes = GardenMdp::estimateBytes(10460, m.numRows(), 280643);
    CHECK(GardenMdp(sc, bytes).mdp().numStates() == 10460);
    try {
        GardenMdp tooSmall(sc, bytes - 1);
        FAIL("no LimitError");
    } catch (const poplar::base::LimitError& e) {
        CHECK(e.where().file == sc.sourceFile);
        CHECK(e.where().line == sc.gardenLine);
        CHECK(sc.gardenLine == 5);  // the garden: mapping starts at line 5 of garden.yaml (its first key)
        CHECK_THAT(e.what(), Catch::Contains("the garden MDP would have 10460 states, " + std::to_string(m.numRows()) +
                                             " choices and 280643 transitions"));
    }
}

TEST_CASE("garden states are numbered breadth-first with s_bot last", "[garden]") {
    const GardenMdp g(scenario("scenarios/garden.yaml"));
    const auto& mdp = g.mdp();
    const StateId n = mdp.numStates();
    CHECK(mdp.initial() == 0);
    CHECK(mdp.terminal() == n - 1);
    CHECK(mdp.stateName(n - 1) == "s_bot");
    CHECK(mdp.model().numChoices(n - 1) == 0);
    // Every step costs one battery unit, so breadth-first depth is 12 - battery: batteries never increase.
    for (StateId s = 1; s + 1 < n; ++s) REQUIRE(g.state(s).battery <= g.state(s - 1).battery);
    // find() inverts state().
    for (StateId s = 0; s + 1 < n; ++s) REQUIRE(g.find(g.state(s)) == s);
    CHECK_FALSE(g.find(gs({4, 3}, {3, 1}, false, 0, 12)).has_value());  // in range, unreachable
    CHECK_FALSE(g.find(gs({0, 0}, {0, 0}, false, 0, 11)).has_value());  // bird outside its region
    CHECK_FALSE(g.find(gs({5, 0}, {3, 1}, false, 0, 11)).has_value());  // bee outside the grid
    CHECK_FALSE(g.find(gs({0, 0}, {3, 1}, false, 5, 11)).has_value());  // no D5
    CHECK_FALSE(g.find(gs({0, 0}, {3, 1}, false, 0, 13)).has_value());  // battery above the start
}

TEST_CASE("the garden's start state, labels and names", "[garden]") {
    const Scenario sc = scenario("scenarios/garden.yaml");
    const GardenMdp g(sc);
    const auto& mdp = g.mdp();
    CHECK(mdp.propositions() == std::vector<std::string>{"tulip", "orchid", "daisy"});
    CHECK(g.state(0) == gs({0, 0}, {3, 1}, false, 0, 12));
    CHECK(mdp.stateName(0) == "bee(0,0) bird(3,1) D0 b12");
    CHECK(mdp.label(0) == 0);  // no flower at (0, 0)
    CHECK(GardenMdp::nameOf(gs({4, 3}, {2, 0}, true, 3, 1)) == "bee(4,3) bird(2,0) R3 b1");

    // Bits follow file order: tulip 0, orchid 1, daisy 2.
    CHECK(GardenMdp::labelOf(sc, gs({4, 3}, {3, 1}, false, 2, 5)) == 1);
    CHECK(GardenMdp::labelOf(sc, gs({1, 1}, {3, 1}, false, 0, 5)) == 2);
    CHECK(GardenMdp::labelOf(sc, gs({0, 2}, {3, 1}, false, 4, 5)) == 4);
    CHECK(GardenMdp::labelOf(sc, gs({0, 2}, {3, 1}, true, 0, 5)) == 0);   // raining
    CHECK(GardenMdp::labelOf(sc, gs({2, 2}, {3, 1}, false, 0, 5)) == 0);  // no flower
    // A reachable flower state carries its label: the daisy at (0, 2) two steps north, dry twice (0.8 * 0.6).
    const StateId daisy = idOf(g, gs({0, 2}, {3, 1}, false, 2, 10));
    CHECK(mdp.label(daisy) == 4);

    // The bird on the flower hides it (2 x 2 test garden: the lily at (1, 1) is in the bird's region).
    const Scenario small = scenario("tests/data/scenarios/small-2x2.yaml");
    CHECK(GardenMdp::labelOf(small, gs({1, 1}, {1, 0}, false, 0, 3)) == 2);
    CHECK(GardenMdp::labelOf(small, gs({1, 1}, {1, 1}, false, 0, 3)) == 0);
    CHECK(GardenMdp::labelOf(small, gs({1, 0}, {1, 1}, false, 6, 3)) == 1);  // rose, second cell
}

TEST_CASE("hand-checked garden transitions", "[garden]") {
    SECTION("stochastic start state, action E") {
        const GardenMdp g(scenario("scenarios/garden-stochastic.yaml"));
        CHECK(actionsOf(g, 0) == std::vector<std::string>{"N", "S", "E", "W", "T", "stop"});
        // Bee at (0, 0) moving E: (1, 0) w.p. 0.7; N (perpendicular) to (0, 1) w.p. 0.1; S hits the wall and
        // stays, 0.1, plus staying 0.1, so (0, 0) w.p. 0.2. Bird at (3, 1): stays or moves to (2, 1), (4, 1),
        // (3, 0) — (3, 2) is outside its region — 1/4 each. Weather D0: R0 w.p. 0.2, D1 w.p. 0.8.
        // So 3 * 4 * 2 = 24 successors, all with battery 11, e.g.
        //   bee(1,0) bird(2,1) D1: 0.7 * 0.25 * 0.8 = 0.14
        //   bee(0,0) bird(3,0) R0: 0.2 * 0.25 * 0.2 = 0.01
        //   bee(0,1) bird(4,1) D1: 0.1 * 0.25 * 0.8 = 0.02
        //   bee(1,0) bird(3,1) R0: 0.7 * 0.25 * 0.2 = 0.035
        const auto e = row(g, 0, "E");
        CHECK(e.size() == 24);
        CHECK(e.at(idOf(g, gs({1, 0}, {2, 1}, false, 1, 11))) == Approx(0.14));
        CHECK(e.at(idOf(g, gs({0, 0}, {3, 0}, true, 0, 11))) == Approx(0.01));
        CHECK(e.at(idOf(g, gs({0, 1}, {4, 1}, false, 1, 11))) == Approx(0.02));
        CHECK(e.at(idOf(g, gs({1, 0}, {3, 1}, true, 0, 11))) == Approx(0.035));
        double sum = 0;
        for (const auto& [t, p] : e) {
            CHECK(g.state(t).bee != Cell{1, 1});  // no diagonal move
            CHECK(g.state(t).battery == 11);
            sum += p;
        }
        CHECK(sum == Approx(1.0));
        CHECK(row(g, 0, "stop") == std::map<StateId, double>{{g.mdp().terminal(), 1.0}});
    }
    SECTION("deterministic start state, action W into the wall") {
        const GardenMdp g(scenario("scenarios/garden.yaml"));
        // The bee stays at (0, 0); 4 bird cells x 2 weathers: 0.25 * 0.8 = 0.2 (D1) and 0.25 * 0.2 = 0.05 (R0).
        const auto w = row(g, 0, "W");
        CHECK(w.size() == 8);
        for (Cell bird : {Cell{3, 1}, Cell{2, 1}, Cell{4, 1}, Cell{3, 0}}) {
            CHECK(w.at(idOf(g, gs({0, 0}, bird, false, 1, 11))) == Approx(0.2));
            CHECK(w.at(idOf(g, gs({0, 0}, bird, true, 0, 11))) == Approx(0.05));
        }
    }
    SECTION("deterministic, the bee hides under the bird") {
        const GardenMdp g(scenario("scenarios/garden.yaml"));
        // Reached by E, E while the bird goes to (2, 0) and it stays dry twice.
        const StateId hidden = idOf(g, gs({2, 0}, {2, 0}, false, 2, 10));
        CHECK(actionsOf(g, hidden) == std::vector<std::string>{"T", "stop"});
        CHECK(g.mdp().label(hidden) == 0);
        // T: the bee stays; the bird at the corner (2, 0) stays or goes to (3, 0) or (2, 1), 1/3 each; from D2
        // rain starts w.p. 0.6, else D3 (0.4): 1/3 * 0.6 = 0.2 and 1/3 * 0.4 = 0.1333.
        const auto t = row(g, hidden, "T");
        CHECK(t.size() == 6);
        for (Cell bird : {Cell{2, 0}, Cell{3, 0}, Cell{2, 1}}) {
            CHECK(t.at(idOf(g, gs({2, 0}, bird, true, 0, 9))) == Approx(0.2));
            CHECK(t.at(idOf(g, gs({2, 0}, bird, false, 3, 9))) == Approx(0.4 / 3));
        }
    }
    SECTION("two birds: each moves on its own, and either one hides the bee and the flower") {
        const Scenario sc = scenario("tests/data/scenarios/small-two-birds.yaml");
        const GardenMdp g(sc);
        CHECK(g.mdp().stateName(0) == "bee(0,0) bird(2,2) bird(1,0) D0 b4");
        // The start: the bee at (0, 0); the first bird at (2, 2) stays or goes to (2, 1) or (1, 2), 1/3 each; the
        // second at (1, 0) stays or goes to (1, 1), 1/2 each; D0 -> R0 with 0.5. T: 3 x 2 x 2 successors of 1/12.
        const auto t = row(g, 0, "T");
        CHECK(t.size() == 12);
        for (const auto& [id, p] : t) CHECK(p == Approx(1.0 / 12));
        const GardenState both{{0, 0}, {{1, 2}, {1, 1}}, {true, 0}, 3};
        CHECK(t.at(idOf(g, both)) == Approx(1.0 / 12));
        // E takes the bee to (1, 0) under the second bird when it stays: there the bee hides, and the rose at
        // (1, 0) is not seen; when only the first bird is elsewhere and the second moved on, it is.
        const StateId under = idOf(g, GardenState{{1, 0}, {{2, 2}, {1, 0}}, {false, 1}, 3});
        CHECK(actionsOf(g, under) == std::vector<std::string>{"T", "stop"});
        CHECK(g.mdp().label(under) == 0);
        const StateId seen = idOf(g, GardenState{{1, 0}, {{2, 1}, {1, 1}}, {false, 1}, 3});
        CHECK(actionsOf(g, seen) == std::vector<std::string>{"N", "S", "E", "W", "T", "stop"});
        CHECK(g.mdp().label(seen) == 1);
        // find() wants one cell per bird, each in its own region.
        CHECK_FALSE(g.find(GardenState{{1, 0}, {{2, 1}}, {false, 1}, 3}).has_value());
        CHECK_FALSE(g.find(GardenState{{1, 0}, {{1, 1}, {2, 1}}, {false, 1}, 3}).has_value());
    }
    SECTION("chargers: C refills the battery where the bee stays, before stop; every step may fail") {
        const GardenMdp g(scenario("tests/data/scenarios/small-charger.yaml"));
        const auto& names = g.mdp().model().actionNames();
        CHECK(names == std::vector<std::string>{"N", "S", "E", "W", "T", "stop", "C"});
        // The start (0, 0) is a charger, but the battery is full: no C.
        CHECK(actionsOf(g, 0) == std::vector<std::string>{"N", "S", "E", "W", "T", "stop"});
        // T: the bee stays, the bird at (2, 1) stays or goes to (2, 0), 1/2 each; D0 -> R0 with 0.4; all times
        // 0.9, and the step fails (s_bot) with 0.1.
        const auto t = row(g, 0, "T");
        CHECK(t.size() == 2 * 2 + 1);
        CHECK(t.at(g.mdp().terminal()) == Approx(0.1));
        CHECK(t.at(idOf(g, gs({0, 0}, {2, 0}, true, 0, 2))) == Approx(0.9 * 0.5 * 0.4));
        // Below full on a charger: C comes before stop and refills the battery to 3.
        const StateId low = idOf(g, gs({0, 0}, {2, 1}, false, 0, 2));
        CHECK(actionsOf(g, low) == std::vector<std::string>{"N", "S", "E", "W", "T", "C", "stop"});
        const auto c = row(g, low, "C");
        CHECK(c.size() == 5);
        CHECK(c.at(g.mdp().terminal()) == Approx(0.1));
        for (const auto& [id, p] : c)
            if (id != g.mdp().terminal()) CHECK((g.state(id).bee == Cell{0, 0} && g.state(id).battery == 3));
        // Hiding on a charger: T, C, stop. An empty battery on a charger: C and stop; elsewhere only stop.
        const StateId hidden = idOf(g, gs({2, 1}, {2, 1}, false, 0, 1));
        CHECK(actionsOf(g, hidden) == std::vector<std::string>{"T", "C", "stop"});
        const StateId empty = idOf(g, gs({2, 1}, {2, 0}, false, 0, 0));
        CHECK(actionsOf(g, empty) == std::vector<std::string>{"C", "stop"});
        CHECK(actionsOf(g, idOf(g, gs({1, 0}, {2, 0}, false, 0, 0))) == std::vector<std::string>{"stop"});
        // Without chargers the actions stay the paper's six.
        CHECK(GardenMdp(scenario("scenarios/garden.yaml")).mdp().model().actionNames().size() == 6);
    }
    SECTION("obstacles: a move into one leaves the bee where it is, like a move off the grid") {
        const GardenMdp g(scenario("tests/data/scenarios/small-obstacles.yaml"));
        // Bee at (0, 0) moving N: (0, 1) with 0.6; E (perpendicular) to (1, 0) with 0.4 / 3; W off the grid and
        // staying keep it at (0, 0): 0.8 / 3. From (0, 1), E runs into the obstacle (1, 1) and the N slip into
        // (0, 2): the bee stays with 0.6 + 0.4 / 3 + 0.4 / 3 = 13 / 15 and reaches (0, 0) with the S slip, 2 / 15.
        // The bird at (2, 0) stays or goes to (2, 1), 1/2 each; from D0 rain starts with 0.3.
        const auto n = row(g, 0, "N");
        CHECK(n.size() == 3 * 2 * 2);
        CHECK(n.at(idOf(g, gs({0, 1}, {2, 1}, false, 1, 6))) == Approx(0.6 * 0.5 * 0.7));
        CHECK(n.at(idOf(g, gs({1, 0}, {2, 0}, true, 0, 6))) == Approx(0.4 / 3 * 0.5 * 0.3));
        CHECK(n.at(idOf(g, gs({0, 0}, {2, 0}, false, 1, 6))) == Approx(0.8 / 3 * 0.5 * 0.7));
        const StateId up = idOf(g, gs({0, 1}, {2, 0}, false, 1, 6));
        const auto blocked = row(g, up, "E");
        double stays = 0, south = 0;
        for (const auto& [t, p] : blocked) {
            const Cell bee = g.state(t).bee;
            CHECK((bee == Cell{0, 1} || bee == Cell{0, 0}));
            (bee == Cell{0, 1} ? stays : south) += p;
        }
        CHECK(stays == Approx(13.0 / 15));
        CHECK(south == Approx(2.0 / 15));
        // No reachable state has the bee in an obstacle.
        for (StateId s = 0; s + 1 < g.mdp().numStates(); ++s) {
            REQUIRE(g.state(s).bee != Cell{1, 1});
            REQUIRE(g.state(s).bee != Cell{0, 2});
        }
    }
    SECTION("D4 always turns to rain, R4 always back to dry; an empty battery only stops") {
        const GardenMdp g(scenario("scenarios/garden.yaml"));
        const auto& mdp = g.mdp();
        std::size_t empty = 0;
        for (StateId s = 0; s + 1 < mdp.numStates(); ++s) {
            const GardenState& st = g.state(s);
            if (st.battery == 0) {
                ++empty;
                REQUIRE(actionsOf(g, s) == std::vector<std::string>{"stop"});
                continue;
            }
            if (st.weather.count != 4) continue;
            for (const auto& [t, p] : row(g, s, "T")) REQUIRE(g.state(t).weather == Weather{!st.weather.raining, 0});
        }
        CHECK(empty > 0);
    }
}

TEST_CASE("garden MDP equals a brute-force enumeration of the spec", "[garden]") {
    SECTION("deterministic garden") { crossCheck(scenario("scenarios/garden.yaml")); }
    SECTION("stochastic garden") { crossCheck(scenario("scenarios/garden-stochastic.yaml")); }
    SECTION("2 x 2 garden with long rain arrays") { crossCheck(scenario("tests/data/scenarios/small-2x2.yaml")); }
    SECTION("3 x 3 garden with two birds") { crossCheck(scenario("tests/data/scenarios/small-two-birds.yaml")); }
    SECTION("3 x 3 garden with two birds, deterministic bee, and without birds") {
        Scenario sc = scenario("tests/data/scenarios/small-two-birds.yaml");
        sc.intended = 1;
        crossCheck(sc);
        sc.birds.clear();
        crossCheck(sc);
    }
    SECTION("3 x 2 garden with chargers, failures and an obstacle") {
        crossCheck(scenario("tests/data/scenarios/small-charger.yaml"));
    }
    SECTION("3 x 2 garden with chargers: no failures, every step fails, a deterministic bee, an empty battery") {
        Scenario sc = scenario("tests/data/scenarios/small-charger.yaml");
        sc.failure = 0;
        crossCheck(sc);
        sc.failure = 1;
        crossCheck(sc);
        sc.failure = 0.25;
        sc.intended = 1;
        crossCheck(sc);
        sc.battery = 0;  // C restores the battery to 0: a state whose only actions are C and stop
        crossCheck(sc);
    }
    SECTION("3 x 3 garden with obstacles") { crossCheck(scenario("tests/data/scenarios/small-obstacles.yaml")); }
    SECTION("3 x 3 garden with obstacles, deterministic bee") {
        Scenario sc = scenario("tests/data/scenarios/small-obstacles.yaml");
        sc.intended = 1;
        crossCheck(sc);
    }
    SECTION("2 x 2 garden, the bee never moves as intended") {
        Scenario sc = scenario("tests/data/scenarios/small-2x2.yaml");
        sc.intended = 0;
        crossCheck(sc);
    }
}

TEST_CASE("garden MDP edge cases", "[garden]") {
    Scenario sc = scenario("tests/data/scenarios/small-2x2.yaml");
    SECTION("an empty battery: the start state and s_bot") {
        sc.battery = 0;
        const GardenMdp g(sc);
        CHECK(g.mdp().numStates() == 2);
        CHECK(g.mdp().model().numTransitions() == 1);
    }
    SECTION("one step of battery on a 1 x 1 garden: the bee starts hidden") {
        sc.width = sc.height = 1;
        sc.flowers = {{"rose", {{0, 0}}}};
        sc.beeStart = {0, 0};
        sc.birds = {{{0, 0}, {{0, 0}}}};
        sc.battery = 1;
        sc.rainStart = {0.5};
        const GardenMdp g(sc);
        // Start: T or stop. T leads to D0 (0.5, the counter stays at its last index) or R0 (0.5).
        CHECK(actionsOf(g, 0) == std::vector<std::string>{"T", "stop"});
        CHECK(g.mdp().label(0) == 0);  // hidden
        CHECK(g.mdp().numStates() == 4);
        CHECK(countTransitions(g.mdp().model()) == 2 + 1 + 1 + 1);
    }
    SECTION("every bird multiplies the dense index by its region's size") {
        sc.battery = 1000;  // 4 cells x 2 region cells x 10 weather values x 1001 battery levels: 80,080 keys
        CHECK(GardenMdp(sc).mdp().numStates() > 1);
        const Bird wide{{0, 0}, {{0, 0}, {1, 0}, {0, 1}, {1, 1}}};
        for (int birds = 1; birds < 8; ++birds) sc.birds.push_back(wide);  // x 4^7 = 16,384: 1.3e9 keys
        CHECK_THROWS_AS(GardenMdp(sc), poplar::base::LimitError);
    }
    SECTION("a state space too large for the dense index is a LimitError") {
        sc.width = sc.height = 64;
        sc.birds[0].region.clear();
        for (int x = 0; x < 64; ++x)
            for (int y = 0; y < 64; ++y) sc.birds[0].region.push_back({x, y});
        sc.battery = 1000;
        CHECK_THROWS_AS(GardenMdp(sc), poplar::base::LimitError);
    }
}
