#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/garden/scenario.h"

using poplar::base::InputError;
using poplar::sim::Cell;
using poplar::sim::loadScenario;
using poplar::sim::parseScenario;
using poplar::sim::Scenario;

namespace {

const std::string kSource = POPLAR_SOURCE_DIR;

std::vector<Cell> cells(std::initializer_list<Cell> list) { return list; }

// A valid scenario, one key per line, so that each error test can replace one line and know its number.
const std::vector<std::string> kBase = {
    "name: t",                                          // 1
    "garden:",                                          // 2
    "  width: 5",                                       // 3
    "  height: 4",                                      // 4
    "  flowers:",                                       // 5
    "    tulip: [[4, 3]]",                              // 6
    "    orchid: [[1, 1]]",                             // 7
    "bee: {start: [0, 0], battery: 12}",                // 8
    "bird: {start: [3, 1], region: [[3, 1], [2, 1]]}",  // 9
    "rain: {start: [0.5], stop: [1.0]}",                // 10
};

/// The base text with the given lines (1-based) replaced; line 0 appends.
std::string edited(const std::vector<std::pair<int, std::string>>& changes) {
    std::vector<std::string> lines = kBase;
    for (const auto& [line, text] : changes) {
        if (line == 0)
            lines.push_back(text);
        else
            lines.at(line - 1) = text;
    }
    std::ostringstream out;
    for (const std::string& l : lines) out << l << "\n";
    return out.str();
}

std::string withLine(int line, const std::string& text) { return edited({{line, text}}); }

std::string errorOf(const std::string& yaml) {
    try {
        parseScenario(yaml, "dir/bad.yaml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("the shipped garden scenarios hold the spec's garden", "[scenario]") {
    const Scenario s = loadScenario(kSource + "/scenarios/garden.yaml");
    CHECK(s.name == "garden");
    CHECK(s.sourceFile == kSource + "/scenarios/garden.yaml");
    CHECK(s.width == 5);
    CHECK(s.height == 4);
    REQUIRE(s.flowers.size() == 3);  // file order: tulip, orchid, daisy
    CHECK(s.flowers[0].name == "tulip");
    CHECK(s.flowers[0].cells == cells({{4, 3}}));
    CHECK(s.flowers[1].name == "orchid");
    CHECK(s.flowers[1].cells == cells({{1, 1}}));
    CHECK(s.flowers[2].name == "daisy");
    CHECK(s.flowers[2].cells == cells({{0, 2}}));
    CHECK(s.beeStart == Cell{0, 0});
    CHECK(s.battery == 12);
    CHECK(s.intended == 1.0);
    REQUIRE(s.birds.size() == 1);
    CHECK(s.birds[0].start == Cell{3, 1});
    CHECK(s.birds[0].region == cells({{2, 0}, {3, 0}, {4, 0}, {2, 1}, {3, 1}, {4, 1}}));
    CHECK(s.birdStarts() == cells({{3, 1}}));
    CHECK(s.rainStart == std::vector<double>{0.2, 0.4, 0.6, 0.8, 1.0});
    CHECK(s.rainStop == std::vector<double>{0.2, 0.4, 0.6, 0.8, 1.0});
    // Resolved against the scenario's folder.
    CHECK(s.preferences == kSource + "/scenarios/garden.pdfa.yaml");
    CHECK_FALSE(s.sim.wind.enabled);
    CHECK_FALSE(s.sim.intended.has_value());
    CHECK(s.simIntended() == 1.0);

    const Scenario st = loadScenario(kSource + "/scenarios/garden-stochastic.yaml");
    CHECK(st.intended == 0.7);
    CHECK(st.simIntended() == 0.7);
    CHECK(st.preferences == s.preferences);
    CHECK(st.birds[0].region == s.birds[0].region);
}

TEST_CASE("flowerAt and inBirdRegion answer per cell", "[scenario]") {
    const Scenario s = loadScenario(kSource + "/scenarios/garden.yaml");
    CHECK(s.flowerAt({4, 3}) == 0);
    CHECK(s.flowerAt({1, 1}) == 1);
    CHECK(s.flowerAt({0, 2}) == 2);
    CHECK(s.flowerAt({0, 0}) == -1);
    CHECK(s.flowerAt({3, 4}) == -1);
    CHECK(s.inBirdRegion({2, 0}));
    CHECK(s.inBirdRegion({4, 1}));
    CHECK_FALSE(s.inBirdRegion({1, 0}));
    CHECK_FALSE(s.inBirdRegion({2, 2}));
}

TEST_CASE("every key of the format is read, sim and expect included", "[scenario]") {
    const Scenario s = loadScenario(kSource + "/tests/data/scenarios/all-keys.yaml");
    CHECK(s.name == "all-keys");
    CHECK(s.sim.cellSize == 0.5);
    CHECK(s.sim.stepSeconds == 2.0);
    CHECK(s.sim.physicsHz == 60);
    REQUIRE(s.sim.intended.has_value());
    CHECK(*s.sim.intended == 0.6);
    CHECK(s.simIntended() == 0.6);  // overrides bee.intended in the simulator only
    CHECK(s.intended == 1.0);
    CHECK(s.sim.wind.enabled);
    CHECK(s.sim.wind.directionDeg == 90);
    CHECK(s.sim.wind.strength == 0.5);
    CHECK(s.sim.wind.gustProbability == 0.1);
    CHECK(s.sim.wind.gustStrength == 1.0);
    CHECK(s.preferences == kSource + "/tests/data/prefs/some.pdfa.yaml");
    CHECK(s.order == poplar::planner::StochasticOrder::strong);
}

TEST_CASE("optional keys take their defaults", "[scenario]") {
    const Scenario s = parseScenario(withLine(0, "sim: {wind: {}}"), "x.yaml");
    CHECK(s.intended == 1.0);
    CHECK(s.preferences.empty());
    CHECK(s.sim.cellSize == 1.0);
    CHECK(s.sim.stepSeconds == 1.0);
    CHECK(s.sim.physicsHz == 30);
    CHECK_FALSE(s.sim.intended.has_value());
    CHECK(s.sim.wind.enabled);  // present, even if empty
    CHECK(s.sim.wind.strength == 0);
    CHECK_FALSE(s.order.has_value());  // the tools plan for the weak order
    CHECK(parseScenario(withLine(0, "order: weak-star"), "x.yaml").order == poplar::planner::StochasticOrder::weakStar);

    // Longer rain arrays, many flower kinds and cells, an absolute preferences path, and no flowers at all.
    const Scenario t = parseScenario(
        withLine(10, "rain: {start: [0, 0.5, 0.9, 0.1, 0.3, 0.7, 0.2], stop: [0.3]}") + "preferences: /abs/p.yaml\n",
        "some/dir/x.yaml");
    CHECK(t.rainStart.size() == 7);
    CHECK(t.rainStop == std::vector<double>{0.3});
    CHECK(t.preferences == "/abs/p.yaml");
    const Scenario u = parseScenario(edited({{5, "  flowers: {}"}, {6, "#"}, {7, "#"}}), "x.yaml");
    CHECK(u.flowers.empty());
    CHECK(u.flowerAt({4, 3}) == -1);
}

TEST_CASE("obstacles are read and may not cover a flower, the bee's start or a bird's region", "[scenario]") {
    const auto withObstacles = [](const std::string& list) { return withLine(4, "  height: 4\n  obstacles: " + list); };
    const Scenario s = parseScenario(withObstacles("[[2, 2], [0, 3]]"), "x.yaml");
    CHECK(s.obstacles == cells({{2, 2}, {0, 3}}));
    CHECK(s.isObstacle({0, 3}));
    CHECK_FALSE(s.isObstacle({0, 2}));
    CHECK(s.isOpen({0, 2}));
    CHECK_FALSE(s.isOpen({2, 2}));
    CHECK_FALSE(s.isOpen({5, 0}));  // outside the grid
    CHECK(parseScenario(withLine(0, ""), "x.yaml").obstacles.empty());
    CHECK(parseScenario(withObstacles("[]"), "x.yaml").obstacles.empty());

    CHECK(errorOf(withObstacles("[[2, 2], [4, 3]]")) ==
          "dir/bad.yaml:5: garden.obstacles[1]: cell (4, 3) is an obstacle but has flower 'tulip'");
    CHECK(errorOf(withObstacles("[[0, 0]]")) ==
          "dir/bad.yaml:5: garden.obstacles[0]: cell (0, 0) is an obstacle but is the bee's start");
    CHECK(errorOf(withObstacles("[[1, 3], [2, 1]]")) ==
          "dir/bad.yaml:5: garden.obstacles[1]: cell (2, 1) is an obstacle but is in a bird's region");
    CHECK(errorOf(withObstacles("[[1, 3], [1, 3]]")) ==
          "dir/bad.yaml:5: garden.obstacles[1]: cell (1, 3) is listed twice");
    CHECK(errorOf(withObstacles("[[5, 3]]")) ==
          "dir/bad.yaml:5: garden.obstacles[0]: cell (5, 3) is outside the 5 x 4 grid");
    CHECK(errorOf(withObstacles("3")) ==
          "dir/bad.yaml:5: garden.obstacles: expected a list of cells [[x, y], ...], got '3'");
}

TEST_CASE("birds: a list of birds, each with its start and region; bird is one of them", "[scenario]") {
    const Scenario s = parseScenario(
        withLine(9, "birds:\n  - {start: [3, 1], region: [[3, 1], [2, 1]]}\n  - {start: [0, 3], region: [[0, 3]]}"),
        "x.yaml");
    REQUIRE(s.birds.size() == 2);
    CHECK(s.birds[0].start == Cell{3, 1});
    CHECK(s.birds[0].region == cells({{3, 1}, {2, 1}}));
    CHECK(s.birds[1].start == Cell{0, 3});
    CHECK(s.birds[1].roams({0, 3}));
    CHECK_FALSE(s.birds[1].roams({3, 1}));
    CHECK(s.inBirdRegion({0, 3}));
    CHECK(s.inBirdRegion({2, 1}));
    CHECK_FALSE(s.inBirdRegion({1, 1}));
    CHECK(s.birdStarts() == cells({{3, 1}, {0, 3}}));
    CHECK(parseScenario(withLine(9, "birds: []"), "x.yaml").birds.empty());  // a garden without birds

    CHECK(
        errorOf(withLine(9, "birds:\n  - {start: [3, 1], region: [[3, 1]]}\n  - {start: [0, 3], region: [[0, 2]]}")) ==
        "dir/bad.yaml:11: birds[1].start: the bird's start (0, 3) is not in birds[1].region");
    CHECK(errorOf(withLine(9, "birds: [{start: [3, 1], region: [[3, 1]], speed: 1}]")) ==
          "dir/bad.yaml:9: birds[0].speed: unknown key (expected one of: start, region)");
    CHECK(errorOf(withLine(9, "birds: [{start: [3, 1]}]")) == "dir/bad.yaml:9: birds[0].region: missing required key");
    CHECK(errorOf(withLine(9, "birds: {start: [3, 1]}")) ==
          "dir/bad.yaml:9: birds: expected a list of birds [{start: [x, y], region: [[x, y], ...]}, ...], got a "
          "mapping");
    CHECK(errorOf(withLine(9, "bird: {start: [3, 1], region: [[3, 1]]}\nbirds: []")) ==
          "dir/bad.yaml:10: birds: give either bird (one bird) or birds (a list of birds), not both");
    CHECK(errorOf(withLine(9, "#")) == "dir/bad.yaml:1: bird: missing required key");
    std::string nine = "birds:";
    for (int k = 0; k < 9; ++k) nine += "\n  - {start: [3, 1], region: [[3, 1]]}";
    CHECK(errorOf(withLine(9, nine)) == "dir/bad.yaml:10: birds: at most 8 birds");
}

TEST_CASE("scenario errors name the file, the line and the key", "[scenario]") {
    CHECK_THAT(errorOf(withLine(0, "colour: red")),
               Catch::StartsWith("dir/bad.yaml:11: colour: unknown key (expected one of: name, garden, bee"));
    CHECK_THAT(errorOf(withLine(8, "bee: {start: [0, 0], battery: 12, speed: 2}")),
               Catch::StartsWith(
                   "dir/bad.yaml:8: bee.speed: unknown key (expected one of: start, battery, intended, failure)"));
    CHECK_THAT(errorOf(withLine(0, "sim: {wind: {force: 1}}")),
               Catch::StartsWith("dir/bad.yaml:11: sim.wind.force: unknown key"));
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0], battery: twelve}")) ==
          "dir/bad.yaml:8: bee.battery: expected an integer, got 'twelve'");
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0], battery: \"12\"}")) ==
          "dir/bad.yaml:8: bee.battery: expected an integer, got '12'");
    CHECK(errorOf(withLine(8, "bee: {start: 3, battery: 12}")) ==
          "dir/bad.yaml:8: bee.start: expected a cell [x, y], got '3'");
    CHECK(errorOf(withLine(6, "    tulip: [[5, 3]]")) ==
          "dir/bad.yaml:6: garden.flowers.tulip[0]: cell (5, 3) is outside the 5 x 4 grid");
    CHECK(errorOf(withLine(7, "    orchid: [[1, 1], [4, 3]]")) ==
          "dir/bad.yaml:7: garden.flowers.orchid[1]: cell (4, 3) already has flower 'tulip'");
    CHECK(errorOf(withLine(9, "bird: {start: [4, 1], region: [[3, 1], [2, 1]]}")) ==
          "dir/bad.yaml:9: bird.start: the bird's start (4, 1) is not in bird.region");
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0], battery: 12")).rfind("dir/bad.yaml:9: YAML syntax error", 0) == 0);
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0]}")) == "dir/bad.yaml:8: bee.battery: missing required key");
    CHECK(errorOf(withLine(3, "  wide: 5")) ==
          "dir/bad.yaml:3: garden.wide: unknown key (expected one of: width, height, flowers, obstacles, chargers)");
}

