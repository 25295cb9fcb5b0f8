// The scenario regression suite: the shipped scenarios' expectations against an independent expectimax over the
// garden semantics (docs/garden.md); perturbed copies (a flower cell, an expected number, a rain array)
// fail with messages naming file, line and check; --update rewrites only the expect section; bad expectations are
// InputErrors naming file, line and key; the JUnit and JSON outputs; which files a folder contributes.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "poplar/base/errors.h"
#include "poplar/garden/garden.h"
#include "poplar/garden/scenario.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/regression/expectations.h"
#include "poplar/regression/regression.h"
#include "poplar/regression/regression_report.h"
#include "poplar/regression/regression_update.h"
#include "regression_fixtures.h"

using namespace poplar;
using namespace poplar::eval;
using namespace poplar::test;
namespace fs = std::filesystem;

namespace {

ScenarioReport runFile(const std::string& file) {
    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    return compare(c, observe(c, {2}));
}

const CheckResult* findCheck(const ScenarioReport& r, const std::string& name) {
    for (const CheckResult& c : r.checks)
        if (c.name == name) return &c;
    return nullptr;
}

std::vector<std::string> failedChecks(const ScenarioReport& r) {
    std::vector<std::string> out;
    for (const CheckResult& c : r.checks)
        if (!c.passed) out.push_back(c.name);
    return out;
}

// ---- An independent expectimax over the garden semantics (docs/garden.md), with the paper's PDFA written out.

// The paper's automaton: q0 nothing yet; q1 only tulips; q3 daisy first; q5 orchid first; q2 and q4 absorb.
enum Flower { kNone, kTulip, kDaisy, kOrchid };
int nextQ(int q, Flower f) {
    if (f == kNone) return q;
    switch (q) {
        case 0:
            return f == kTulip ? 1 : f == kDaisy ? 3 : 5;
        case 1:
            return f == kTulip ? 1 : 2;
        case 3:
            return f == kDaisy ? 3 : 4;
        case 5:
            return f == kOrchid ? 5 : 4;
        default:
            return q;
    }
}
// Classes p1 = {q2}, p2 = {q4}, p3 = {q1}, p4 = {q0, q3, q5} (indices 0..3).
int classOfQ(int q) {
    static constexpr int kClass[6] = {3, 2, 0, 3, 1, 3};
    return kClass[q];
}
// The objectives of each stochastic order for the garden's classes (p1 > p2, p3 > p4), written out: entry [i][c]
// says whether class c is in objective i. Weak: {p1}, {p1, p2}, {p1, p3}, all. Weak-star (not c or worse): {},
// {p1, p3}, {p1, p2}, {p1, p2, p3}. Strong (every up-set): {p1}, {p1, p2}, {p1, p3}, all, {p1, p2, p3}, {}.
using ObjectiveSets = std::vector<std::array<bool, 4>>;
ObjectiveSets objectiveSets(planner::StochasticOrder order) {
    switch (order) {
        case planner::StochasticOrder::weak:
            return {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 0, 1, 0}, {1, 1, 1, 1}};
        case planner::StochasticOrder::weakStar:
            return {{0, 0, 0, 0}, {1, 0, 1, 0}, {1, 1, 0, 0}, {1, 1, 1, 0}};
        case planner::StochasticOrder::strong:
            return {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 0, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 0}, {0, 0, 0, 0}};
    }
    return {};
}

/// The optimal weighted value of a garden and the class distribution of the policy that picks, in every state, the
/// first action (N, S, E, W, T, stop) within 1e-12 of the best: the solver's tie rule for positive weights.
class GardenExpectimax {
  public:
    struct Result {
        double value = 0;
        std::array<double, 4> classes{};
    };

    GardenExpectimax(const sim::Scenario& s, std::vector<double> weights, ObjectiveSets sets)
        : s_(s), w_(std::move(weights)), sets_(std::move(sets)) {}

    Result solveFromStart() {
        State x{s_.beeStart.x, s_.beeStart.y, {}, 0, 0, s_.battery, 0};
        for (const sim::Bird& b : s_.birds) x.birds.push_back({b.start.x, b.start.y});
        x.q = nextQ(0, label(x.bx, x.by, x.birds, false));
        return solve(x);
    }

  private:
    struct State {
        int bx, by;                             // bee
        std::vector<std::array<int, 2>> birds;  // one cell per bird
        int raining, count, battery, q;
        // One byte per field (short enough for std::string's small-buffer storage: no allocation).
        std::string key() const {
            std::string k;
            const auto put = [&k](int v) {
                if (v < 0 || v > 255) throw std::logic_error("expectimax: a state field does not fit in a byte");
                k.push_back(static_cast<char>(v));
            };
            for (int v : {bx, by, raining, count, battery, q}) put(v);
            for (const auto& b : birds) put(b[0]), put(b[1]);
            return k;
        }
    };

