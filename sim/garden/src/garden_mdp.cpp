#include "poplar/garden/garden_mdp.h"

#include <algorithm>
#include <array>
#include <span>
#include <utility>

#include "poplar/base/memory_budget.h"
#include "poplar/model/sparse_model.h"

namespace poplar::sim {

namespace {

using planner::Label;
using planner::StateId;

constexpr StateId kNoState = UINT32_MAX;
/// Largest dense index (4 bytes per entry).
constexpr std::uint64_t kMaxKeys = std::uint64_t{1} << 24;

// Action ids; C (charge) comes last so that a garden without chargers has exactly the paper's six actions. Rows
// follow the order N, S, E, W, T, C, stop.
enum Action : planner::ActionId { kNorth, kSouth, kEast, kWest, kStay, kStop, kCharge };
constexpr std::array<const char*, 7> kActionNames{"N", "S", "E", "W", "T", "stop", "C"};
constexpr std::array<int, 4> kDx{0, 0, 1, -1};  // per move action N, S, E, W
constexpr std::array<int, 4> kDy{1, -1, 0, 0};

/// The actions available in s, in row order: on an empty battery stop, and C on a charger; under a bird hide (T),
/// C on a charger below `full` and stop; else N, S, E, W, T, C on a charger below `full` and stop.
std::span<const Action> actionsOf(const GardenState& s, bool onCharger, int full) {
    static constexpr Action kAll[] = {kNorth, kSouth, kEast, kWest, kStay, kStop};
    static constexpr Action kAllCharge[] = {kNorth, kSouth, kEast, kWest, kStay, kCharge, kStop};
    static constexpr Action kHide[] = {kStay, kStop};
    static constexpr Action kHideCharge[] = {kStay, kCharge, kStop};
    static constexpr Action kLand[] = {kStop};
    static constexpr Action kLandCharge[] = {kCharge, kStop};
    using Actions = std::span<const Action>;
    if (s.battery == 0) return onCharger ? Actions(kLandCharge) : Actions(kLand);
    const bool charge = onCharger && s.battery < full;
    if (s.birdOnBee()) return charge ? Actions(kHideCharge) : Actions(kHide);
    return charge ? Actions(kAllCharge) : Actions(kAll);
}

int weatherIndex(Weather w, int dryCount) { return w.raining ? dryCount + w.count : w.count; }

template <class T>
struct Outcome {
    T value;
    double probability;
};

/// Adds an outcome unless its probability is 0, merging it with an equal one.
template <class T>
void addOutcome(std::vector<Outcome<T>>& out, T value, double probability) {
    if (probability <= 0) return;
    for (Outcome<T>& o : out)
        if (o.value == value) {
            o.probability += probability;
            return;
        }
    out.push_back({value, probability});
}

/// A state as the digits of its dense key: bee cell (x + width * y), each bird's index in its region, weather
/// index, battery.
struct Digits {
    int bee = 0;
    std::array<int, kMaxBirds> birds{};
    int weather = 0;
    int battery = 0;
};

/// The digits of dense key k: the key is the mixed-radix number (bee cell, each bird's region index, weather,
/// battery), bee most significant, with radices (cells, region sizes, weatherValues, batteryLevels).
Digits splitKey(std::uint64_t k, const std::vector<std::vector<Cell>>& regions, std::uint64_t weatherValues,
                std::uint64_t batteryLevels) {
    Digits d;
    d.battery = int(k % batteryLevels);
    k /= batteryLevels;
    d.weather = int(k % weatherValues);
    k /= weatherValues;
    for (std::size_t b = regions.size(); b-- > 0;) {
        d.birds[b] = int(k % regions[b].size());
        k /= regions[b].size();
    }
    d.bee = int(k);
    return d;
}

/// The independent parts of a step, tabulated over key digits: bee per (cell, move action), each bird per region
/// index, weather per weather index. Each table's outcomes are distinct, so their products are distinct
/// successors.
class StepTables {
  public:
    StepTables(const Scenario& sc, const std::vector<std::vector<int>>& regionIndex)
        : weatherValues_(sc.rainStart.size() + sc.rainStop.size()),
          batteryLevels_(std::uint64_t(sc.battery) + 1),
          full_(sc.battery),
          survival_(1.0 - sc.failure) {
        const int cells = sc.width * sc.height;
        auto inside = [&](Cell c) { return c.x >= 0 && c.x < sc.width && c.y >= 0 && c.y < sc.height; };
        auto index = [&](Cell c) { return c.x + sc.width * c.y; };
        auto moved = [&](Cell c, int a) {  // a move off the grid or into an obstacle leaves the bee where it is
            const Cell to{c.x + kDx[a], c.y + kDy[a]};
            return index(sc.isOpen(to) ? to : c);
        };
        const double side = (1.0 - sc.intended) / 3.0;  // each perpendicular move, and staying
        bee_.resize(std::size_t(cells) * 4);
        for (int i = 0; i < cells; ++i) {
            const Cell c{i % sc.width, i / sc.width};
            for (int a = 0; a < 4; ++a) {
                auto& out = bee_[std::size_t(i) * 4 + a];
                const int perpendicular = a < 2 ? 2 : 0;  // N/S turn to E/W, E/W to N/S
                addOutcome(out, moved(c, a), sc.intended);
                addOutcome(out, moved(c, perpendicular), side);
                addOutcome(out, moved(c, perpendicular + 1), side);
                addOutcome(out, i, side);
            }
        }
        for (std::size_t b = 0; b < sc.birds.size(); ++b) {
            const Bird& bird = sc.birds[b];
            radix_.push_back(bird.region.size());
            auto& table = birds_.emplace_back();
            for (Cell c : bird.region) {
                std::vector<int> options{regionIndex[b][index(c)]};
                for (int a = 0; a < 4; ++a) {
                    const Cell to{c.x + kDx[a], c.y + kDy[a]};
                    if (inside(to) && regionIndex[b][index(to)] >= 0) options.push_back(regionIndex[b][index(to)]);
                }
                auto& out = table.emplace_back();
                for (int o : options) addOutcome(out, o, 1.0 / double(options.size()));
            }
        }
        const int dryCount = static_cast<int>(sc.rainStart.size());
        auto weatherRow = [&](bool raining, const std::vector<double>& change, int k) {
            std::vector<Outcome<int>> out;
            const Weather changed{!raining, 0}, kept{raining, std::min(k + 1, int(change.size()) - 1)};
            addOutcome(out, weatherIndex(changed, dryCount), change[k]);
            addOutcome(out, weatherIndex(kept, dryCount), 1.0 - change[k]);
            return out;
        };
        for (int k = 0; k < dryCount; ++k) weather_.push_back(weatherRow(false, sc.rainStart, k));
        for (int j = 0; j < int(sc.rainStop.size()); ++j) weather_.push_back(weatherRow(true, sc.rainStop, j));
    }

