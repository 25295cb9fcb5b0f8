#include "poplar/garden/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>

#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/base/yaml_reader.h"
#include "poplar/model/labeled_mdp.h"

namespace poplar::sim {

namespace {

constexpr int kMaxGridSide = 64;
constexpr int kMaxBattery = 1000;
constexpr int kMaxPhysicsHz = 1000;

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

using base::YamlMap;
using base::YamlReader;

/// The scenario's compound values on top of the strict YAML reader.
class Reader : public YamlReader {
  public:
    using YamlReader::YamlReader;

    std::string readString(const YAML::Node& n, const std::string& key) const {
        if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "expected a non-empty string, got " + kindOf(n));
        return n.Scalar();
    }

    /// A cell [x, y] inside a width x height grid.
    Cell readCell(const YAML::Node& n, const std::string& key, int width, int height) const {
        if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected a cell [x, y], got " + kindOf(n));
        Cell c{integer(n[0], key, INT_MIN, INT_MAX), integer(n[1], key, INT_MIN, INT_MAX)};
        if (c.x < 0 || c.x >= width || c.y < 0 || c.y >= height)
            fail(n, key,
                 "cell " + cellText(c) + " is outside the " + std::to_string(width) + " x " + std::to_string(height) +
                     " grid");
        return c;
    }

    /// A list of distinct cells.
    std::vector<Cell> readCells(const YAML::Node& n, const std::string& key, int width, int height) const {
        expectSequence(n, key, "a list of cells [[x, y], ...]");
        std::vector<Cell> cells;
        for (std::size_t i = 0; i < n.size(); ++i) {
            const std::string itemKey = key + "[" + std::to_string(i) + "]";
            Cell c = readCell(n[i], itemKey, width, height);
            if (std::find(cells.begin(), cells.end(), c) != cells.end())
                fail(n[i], itemKey, "cell " + cellText(c) + " is listed twice");
            cells.push_back(c);
        }
        return cells;
    }