    Flower label(int bx, int by, const std::vector<std::array<int, 2>>& birds, bool raining) const {
        const bool hidden = std::find(birds.begin(), birds.end(), std::array<int, 2>{bx, by}) != birds.end();
        if (raining || hidden) return kNone;
        for (const sim::FlowerKind& kind : s_.flowers)
            for (const sim::Cell& c : kind.cells)
                if (c == sim::Cell{bx, by})
                    return kind.name == "tulip" ? kTulip : kind.name == "daisy" ? kDaisy : kOrchid;
        return kNone;
    }
    // The bee may enter (x, y): inside the grid and no obstacle.
    bool open(int x, int y) const {
        const bool obstacle =
            std::find(s_.obstacles.begin(), s_.obstacles.end(), sim::Cell{x, y}) != s_.obstacles.end();
        return x >= 0 && y >= 0 && x < s_.width && y < s_.height && !obstacle;
    }

    double reward(int cls) const {
        double r = 0;
        for (std::size_t i = 0; i < sets_.size(); ++i) r += sets_[i][cls] ? w_[i] : 0.0;
        return r;
    }

    Result solve(const State& x) {
        const std::string key = x.key();
        if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
        Result stop;
        stop.classes[classOfQ(x.q)] = 1;
        stop.value = reward(classOfQ(x.q));
        std::vector<Result> options;  // in row order; stop last
        if (x.battery > 0) {
            const bool hidden =
                std::find(x.birds.begin(), x.birds.end(), std::array<int, 2>{x.bx, x.by}) != x.birds.end();
            static constexpr int kDx[5] = {0, 0, 1, -1, 0}, kDy[5] = {1, -1, 0, 0, 0};  // N S E W T
            for (int a = hidden ? 4 : 0; a < 5; ++a) options.push_back(step(x, kDx[a], kDy[a], a == 4));
        }
        options.push_back(stop);
        double best = -1;
        for (const Result& r : options) best = std::max(best, r.value);
        Result chosen;
        for (const Result& r : options)
            if (r.value >= best - 1e-12) {
                chosen = r;
                break;
            }
        memo_.emplace(key, chosen);
        return chosen;
    }

    /// Every joint move of the birds: each stays or moves to a 4-neighbour in its region, uniformly.
    std::vector<std::pair<std::vector<std::array<int, 2>>, double>> flock(const State& x) const {
        std::vector<std::pair<std::vector<std::array<int, 2>>, double>> out{{{}, 1.0}};
        for (std::size_t b = 0; b < x.birds.size(); ++b) {
            const auto [cx, cy] = x.birds[b];
            std::vector<std::array<int, 2>> moves{{cx, cy}};
            for (auto [mx, my] : {std::pair{0, 1}, std::pair{0, -1}, std::pair{1, 0}, std::pair{-1, 0}})
                if (s_.birds[b].roams({cx + mx, cy + my})) moves.push_back({cx + mx, cy + my});
            std::vector<std::pair<std::vector<std::array<int, 2>>, double>> next;
            for (const auto& [prefix, p] : out)
                for (const auto& m : moves) {
                    next.push_back({prefix, p / static_cast<double>(moves.size())});
                    next.back().first.push_back(m);
                }
            out = std::move(next);
        }
        return out;
    }

    /// The expected result of one move (dx, dy), or of staying.
    Result step(const State& x, int dx, int dy, bool stay) {
        // Bee: intended with p, each perpendicular and staying with (1 - p) / 3, off the grid or into an obstacle
        // = stay.
        std::vector<std::pair<std::array<int, 2>, double>> bee;
        if (stay) {
            bee.push_back({{x.bx, x.by}, 1.0});
        } else {
            const double p = s_.intended, q = (1 - p) / 3;
            for (auto [mx, my, pr] :
                 {std::tuple{dx, dy, p}, std::tuple{dy, dx, q}, std::tuple{-dy, -dx, q}, std::tuple{0, 0, q}}) {
                const bool ok = open(x.bx + mx, x.by + my);
                bee.push_back({{ok ? x.bx + mx : x.bx, ok ? x.by + my : x.by}, pr});
            }
        }
        // Weather: Dk -> R0 with start[k], else D(k+1); Rj -> D0 with stop[j], else R(j+1); saturating counters.
        const std::vector<double>& change = x.raining ? s_.rainStop : s_.rainStart;
        const int last = static_cast<int>(change.size()) - 1;
        const std::pair<std::array<int, 2>, double> weather[2] = {
            {{1 - x.raining, 0}, change[x.count]}, {{x.raining, std::min(x.count + 1, last)}, 1 - change[x.count]}};

        const auto birdMoves = flock(x);
        Result out;
        for (const auto& [b, pb] : bee)
            for (const auto& [birds, pf] : birdMoves)
                for (const auto& [wt, pw] : weather) {
                    const double pr = pb * pw * pf;
                    if (pr == 0) continue;
                    const Flower f = label(b[0], b[1], birds, wt[0] == 1);
                    const Result r = solve({b[0], b[1], birds, wt[0], wt[1], x.battery - 1, nextQ(x.q, f)});
                    out.value += pr * r.value;
                    for (int k = 0; k < 4; ++k) out.classes[k] += pr * r.classes[k];
                }
        return out;
    }