    /// Calls emit(successor key, probability) for each successor of s under a move, T or C when the step does
    /// not fail (probabilities times 1 - failure; those that become 0 are left out); the bee's outcomes vary
    /// slowest, then each bird's in order, then the weather's.
    template <class Emit>
    void forEachSuccessor(const Digits& s, Action a, Emit&& emit) const {
        const Outcome<int> stay[] = {{s.bee, 1.0}};
        const bool stays = a == kStay || a == kCharge;
        const std::span<const Outcome<int>> bee =
            stays ? std::span<const Outcome<int>>(stay) : bee_[std::size_t(s.bee) * 4 + a];
        const auto& weather = weather_[std::size_t(s.weather)];
        const auto battery = std::uint64_t(a == kCharge ? full_ : s.battery - 1);
        for (const auto& b : bee)
            forEachBirds(s, 0, std::uint64_t(b.value), b.probability, [&](std::uint64_t code, double p) {
                for (const auto& w : weather) {
                    const double q = p * w.probability * survival_;
                    if (q > 0) emit((code * weatherValues_ + std::uint64_t(w.value)) * batteryLevels_ + battery, q);
                }
            });
    }

  private:
    /// The key prefix and probability of every joint move of birds i, i + 1, ... (bird i slowest).
    template <class Emit>
    void forEachBirds(const Digits& s, std::size_t i, std::uint64_t code, double p, Emit&& emit) const {
        if (i == birds_.size()) {
            emit(code, p);
            return;
        }
        for (const auto& o : birds_[i][std::size_t(s.birds[i])])
            forEachBirds(s, i + 1, code * radix_[i] + std::uint64_t(o.value), p * o.probability, emit);
    }