    /// A non-empty list of probabilities.
    std::vector<double> readProbabilities(const YAML::Node& n, const std::string& key) const {
        expectSequence(n, key, "a list of probabilities");
        if (n.size() == 0) fail(n, key, "needs at least one entry");
        std::vector<double> out;
        for (std::size_t i = 0; i < n.size(); ++i)
            out.push_back(probability(n[i], key + "[" + std::to_string(i) + "]"));
        return out;
    }
};

bool isPropositionName(const std::string& s) {
    auto head = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
    auto tail = [&](char c) { return head(c) || std::isdigit(static_cast<unsigned char>(c)); };
    return !s.empty() && head(s[0]) && std::all_of(s.begin() + 1, s.end(), tail) && s != "true" && s != "false";
}

void readFlowers(const Reader& r, const YAML::Node& n, const std::string& key, Scenario& out) {
    if (!n.IsMap()) r.fail(n, key, "expected a mapping from flower kind to cells, got " + YamlReader::kindOf(n));
    for (const auto& entry : n) {
        const YAML::Node nameNode = entry.first;
        const YAML::Node cells = entry.second;
        const std::string name = nameNode.IsScalar() ? nameNode.Scalar() : "";
        const std::string kindKey = key + "." + name;
        if (!isPropositionName(name))
            r.fail(nameNode, key,
                   "expected a flower kind name (letters, digits and '_', not starting with a digit, not true or "
                   "false), got " +
                       YamlReader::kindOf(nameNode));
        for (const FlowerKind& k : out.flowers)
            if (k.name == name) r.fail(nameNode, kindKey, "duplicate flower kind");
        if (out.flowers.size() == planner::kMaxPropositions)
            r.fail(nameNode, kindKey, "at most " + std::to_string(planner::kMaxPropositions) + " flower kinds");
        FlowerKind kind{name, r.readCells(cells, kindKey, out.width, out.height)};
        for (std::size_t i = 0; i < kind.cells.size(); ++i) {
            const int other = out.flowerAt(kind.cells[i]);
            if (other >= 0)
                r.fail(cells[i], kindKey + "[" + std::to_string(i) + "]",
                       "cell " + cellText(kind.cells[i]) + " already has flower '" + out.flowers[other].name + "'");
        }
        out.flowers.push_back(std::move(kind));
    }
}

void readSim(const Reader& r, const YAML::Node& n, SimConfig& sim) {
    YamlMap m(r, n, "sim", {"cell_size", "step_seconds", "physics_hz", "intended", "wind"});
    if (m.has("cell_size")) sim.cellSize = r.positive(m.get("cell_size"), m.child("cell_size"));
    if (m.has("step_seconds")) sim.stepSeconds = r.positive(m.get("step_seconds"), m.child("step_seconds"));
    if (m.has("physics_hz")) sim.physicsHz = r.integer(m.get("physics_hz"), m.child("physics_hz"), 1, kMaxPhysicsHz);
    if (m.has("intended")) sim.intended = r.probability(m.get("intended"), m.child("intended"));
    if (!m.has("wind")) return;
    YamlMap w(r, m.get("wind"), "sim.wind", {"direction_deg", "strength", "gust_probability", "gust_strength"});
    WindConfig& wind = sim.wind;
    wind.enabled = true;
    if (w.has("direction_deg")) wind.directionDeg = r.number(w.get("direction_deg"), w.child("direction_deg"));
    if (w.has("strength")) wind.strength = r.nonNegative(w.get("strength"), w.child("strength"));
    if (w.has("gust_probability"))
        wind.gustProbability = r.probability(w.get("gust_probability"), w.child("gust_probability"));
    if (w.has("gust_strength")) wind.gustStrength = r.nonNegative(w.get("gust_strength"), w.child("gust_strength"));
}

/// One bird, {start, region}, at `key` (bird, or birds[i]).
Bird readBird(const Reader& r, const YAML::Node& n, const std::string& key, const Scenario& s) {
    YamlMap m(r, n, key, {"start", "region"});
    const YAML::Node start = m.required("start");
    Bird bird{r.readCell(start, m.child("start"), s.width, s.height),
              r.readCells(m.required("region"), m.child("region"), s.width, s.height)};
    if (!bird.roams(bird.start))
        r.fail(start, m.child("start"), "the bird's start " + cellText(bird.start) + " is not in " + m.child("region"));
    return bird;
}

/// `bird:` (one bird) or `birds:` (a list of them, possibly empty), not both.
void readBirds(const Reader& r, const YamlMap& top, Scenario& s) {
    if (!top.has("birds")) {
        s.birds.push_back(readBird(r, top.required("bird"), "bird", s));
        return;
    }
    const YAML::Node list = top.get("birds");
    if (top.has("bird")) r.fail(list, "birds", "give either bird (one bird) or birds (a list of birds), not both");
    r.expectSequence(list, "birds", "a list of birds [{start: [x, y], region: [[x, y], ...]}, ...]");
    if (list.size() > kMaxBirds) r.fail(list, "birds", "at most " + std::to_string(kMaxBirds) + " birds");
    for (std::size_t i = 0; i < list.size(); ++i)
        s.birds.push_back(readBird(r, list[i], "birds[" + std::to_string(i) + "]", s));
}

/// No obstacle may lie where the bee must be able to go: a flower, the bee's start, a bird's region, a charger.
void checkObstacles(const Reader& r, const YAML::Node& n, const Scenario& s) {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const Cell c = s.obstacles[i];
        std::string clash;
        if (const int kind = s.flowerAt(c); kind >= 0) clash = "has flower '" + s.flowers[kind].name + "'";
        if (c == s.beeStart) clash = "is the bee's start";
        if (s.inBirdRegion(c)) clash = "is in a bird's region";
        if (s.isCharger(c)) clash = "is a charger";
        if (!clash.empty())
            r.fail(n[i], "garden.obstacles[" + std::to_string(i) + "]",
                   "cell " + cellText(c) + " is an obstacle but " + clash);
    }
}