    const sim::Scenario& s_;
    std::vector<double> w_;
    ObjectiveSets sets_;
    std::unordered_map<std::string, Result> memo_;
};

// Every listed policy with positive weights of one scenario file: the optimal weighted value (sum_i w_i V_i from
// the file), the class distribution, and V as the sums of that distribution over the objectives of the entry's
// order. Returns how many policies it checked. The expectimax is exhaustive and acyclic: the scale gardens
// (garden-16, 1.6 M product states) are left to the stored product, against which the implicit one is checked
// (tests/solve, tests/product); a charger makes the garden cyclic: tests/garden/test_garden_cyclic.cpp checks those
// against a linear solve and value iteration. The scenario alone decides, before the case (and its MDP) is built.
std::size_t checkAgainstExpectimax(const std::string& file) {
    const sim::Scenario scenario = sim::loadScenario(file);
    if (scenario.width * scenario.height > 100 || !scenario.chargers.empty()) return 0;
    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    REQUIRE(c.hasSection);
    REQUIRE(c.pdfa.classNames() == std::vector<std::string>{"p1", "p2", "p3", "p4"});
    std::size_t checked = 0;
    for (const PolicyExpectation& p : c.expectations.policies) {
        const std::vector<double> w = p.normalisedWeights();
        if (std::any_of(w.begin(), w.end(), [](double x) { return x == 0; })) continue;  // tie pass: not here
        INFO(file << ", weights line " << p.line);
        const ObjectiveSets sets = objectiveSets(p.order.order);
        const GardenExpectimax::Result r = GardenExpectimax(scenario, w, sets).solveFromStart();
        REQUIRE(p.outcomes);
        REQUIRE(p.value);
        REQUIRE(p.value->entries.size() == sets.size());
        for (int k = 0; k < 4; ++k) CHECK(p.outcomes->entries[k].value == Approx(r.classes[k]).margin(1e-9));
        double weighted = 0;
        for (std::size_t i = 0; i < sets.size(); ++i) {
            double v = 0;
            for (int k = 0; k < 4; ++k) v += sets[i][k] ? r.classes[k] : 0.0;
            CHECK(p.value->entries[i].value == Approx(v).margin(1e-9));
            weighted += w[i] * p.value->entries[i].value;
        }
        CHECK(weighted == Approx(r.value).margin(1e-9));
        ++checked;
    }
    return checked;
}

// The two-bird garden, the most expensive one, is a test of its own, so that ctest runs it beside the others.
const char* const kTwoBirds = "garden-two-birds.yaml";

}  // namespace

TEST_CASE("Regression: the shipped expectations agree with an independent expectimax", "[regression]") {
    std::size_t checked = 0;
    for (const std::string& file : regressionFiles({repositoryPath("scenarios")}, kGardenFormat))
        if (fs::path(file).filename() != kTwoBirds) checked += checkAgainstExpectimax(file);
    // garden 4 (one strong, one weak-star), garden-stochastic, -windy, -mismatch 1 each, garden-tiny 1,
    // garden-large 3, garden-bird-flower 2, garden-hedge 2, garden-ltlf 1.
    CHECK(checked == 16);
}

TEST_CASE("Regression: the two-bird garden's expectations agree with an independent expectimax", "[regression]") {
    CHECK(checkAgainstExpectimax(repositoryPath("scenarios/") + kTwoBirds) == 2);
}

TEST_CASE("Regression: the folder scenarios/ holds the required scenarios and skips the PDFA and the preferences",
          "[regression]") {
    std::vector<std::string> names;
    for (const std::string& file : regressionFiles({repositoryPath("scenarios")}, kGardenFormat))
        names.push_back(fs::path(file).filename().string());
    CHECK(names == std::vector<std::string>{"garden-16.yaml", "garden-32.yaml", "garden-bird-flower.yaml",
                                            "garden-charger-windy.yaml", "garden-charger.yaml", "garden-hedge.yaml",
                                            "garden-large.yaml", "garden-ltlf.yaml", "garden-mismatch.yaml",
                                            "garden-stochastic.yaml", "garden-tiny.yaml", "garden-two-birds.yaml",
                                            "garden-windy.yaml", "garden-world.yaml", "garden.yaml"});
    // garden-32 alone is marked slow: the default run leaves it out, `--slow only` runs it alone.
    std::vector<std::string> slow;
    for (const RegressionFile& f :
         selectRegressionFiles({repositoryPath("scenarios")}, kGardenFormat, SlowScenarios::Only))
        if (f.skipped.empty()) slow.push_back(fs::path(f.file).filename().string());
    CHECK(slow == std::vector<std::string>{"garden-32.yaml"});
    // The windy gardens are expected to fail validation in the physics garden (and to pass on the model engine).
    for (const char* file : {"scenarios/garden-windy.yaml", "scenarios/garden-charger-windy.yaml"}) {
        const RegressionCase windy = loadRegressionCase(repositoryPath(file), kGardenFormat);
        bool physicsFails = false;
        for (const ValidationExpectation& v : windy.expectations.validations)
            physicsFails |= v.engine == "physics" && v.verdict == Verdict::Fail;
        CHECK(physicsFails);
    }

    CHECK_THROWS_WITH(regressionFiles({"/no/such/folder"}, kGardenFormat),
                      Catch::Contains("/no/such/folder: no such file or folder"));
    ScratchFolder empty;  // holds only the PDFA
    CHECK_THROWS_WITH(regressionFiles({empty.dir().string()}, kGardenFormat),
                      Catch::Contains("no scenario files in this folder"));
}