    std::uint64_t weatherValues_, batteryLevels_;
    int full_;
    double survival_;                                            // 1 - bee.failure
    std::vector<std::uint64_t> radix_;                           // per bird, its region's size
    std::vector<std::vector<Outcome<int>>> bee_;                 // [cell * 4 + move action]
    std::vector<std::vector<std::vector<Outcome<int>>>> birds_;  // [bird][region index]
    std::vector<std::vector<Outcome<int>>> weather_;             // [weather index]
};

/// Per bird, per cell, the index of that cell in the bird's region, or -1.
std::vector<std::vector<int>> makeRegionIndex(const Scenario& sc) {
    POPLAR_ASSERT(sc.width > 0 && sc.height > 0, "empty grid");
    std::vector<std::vector<int>> out;
    for (const Bird& bird : sc.birds) {
        std::vector<int>& index = out.emplace_back(std::size_t(sc.width) * sc.height, -1);
        for (std::size_t i = 0; i < bird.region.size(); ++i) {
            const Cell c = bird.region[i];
            POPLAR_ASSERT(c.x >= 0 && c.x < sc.width && c.y >= 0 && c.y < sc.height, "bird region outside the grid");
            POPLAR_ASSERT(index[c.x + sc.width * c.y] < 0, "bird region lists a cell twice");
            index[c.x + sc.width * c.y] = int(i);
        }
    }
    return out;
}

std::vector<std::vector<Cell>> regionsOf(const Scenario& sc) {
    std::vector<std::vector<Cell>> out;
    for (const Bird& bird : sc.birds) out.push_back(bird.region);
    return out;
}

}  // namespace

bool GardenState::birdOnBee() const { return std::find(birds.begin(), birds.end(), bee) != birds.end(); }

GardenMdp::GardenMdp(const Scenario& scenario, std::uint64_t maxBytes)
    : width_(scenario.width),
      height_(scenario.height),
      dryCount_(static_cast<int>(scenario.rainStart.size())),
      rainCount_(static_cast<int>(scenario.rainStop.size())),
      battery_(scenario.battery),
      regionIndex_(makeRegionIndex(scenario)),
      regions_(regionsOf(scenario)),
      mdp_(build(scenario, maxBytes)) {}

std::uint64_t GardenMdp::estimateBytes(std::uint64_t states, std::uint64_t rows, std::uint64_t transitions,
                                       std::uint64_t birds) {
    // A name such as "bee(10,12) bird(3,1) R2 b40" outgrows the short-string buffer: its heap block counts too,
    // 12 more characters (" bird(xx,yy)") per further bird; the state's bird cells are on the heap too.
    const std::uint64_t extraBirds = birds > 1 ? birds - 1 : 0;
    const std::uint64_t bytesPerName = sizeof(std::string) + 32 + 12 * extraBirds;
    const std::uint64_t bytesPerBirds = sizeof(Cell) * birds;
    return states * (planner::SparseModel::kBytesPerState + sizeof(Label) + bytesPerName + bytesPerBirds) +
           rows * planner::SparseModel::kBytesPerRow + transitions * planner::SparseModel::kBytesPerEntry;
}

planner::LabeledMdp GardenMdp::build(const Scenario& sc, std::uint64_t maxBytes) {
    // loadScenario validates user input; a scenario built in code must satisfy the same rules.
    POPLAR_ASSERT(battery_ >= 0, "negative battery");
    POPLAR_ASSERT(dryCount_ > 0 && rainCount_ > 0, "empty rain arrays");
    POPLAR_ASSERT(sc.beeStart.x >= 0 && sc.beeStart.x < width_ && sc.beeStart.y >= 0 && sc.beeStart.y < height_,
                  "bee start outside the grid");
    POPLAR_ASSERT(!sc.isObstacle(sc.beeStart), "bee start on an obstacle");
    POPLAR_ASSERT(sc.failure >= 0 && sc.failure <= 1, "bee.failure outside [0, 1]");
    POPLAR_ASSERT(sc.birds.size() <= kMaxBirds, "more than kMaxBirds birds");
    for (const Bird& bird : sc.birds) POPLAR_ASSERT(bird.roams(bird.start), "bird start outside its region");
    POPLAR_ASSERT(sc.flowers.size() <= planner::kMaxPropositions, "more than 64 flower kinds");

    // The dense index: one slot per (bee cell, each bird's region cell, weather, battery).
    std::vector<std::uint64_t> factors{std::uint64_t(width_) * height_};
    for (const auto& region : regions_) factors.push_back(region.size());
    factors.push_back(std::uint64_t(dryCount_) + rainCount_);
    factors.push_back(std::uint64_t(battery_) + 1);
    std::uint64_t keys = 1;
    for (std::uint64_t factor : factors) {
        keys *= factor;
        if (keys > kMaxKeys) {
            const std::string limit = std::to_string(kMaxKeys);
            throw base::LimitError(
                base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                "more than " + limit + " abstract states (bee cells x each bird's cells x weather values x " +
                    "battery levels); shrink the grid, the birds' regions, the rain arrays or the battery");
        }
    }
    index_.assign(keys, kNoState);

    // Breadth-first discovery of the reachable states.
    const StepTables steps(sc, regionIndex_);
    const GardenState start{sc.beeStart, sc.birdStarts(), Weather{false, 0}, sc.battery};
    std::vector<std::uint64_t> keys_{key(start)};  // per state
    index_[keys_[0]] = 0;
    states_.push_back(start);
    auto digits = [&](std::uint64_t k) {
        return splitKey(k, regions_, std::uint64_t(dryCount_ + rainCount_), std::uint64_t(battery_ + 1));
    };
    auto actions = [&](const GardenState& s) { return actionsOf(s, sc.isCharger(s.bee), sc.battery); };
    const bool fails = sc.failure > 0;
    std::size_t rows = 0, entries = 0;  // to size the builder exactly
    for (std::size_t i = 0; i < states_.size(); ++i) {
        const Digits d = digits(keys_[i]);
        for (Action a : actions(states_[i])) {
            ++rows;
            if (a == kStop || fails) ++entries;  // s_bot
            if (a == kStop) continue;
            steps.forEachSuccessor(d, a, [&](std::uint64_t t, double) {
                ++entries;
                StateId& slot = index_[t];
                if (slot == kNoState) {
                    slot = static_cast<StateId>(states_.size());
                    states_.push_back(decode(t));
                    keys_.push_back(t);
                }
            });
        }
    }

    // Counted, not yet allocated: refuse what would not fit.
    const std::uint64_t bytes = estimateBytes(states_.size() + 1, rows, entries, regions_.size());
    if (bytes > maxBytes)
        throw base::LimitError(base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                               "the garden MDP would have " + std::to_string(states_.size() + 1) + " states, " +
                                   std::to_string(rows) + " choices and " + std::to_string(entries) +
                                   " transitions, about " + base::formatMiB(bytes) + ", more than the limit of " +
                                   base::formatMiB(maxBytes) +
                                   " (--max-memory; default: the machine's memory or ulimit -v); shrink the grid, "
                                   "the birds' regions or the battery");

    // The rows, state by state in discovery order; s_bot comes last.
    const auto terminal = static_cast<StateId>(states_.size());
    planner::SparseModelBuilder builder;
    builder.reserve(terminal + 1, rows, entries);
    for (std::size_t a = 0; a < kActionNames.size(); ++a)
        if (a != kCharge || !sc.chargers.empty()) builder.actionId(kActionNames[a]);
    builder.setMergeDuplicates(false);  // StepTables yields distinct successors
    std::vector<Label> labels;
    std::vector<std::string> names;
    labels.reserve(terminal + 1);
    names.reserve(terminal + 1);
    for (StateId id = 0; id < terminal; ++id) {
        const GardenState& s = states_[id];
        const Digits d = digits(keys_[id]);
        builder.startState();
        for (Action a : actions(s)) {
            builder.startRow(a);
            if (a == kStop) {
                builder.addEntry(terminal, 1.0);
                continue;
            }
            steps.forEachSuccessor(d, a, [&](std::uint64_t t, double p) { builder.addEntry(index_[t], p); });
            if (fails) builder.addEntry(terminal, sc.failure);  // the step fails: the run ends
        }
        labels.push_back(labelOf(sc, s));
        names.push_back(nameOf(s));
    }
    builder.startState();
    labels.push_back(0);
    names.emplace_back("s_bot");

    std::vector<std::string> propositions;
    for (const FlowerKind& k : sc.flowers) propositions.push_back(k.name);
    return planner::LabeledMdp(std::move(builder).build(0), std::move(propositions), std::move(labels), terminal,
                               std::move(names));
}

bool GardenMdp::inRange(const GardenState& s) const {
    auto inGrid = [&](Cell c) { return c.x >= 0 && c.x < width_ && c.y >= 0 && c.y < height_; };
    if (s.birds.size() != regions_.size()) return false;
    for (std::size_t b = 0; b < s.birds.size(); ++b)
        if (!inGrid(s.birds[b]) || regionIndex_[b][s.birds[b].x + width_ * s.birds[b].y] < 0) return false;
    const int weatherValues = s.weather.raining ? rainCount_ : dryCount_;
    return inGrid(s.bee) && s.weather.count >= 0 && s.weather.count < weatherValues && s.battery >= 0 &&
           s.battery <= battery_;
}

std::uint64_t GardenMdp::key(const GardenState& s) const {
    std::uint64_t k = std::uint64_t(s.bee.x + width_ * s.bee.y);
    for (std::size_t b = 0; b < regions_.size(); ++b)
        k = k * regions_[b].size() + std::uint64_t(regionIndex_[b][s.birds[b].x + width_ * s.birds[b].y]);
    k = k * std::uint64_t(dryCount_ + rainCount_) + std::uint64_t(weatherIndex(s.weather, dryCount_));
    return k * std::uint64_t(battery_ + 1) + std::uint64_t(s.battery);
}

GardenState GardenMdp::decode(std::uint64_t k) const {
    const Digits d = splitKey(k, regions_, std::uint64_t(dryCount_ + rainCount_), std::uint64_t(battery_ + 1));
    GardenState s;
    s.bee = {d.bee % width_, d.bee / width_};
    for (std::size_t b = 0; b < regions_.size(); ++b) s.birds.push_back(regions_[b][std::size_t(d.birds[b])]);
    s.weather = d.weather < dryCount_ ? Weather{false, d.weather} : Weather{true, d.weather - dryCount_};
    s.battery = d.battery;
    return s;
}

std::optional<StateId> GardenMdp::find(const GardenState& s) const {
    if (!inRange(s)) return std::nullopt;
    const StateId id = index_[key(s)];
    if (id == kNoState) return std::nullopt;
    return id;
}

Label GardenMdp::labelOf(const Scenario& scenario, const GardenState& s) {
    if (s.weather.raining || s.birdOnBee()) return 0;
    const int kind = scenario.flowerAt(s.bee);
    return kind < 0 ? 0 : Label{1} << kind;
}

std::string GardenMdp::assumptionHint(const Scenario& scenario) {
    if (scenario.chargers.empty() || scenario.failure > 0) return "";
    return "With chargers and bee.failure 0 the bee can charge forever; give bee.failure a positive probability "
           "(the chance that a step ends the run, e.g. 0.01) in " +
           (scenario.sourceFile.empty() ? std::string("the scenario") : scenario.sourceFile);
}

std::string GardenMdp::nameOf(const GardenState& s) {
    auto cell = [](Cell c) { return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")"; };
    std::string out = "bee" + cell(s.bee);
    for (Cell b : s.birds) out += " bird" + cell(b);
    return out + " " + (s.weather.raining ? "R" : "D") + std::to_string(s.weather.count) + " b" +
           std::to_string(s.battery);
}

}  // namespace poplar::sim