Scenario readScenario(const Reader& r, const YAML::Node& root, const std::string& sourceName) {
    Scenario s;
    s.sourceFile = sourceName;
    YamlMap top(r, root, "",
                {"name", "garden", "bee", "bird", "birds", "rain", "preferences", "order", "sim", "expect"});
    s.name = r.readString(top.required("name"), "name");

    YamlMap garden(r, top.required("garden"), "garden", {"width", "height", "flowers", "obstacles", "chargers"});
    s.gardenLine = garden.line();
    s.width = r.integer(garden.required("width"), "garden.width", 1, kMaxGridSide);
    s.height = r.integer(garden.required("height"), "garden.height", 1, kMaxGridSide);
    readFlowers(r, garden.required("flowers"), "garden.flowers", s);
    const YAML::Node obstacles = garden.get("obstacles");
    if (obstacles) s.obstacles = r.readCells(obstacles, "garden.obstacles", s.width, s.height);
    if (garden.has("chargers")) s.chargers = r.readCells(garden.get("chargers"), "garden.chargers", s.width, s.height);

    YamlMap bee(r, top.required("bee"), "bee", {"start", "battery", "intended", "failure"});
    s.beeStart = r.readCell(bee.required("start"), "bee.start", s.width, s.height);
    s.battery = r.integer(bee.required("battery"), "bee.battery", 0, kMaxBattery);
    if (bee.has("intended")) s.intended = r.probability(bee.get("intended"), "bee.intended");
    if (bee.has("failure")) s.failure = r.probability(bee.get("failure"), "bee.failure");

    readBirds(r, top, s);

    if (obstacles) checkObstacles(r, obstacles, s);

    YamlMap rain(r, top.required("rain"), "rain", {"start", "stop"});
    s.rainStart = r.readProbabilities(rain.required("start"), "rain.start");
    s.rainStop = r.readProbabilities(rain.required("stop"), "rain.stop");

    if (top.has("preferences")) {
        std::filesystem::path pref = r.readString(top.get("preferences"), "preferences");
        if (pref.is_relative()) pref = std::filesystem::path(sourceName).parent_path() / pref;
        s.preferences = pref.lexically_normal().string();
    }
    if (top.has("order")) {
        const YAML::Node order = top.get("order");
        s.order = planner::parseStochasticOrder(r.readString(order, "order"),
                                                base::SourceLocation{r.source(), YamlReader::lineOf(order), "order"});
    }
    if (top.has("sim")) readSim(r, top.get("sim"), s.sim);
    // `expect:` belongs to the regression checker, which reads it from the file itself.
    return s;
}

}  // namespace

int Scenario::flowerAt(Cell c) const {
    for (std::size_t k = 0; k < flowers.size(); ++k)
        if (std::find(flowers[k].cells.begin(), flowers[k].cells.end(), c) != flowers[k].cells.end())
            return static_cast<int>(k);
    return -1;
}

bool Bird::roams(Cell c) const { return std::find(region.begin(), region.end(), c) != region.end(); }

bool Scenario::inBirdRegion(Cell c) const {
    return std::any_of(birds.begin(), birds.end(), [&](const Bird& b) { return b.roams(c); });
}

std::vector<Cell> Scenario::birdStarts() const {
    std::vector<Cell> out;
    for (const Bird& b : birds) out.push_back(b.start);
    return out;
}

bool Scenario::isObstacle(Cell c) const { return std::find(obstacles.begin(), obstacles.end(), c) != obstacles.end(); }

bool Scenario::isCharger(Cell c) const { return std::find(chargers.begin(), chargers.end(), c) != chargers.end(); }

bool Scenario::isOpen(Cell c) const { return c.x >= 0 && c.x < width && c.y >= 0 && c.y < height && !isObstacle(c); }

Scenario parseScenario(const std::string& yamlText, const std::string& sourceName) {
    return readScenario(Reader(sourceName), base::parseYaml(yamlText, sourceName), sourceName);
}

Scenario loadScenario(const std::string& path) {
    return parseScenario(base::readTextFile(path, "scenario file"), path);
}

}  // namespace poplar::sim