TEST_CASE("Regression: the tiny garden's hand-solved expectations hold", "[regression]") {
    // scenarios/garden-tiny.yaml: every number of its expect section is solved by hand in its comments.
    const ScenarioReport r = runFile(repositoryPath("scenarios/garden-tiny.yaml"));
    CHECK(r.checks.size() == 10);
    CHECK(failedChecks(r).empty());
}

TEST_CASE("Regression: perturbed copies fail with messages naming file, line and check", "[regression]") {
    const ScratchFolder scratch;
    const std::string garden = readFile(repositoryPath("scenarios/garden.yaml"));
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));

    SECTION("a flower moved: the tulip from (4, 3) to (3, 3)") {
        const std::string file =
            scratch.write("garden.yaml", replacedOnce(garden, "tulip: [[4, 3]]", "tulip: [[3, 3]]"));
        const ScenarioReport r = runFile(file);
        const std::vector<std::string> failed = failedChecks(r);
        // The MDP's structure does not depend on where the flowers are; the product and the values do.
        CHECK(findCheck(r, "expect.model.mdp_states")->passed);
        CHECK(findCheck(r, "expect.model.mdp_transitions")->passed);
        const CheckResult* outcomes = findCheck(r, "expect.policies[0].outcomes");
        REQUIRE(outcomes);
        CHECK_FALSE(outcomes->passed);
        const int line = outcomes->line;
        CHECK(outcomes->message.rfind(file + ":" + std::to_string(line) +
                                          ": expect.policies[0].outcomes: p1 expected "
                                          "0.24062985801718517, got ",
                                      0) == 0);
        // The line is the one of `outcomes:` in the file.
        std::istringstream lines(readFile(file));
        std::string text;
        for (int k = 0; k < line; ++k) std::getline(lines, text);
        CHECK(text.find("      outcomes: {p1: 0.24062985801718517") == 0);
    }
    SECTION("an expected number changed") {
        const std::string file =
            scratch.write("garden-tiny.yaml", replacedOnce(tiny, "    - weights: [1, 0, 0, 0]\n      value: {p1: 0.25,",
                                                           "    - weights: [1, 0, 0, 0]\n      value: {p1: 0.26,"));
        const ScenarioReport r = runFile(file);
        CHECK(failedChecks(r) == std::vector<std::string>{"expect.policies[1].value"});
        const CheckResult* c = findCheck(r, "expect.policies[1].value");
        CHECK(c->message == file + ":" + std::to_string(c->line) +
                                ": expect.policies[1].value: p1 expected 0.26, got 0.25 (|difference| "
                                "0.010000000000000009 > tolerance 1e-09)");
        CHECK(c->expected == nlohmann::json({0.26, 0.25, 1.0, 1.0}));
        CHECK(c->got == nlohmann::json({0.25, 0.25, 1.0, 1.0}));
    }
    SECTION("a rain array changed: rain starts with 0.75 instead of 0.5") {
        // By hand as in the file: the same policy (E: 1/4 x 5/8 + 3/4 x 1/2 = 17/32 beats staying first, 29/64);
        // p1 = dry twice = 1/16, p3 = 15/16; the model sizes do not change.
        const std::string file =
            scratch.write("garden-tiny.yaml", replacedOnce(tiny, "rain: {start: [0.5]", "rain: {start: [0.75]"));
        const ScenarioReport r = runFile(file);
        CHECK(failedChecks(r) == std::vector<std::string>{"expect.policies[0].value", "expect.policies[0].outcomes",
                                                          "expect.policies[1].value", "expect.policies[1].outcomes"});
        CHECK_THAT(findCheck(r, "expect.policies[0].outcomes")->message,
                   Catch::Contains("expect.policies[0].outcomes: p1 expected 0.25, got 0.0625") &&
                       Catch::Contains("p3 expected 0.75, got 0.9375"));
        const std::string table = regressionTable({r});
        CHECK_THAT(table, Catch::Contains("FAIL: 4 of 10 checks failed in 1 scenario file"));
        std::istringstream rows(table);
        std::string row;
        while (std::getline(rows, row) && row.find("expect.policies[0].outcomes") == std::string::npos) {
        }
        CHECK_THAT(row, Catch::StartsWith("garden-tiny  expect.policies[0].outcomes ") &&
                            Catch::Contains(" [0.25, 0, 0.75, 0] ") && Catch::Contains(" [0.0625, 0, 0.9375, 0] ") &&
                            Catch::EndsWith(" FAIL"));
    }
    SECTION("a verdict flipped") {
        const std::string file =
            scratch.write("garden-tiny.yaml", replacedOnce(tiny, "      verdict: PASS", "      verdict: FAIL"));
        const ScenarioReport r = runFile(file);
        CHECK(failedChecks(r) == std::vector<std::string>{"expect.validation[0].verdict"});
        CHECK_THAT(findCheck(r, "expect.validation[0].verdict")->message,
                   Catch::EndsWith("expect.validation[0].verdict: expected FAIL, got PASS (physics engine, seed 1, "
                                   "2000 rollouts per policy)"));
    }
}