TEST_CASE("scenario values are range-checked", "[scenario]") {
    CHECK(errorOf(withLine(3, "  width: 65")) == "dir/bad.yaml:3: garden.width: must be between 1 and 64, got 65");
    CHECK(errorOf(withLine(4, "  height: 0")) == "dir/bad.yaml:4: garden.height: must be between 1 and 64, got 0");
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0], battery: 1001}")) ==
          "dir/bad.yaml:8: bee.battery: must be between 0 and 1000, got 1001");
    CHECK(errorOf(withLine(8, "bee: {start: [0, 0], battery: 3, intended: 1.5}")) ==
          "dir/bad.yaml:8: bee.intended: must be a probability in [0, 1], got 1.5");
    CHECK(errorOf(withLine(8, "bee: {start: [0, -1], battery: 3}")) ==
          "dir/bad.yaml:8: bee.start: cell (0, -1) is outside the 5 x 4 grid");
    CHECK(errorOf(withLine(10, "rain: {start: [0.5, 1.2], stop: [1.0]}")) ==
          "dir/bad.yaml:10: rain.start[1]: must be a probability in [0, 1], got 1.2");
    CHECK(errorOf(withLine(10, "rain: {start: [], stop: [1.0]}")) ==
          "dir/bad.yaml:10: rain.start: needs at least one entry");
    CHECK(errorOf(withLine(10, "rain: {start: [.nan], stop: [1.0]}")) ==
          "dir/bad.yaml:10: rain.start[0]: expected a finite number, got '.nan'");
    CHECK(errorOf(withLine(9, "bird: {start: [3, 1], region: [[3, 1], [3, 1]]}")) ==
          "dir/bad.yaml:9: bird.region[1]: cell (3, 1) is listed twice");
    CHECK(errorOf(withLine(7, "    2orchid: [[1, 1]]")) ==
          "dir/bad.yaml:7: garden.flowers: expected a flower kind name (letters, digits and '_', not starting with a "
          "digit, not true or false), got '2orchid'");
    CHECK(errorOf(withLine(0, "sim: {physics_hz: 0}")) ==
          "dir/bad.yaml:11: sim.physics_hz: must be between 1 and 1000, got 0");
    CHECK(errorOf(withLine(0, "sim: {cell_size: 0}")) == "dir/bad.yaml:11: sim.cell_size: must be positive, got 0");
    CHECK(errorOf(withLine(0, "sim: {step_seconds: -1}")) ==
          "dir/bad.yaml:11: sim.step_seconds: must be positive, got -1");
    CHECK(errorOf(withLine(0, "sim: {intended: 2}")) ==
          "dir/bad.yaml:11: sim.intended: must be a probability in [0, 1], got 2");
    CHECK(errorOf(withLine(0, "name: again")) == "dir/bad.yaml:11: name: duplicate key (first on line 1)");
    CHECK(errorOf(withLine(0, "order: strongest")) ==
          "dir/bad.yaml:11: order: 'strongest' is not a stochastic order (weak, weak-star or strong)");
    CHECK(errorOf("- a\n- b\n") == "dir/bad.yaml:1: expected a mapping, got a sequence");

    // At most 64 flower kinds.
    std::string many = "    tulip: [[4, 3]]\n";
    for (int k = 0; k < 64; ++k) many += "    k" + std::to_string(k) + ": []\n";
    many.pop_back();
    CHECK(errorOf(withLine(6, many)) == "dir/bad.yaml:70: garden.flowers.k63: at most 64 flower kinds");
}

TEST_CASE("loadScenario reports unreadable and invalid files by path", "[scenario]") {
    const std::string missing = kSource + "/tests/data/scenarios/no-such-file.yaml";
    CHECK_THROWS_WITH(loadScenario(missing), missing + ": cannot open the scenario file: No such file or directory");
    const std::string bad = kSource + "/tests/data/scenarios/unknown-key.yaml";
    CHECK_THROWS_WITH(loadScenario(bad), Catch::StartsWith(bad + ":7: bird.speed: unknown key"));
    try {
        loadScenario(bad);
    } catch (const InputError& e) {
        CHECK(e.where().file == bad);
        CHECK(e.where().line == 7);
        CHECK(e.where().key == "bird.speed");
    }
}