TEST_CASE("Regression: --update rewrites only the expect section, and the rewrite passes", "[regression]") {
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string moved = replacedOnce(tiny, "rain: {start: [0.5]", "rain: {start: [0.75]");
    const std::size_t expectAt = moved.find("\nexpect:\n") + 1;
    const std::string file = scratch.write("garden-tiny.yaml", moved);

    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    const ExpectationsUpdate u = updateExpectations(c, observe(c));
    std::vector<std::string> changed;
    for (const ExpectationChange& ch : u.changes) changed.push_back(ch.key + ": " + ch.before + " -> " + ch.after);
    CHECK(changed ==
          std::vector<std::string>{
              "expect.policies[0].value.p1: 0.25 -> 0.0625", "expect.policies[0].value.p2: 0.25 -> 0.0625",
              "expect.policies[0].outcomes.p1: 0.25 -> 0.0625", "expect.policies[0].outcomes.p3: 0.75 -> 0.9375",
              "expect.policies[1].value.p1: 0.25 -> 0.0625", "expect.policies[1].value.p2: 0.25 -> 0.0625",
              "expect.policies[1].outcomes.p1: 0.25 -> 0.0625", "expect.policies[1].outcomes.p3: 0.75 -> 0.9375"});
    const std::string rewritten = withExpectSection(c.text, file, renderExpectSection(u.expectations));
    // Everything above `expect:` (the hand computation in the comments) is kept byte for byte, and the entries that
    // still hold keep their text (e.g. the front's epsilon written as 1e-6).
    CHECK(rewritten.substr(0, expectAt) == moved.substr(0, expectAt));
    CHECK_THAT(rewritten.substr(expectAt), Catch::Contains("value: {p1: 0.0625, p2: 0.0625, p3: 1, p4: 1}") &&
                                               Catch::Contains("outcomes: {p1: 0.0625, p2: 0, p3: 0.9375, p4: 0}") &&
                                               Catch::Contains("epsilon: 1e-6"));
    scratch.write("garden-tiny.yaml", rewritten);
    const RegressionCase again = loadRegressionCase(file, kGardenFormat);
    const Observed observed = observe(again);
    CHECK(compare(again, observed).failures() == 0);
    CHECK(updateExpectations(again, observed).changes.empty());

    SECTION("a file without expectations gets the sizes and the equal-weight policy appended") {
        const std::string bare = scratch.write("bare.yaml", moved.substr(0, expectAt));
        const RegressionCase b = loadRegressionCase(bare, kGardenFormat);
        CHECK_FALSE(b.hasSection);
        const Observed ob = observe(b);
        CHECK(failedChecks(compare(b, ob)) == std::vector<std::string>{"expect"});
        const ExpectationsUpdate ub = updateExpectations(b, ob);
        CHECK(ub.changes.size() == 12);  // four sizes, four values, four outcomes
        const std::string text = withExpectSection(b.text, bare, renderExpectSection(ub.expectations));
        CHECK(text.substr(0, expectAt) == moved.substr(0, expectAt));
        CHECK_THAT(text.substr(expectAt), Catch::StartsWith("expect:\n  model:\n    mdp_states: 16\n"));
        scratch.write("bare.yaml", text);
        CHECK(runFile(bare).failures() == 0);
    }
}

TEST_CASE("Regression: expect: may come first and --update keeps every other line with its comments", "[regression]") {
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string moved = replacedOnce(tiny, "rain: {start: [0.5]", "rain: {start: [0.75]");
    const std::size_t expectAt = moved.find("\nexpect:\n") + 1;
    // The section first (as a tool that sorts keys might leave it), between comments; the garden after it.
    const std::string before = "# expectations first\n";
    const std::string after = "\n# the garden follows\n\n" + moved.substr(0, expectAt);
    const std::string text = before + moved.substr(expectAt) + after;
    const std::string file = scratch.write("first.yaml", text);

    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    const Observed observed = observe(c);
    CHECK(failedChecks(compare(c, observed)) ==
          std::vector<std::string>{"expect.policies[0].value", "expect.policies[0].outcomes",
                                   "expect.policies[1].value", "expect.policies[1].outcomes"});
    const ExpectationsUpdate u = updateExpectations(c, observed);
    CHECK(u.changes.size() == 8);
    const std::string rewritten = withExpectSection(c.text, file, renderExpectSection(u.expectations));
    REQUIRE(rewritten.size() > before.size() + after.size());
    CHECK(rewritten.substr(0, before.size()) == before);
    CHECK(rewritten.substr(rewritten.size() - after.size()) == after);
    const std::string section = rewritten.substr(before.size(), rewritten.size() - before.size() - after.size());
    CHECK(section == renderExpectSection(u.expectations));
    CHECK_THAT(section, Catch::Contains("outcomes: {p1: 0.0625, p2: 0, p3: 0.9375, p4: 0}"));
    scratch.write("first.yaml", rewritten);
    CHECK(runFile(file).failures() == 0);

    SECTION("a section in the middle: the lines before and after it stay") {
        const std::size_t simAt = moved.find("\nsim: ") + 1;
        const std::string head = moved.substr(0, simAt), sim = moved.substr(simAt, expectAt - simAt);
        const std::string middle = scratch.write("middle.yaml", head + moved.substr(expectAt) + "# sim\n" + sim);
        const RegressionCase m = loadRegressionCase(middle, kGardenFormat);
        const ExpectationsUpdate um = updateExpectations(m, observe(m));
        CHECK(withExpectSection(m.text, middle, renderExpectSection(um.expectations)) ==
              head + renderExpectSection(um.expectations) + "# sim\n" + sim);
    }
}

TEST_CASE("Regression: bad expectations are InputErrors naming file, line and key", "[regression]") {
    const planner::Pdfa pdfa = planner::loadPdfa(repositoryPath("scenarios/garden.pdfa.yaml"));
    const std::string head = "name: x\n";  // line 1; `expect:` is line 2
    const auto error = [&](const std::string& section) {
        try {
            parseExpectations(head + section, "my.yaml", pdfa);
        } catch (const base::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(error("expect:\n  model: {mdp_states: 12, product_state: 3}\n") ==
          "my.yaml:3: expect.model.product_state: unknown key (expected one of: mdp_states, mdp_transitions, "
          "product_states, product_transitions)");
    CHECK(error("expect:\n  model:\n    mdp_states: -1\n") ==
          "my.yaml:4: expect.model.mdp_states: expected a non-negative integer, got '-1'");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1]\n      value: {p1: 1, p2: 1, p3: 1, p4: 1}\n") ==
          "my.yaml:4: expect.policies[0].weights: expected a list of 4 weights (one per objective of the weak order), "
          "got a sequence of 3");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      outcomes: {p1: 1, p2: 0, p3: 0, p5: 0}\n") ==
          "my.yaml:5: expect.policies[0].outcomes.p5: not a class of the preferences (classes: p1, p2, p3, p4)");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      outcomes: {p1: 1, p2: 0, p3: 0}\n") ==
          "my.yaml:5: expect.policies[0].outcomes.p4: missing: every class needs an entry");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      tolerance: -1e-9\n      value: {p1: 1, p2: "
                "1, p3: 1, p4: 1}\n") == "my.yaml:5: expect.policies[0].tolerance: must not be negative, got -1e-9");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n") ==
          "my.yaml:4: expect.policies[0]: needs `value` or `outcomes` (or both)");
    CHECK(error("expect:\n  policies:\n    - weights: [0, 0, 0, 0]\n      value: {p1: 1, p2: 1, p3: 1, p4: 1}\n") ==
          "my.yaml:4: expect.policies[0].weights: the weights must have a positive sum");
    CHECK(error("expect:\n  front: {epsilon: 0, vertices: 3}\n") ==
          "my.yaml:3: expect.front.epsilon: must be in (0, 1], got 0");
    CHECK(error("expect:\n  front: {epsilon: 1e-3}\n") == "my.yaml:3: expect.front.vertices: missing required key");
    CHECK(error("expect:\n  validation:\n    - {engine: physics, seed: 1, rollouts: 0, verdict: PASS}\n") ==
          "my.yaml:4: expect.validation[0].rollouts: must be between 1 and 100000000, got 0");
    CHECK(error("expect:\n  validation:\n    - {engine: box2d, seed: 1, rollouts: 10, verdict: PASS}\n") ==
          "my.yaml:4: expect.validation[0].engine: expected physics or model, got 'box2d'");
    CHECK(error("expect:\n  validation:\n    - {engine: model, seed: 1, rollouts: 10, verdict: pass}\n") ==
          "my.yaml:4: expect.validation[0].verdict: expected PASS or FAIL, got 'pass'");
    CHECK(error("expect:\n  validation:\n    - {engine: model, seed: \"1\", rollouts: 10, verdict: PASS}\n") ==
          "my.yaml:4: expect.validation[0].seed: expected a non-negative integer, got '1'");
    CHECK(error("expect:\n  model: {mdp_states: 3}\nsim: {}\n") == "no error");  // any position
    CHECK(error("expect:\n  model: {mdp_states: 3}\n  policies: [{weights: [1, 1, 1, 1]}]\nsim: {}\n") ==
          "my.yaml:4: expect.policies[0]: needs `value` or `outcomes` (or both)");
    CHECK(error("expect:\n") ==
          "my.yaml:2: expect: expected a mapping with at least one of model, policies, front, validation");
    CHECK(error("expect:\n  mode1: {}\n") ==
          "my.yaml:3: expect.mode1: unknown key (expected one of: slow, model, policies, front, validation)");
    CHECK(error("expect:\n  model: {mdp_states: 3}\n") == "no error");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      order: strongest\n      outcomes: {}\n") ==
          "my.yaml:5: expect.policies[0].order: expected weak or weak-star or strong, got 'strongest'");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      order: strong\n      outcomes: {}\n") ==
          "my.yaml:4: expect.policies[0].weights: expected a list of 6 weights (one per objective of the strong "
          "order), got a sequence of 4");
    CHECK(error("expect:\n  policies:\n    - weights: [1, 1, 1, 1, 1, 1]\n      order: strong\n      value: {p1: "
                "1}\n") ==
          "my.yaml:6: expect.policies[0].value.p1: not an objective of the strong order (objectives: up(p1), up(p2), "
          "up(p3), up(p4), up{p2,p3}, up{})");
    CHECK(error("expect:\n  validation:\n    - {engine: model, order: strong, seed: 1, rollouts: 10, weights: [[1, "
                "1]], verdict: PASS}\n") ==
          "my.yaml:4: expect.validation[0].weights[0]: expected a list of 6 weights (one per objective of the strong "
          "order), got a sequence of 2");
    // Entries without an order take the section's (the scenario's `order:` or `regress --order`).
    CHECK_THROWS_WITH(parseExpectations(head + "expect:\n  policies:\n    - weights: [1, 1, 1, 1]\n      value: "
                                               "{p1: 1, p2: 1, p3: 1, p4: 1}\n",
                                        "my.yaml", pdfa, planner::StochasticOrder::weakStar),
                      "my.yaml:5: expect.policies[0].value.p1: not an objective of the weak-star order (objectives: "
                      "not-down(p1), not-down(p2), not-down(p3), not-down(p4))");

    // Through the whole loader: a bad expectation in a scenario file names that file.
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string file = scratch.write("t.yaml", replacedOnce(tiny, "      verdict: PASS", "      verdict: MAYBE"));
    CHECK_THROWS_WITH(
        loadRegressionCase(file, kGardenFormat),
        Catch::StartsWith(file + ":") && Catch::Contains(": expect.validation[0].verdict: expected PASS or FAIL"));
}

TEST_CASE("Regression: entries under the weak-star and strong orders, solved by hand on the tiny garden",
          "[regression]") {
    // The tiny garden's equal-weight policy (p1 1/4, p3 3/4) reaches the greatest value of every objective of
    // every order at once (p1 and p2 at most 1/4 together, p4 avoidable), so every order's front is that point and
    // every positive weight vector finds it. Its values: strong {p1} 1/4, {p1, p2} 1/4, {p1, p3} 1, all 1,
    // {p1, p2, p3} 1, {} 0; weak-star {} 0, {p1, p3} 1, {p1, p2} 1/4, {p1, p2, p3} 1.
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::size_t expectAt = tiny.find("\nexpect:\n") + 1;
    const std::string section =
        "expect:\n"
        "  policies:\n"
        "    - weights: [1, 1, 1, 1, 1, 1]\n"
        "      order: strong\n"
        "      value: {up(p1): 0.25, up(p2): 0.25, up(p3): 1, up(p4): 1, \"up{p2,p3}\": 0.5, \"up{}\": 0}\n"
        "      outcomes: {p1: 0.25, p2: 0, p3: 0.75, p4: 0}\n"
        "    - weights: [1, 1, 1, 1]\n"
        "      value: {not-down(p1): 0, not-down(p2): 1, not-down(p3): 0.25, not-down(p4): 1}\n"
        "  front: {order: strong, epsilon: 1e-6, vertices: 1}\n"
        "  validation:\n"
        "    - {engine: model, order: strong, seed: 1, rollouts: 2000, verdict: PASS}\n";
    // The scenario's own order is weak-star: the second policy inherits it.
    const std::string file = scratch.write("orders.yaml", tiny.substr(0, expectAt) + "order: weak-star\n" + section);
    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    REQUIRE(c.expectations.policies.size() == 2);
    CHECK(c.expectations.policies[1].order.order == planner::StochasticOrder::weakStar);
    const Observed observed = observe(c, {2});
    // Only the deliberately wrong {p1, p2, p3} entry (0.5 instead of 1) fails.
    const ScenarioReport r = compare(c, observed);
    CHECK(failedChecks(r) == std::vector<std::string>{"expect.policies[0].value"});
    CHECK_THAT(findCheck(r, "expect.policies[0].value")->message,
               Catch::Contains("up{p2,p3} expected 0.5, got 1 (|difference| 0.5 > tolerance 1e-09)"));

    // An update fixes it, quoting the names a flow mapping cannot hold plain, and keeps the written orders.
    const ExpectationsUpdate u = updateExpectations(c, observed);
    REQUIRE(u.changes.size() == 1);
    CHECK(u.changes[0].key == "expect.policies[0].value.up{p2,p3}");
    const std::string rendered = renderExpectSection(u.expectations);
    CHECK_THAT(rendered,
               Catch::Contains("    - weights: [1, 1, 1, 1, 1, 1]\n      order: strong\n      value: {up(p1): "
                               "0.25, up(p2): 0.25, up(p3): 1, up(p4): 1, \"up{p2,p3}\": 1, \"up{}\": 0}") &&
                   Catch::Contains("  front:\n    order: strong\n    epsilon: 1e-6\n") &&
                   Catch::Contains("    - engine: model\n      order: strong\n"));
    scratch.write("orders.yaml", withExpectSection(c.text, file, rendered));
    CHECK(runFile(file).failures() == 0);

    SECTION("regress --order records the order in a file without expectations") {
        const std::string bare = scratch.write("bare.yaml", tiny.substr(0, expectAt));
        const RegressionCase b = loadRegressionCase(bare, kGardenFormat, planner::StochasticOrder::strong);
        const ExpectationsUpdate ub = updateExpectations(b, observe(b));
        const std::string text = withExpectSection(b.text, bare, renderExpectSection(ub.expectations));
        CHECK_THAT(text, Catch::Contains("    - weights: [1, 1, 1, 1, 1, 1]\n      order: strong\n"));
        scratch.write("bare.yaml", text);
        CHECK(runFile(bare).failures() == 0);  // read back without --order
    }
}

TEST_CASE("Regression: JUnit XML and JSON outputs", "[regression]") {
    ScenarioReport r;
    r.scenario = "g<1>";
    r.file = "dir/g.yaml";
    r.seconds = 1.5;
    CheckResult pass;
    pass.name = "expect.model.mdp_states";
    pass.line = 3;
    pass.expected = 16;
    pass.got = 16;
    CheckResult fail;
    fail.name = "expect.policies[0].value";
    fail.line = 7;
    fail.expected = {0.25, 1.0};
    fail.got = {0.5, 1.0};
    fail.passed = false;
    fail.message = "dir/g.yaml:7: expect.policies[0].value: p1 expected 0.25, got 0.5 & \"more\"";
    r.checks = {pass, fail};

    const std::string xml = regressionJunit({r});
    CHECK_THAT(xml, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"poplar regress\" "
                                      "tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\" "
                                      "time=\"1.500\">\n"));
    CHECK_THAT(xml, Catch::Contains("<testsuite name=\"g&lt;1&gt;\" file=\"dir/g.yaml\" tests=\"2\" failures=\"1\""));
    CHECK_THAT(xml, Catch::Contains("<testcase classname=\"g&lt;1&gt;\" name=\"expect.model.mdp_states\" "
                                    "file=\"dir/g.yaml\" line=\"3\" time=\"0.000\"/>"));
    CHECK_THAT(xml, Catch::Contains("<failure type=\"regression\" message=\"dir/g.yaml:7: expect.policies[0].value: p1 "
                                    "expected 0.25, got 0.5 &amp; &quot;more&quot;\">expected [0.25,1.0], got "
                                    "[0.5,1.0]</failure>"));
    CHECK_THAT(xml, Catch::EndsWith("</testsuite>\n</testsuites>\n"));

    const nlohmann::json j = regressionJson({r});
    CHECK(j["passed"] == false);
    CHECK(j["checks"] == 2);
    CHECK(j["failures"] == 1);
    CHECK(j["scenarios"][0]["scenario"] == "g<1>");
    CHECK(j["scenarios"][0]["checks"][1]["check"] == "expect.policies[0].value");
    CHECK(j["scenarios"][0]["checks"][1]["line"] == 7);
    CHECK(j["scenarios"][0]["checks"][1]["expected"] == nlohmann::json({0.25, 1.0}));
    CHECK(j["scenarios"][0]["checks"][1]["passed"] == false);

    const std::string table = regressionTable({r});
    CHECK_THAT(table, Catch::Contains("g<1>      expect.policies[0].value  [0.25, 1]  [0.5, 1]  FAIL\n"));
    CHECK_THAT(table, Catch::Contains("\nfailed:\n  dir/g.yaml:7: expect.policies[0].value: p1 expected 0.25"));
}
