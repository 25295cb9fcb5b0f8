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

enum Action : planner::ActionId { kNorth, kSouth, kEast, kWest, kStay, kStop };
constexpr std::array<const char*, 6> kActionNames{"N", "S", "E", "W", "T", "stop"};
constexpr std::array<int, 4> kDx{0, 0, 1, -1};  // per move action N, S, E, W
constexpr std::array<int, 4> kDy{1, -1, 0, 0};

/// The actions available in s: only stop on an empty battery, hide (T) or stop under the bird, else all six.
std::span<const Action> actionsOf(const GardenState& s) {
    static constexpr Action kAll[] = {kNorth, kSouth, kEast, kWest, kStay, kStop};
    static constexpr Action kHide[] = {kStay, kStop};
    static constexpr Action kLand[] = {kStop};
    if (s.battery == 0) return kLand;
    if (s.bee == s.bird) return kHide;
    return kAll;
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

/// The three independent parts of a step, tabulated: bee per (cell, move action), bird per region cell,
/// weather per weather value. Each table's outcomes are distinct, so their products are distinct successors.
class StepTables {
  public:
    StepTables(const Scenario& sc, const std::vector<int>& regionIndex)
        : width_(sc.width), dryCount_(static_cast<int>(sc.rainStart.size())), regionIndex_(regionIndex) {
        const int cells = sc.width * sc.height;
        auto inside = [&](int x, int y) { return x >= 0 && x < sc.width && y >= 0 && y < sc.height; };
        auto moved = [&](Cell c, int a) {
            Cell to{c.x + kDx[a], c.y + kDy[a]};
            return inside(to.x, to.y) ? to : c;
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
                addOutcome(out, c, side);
            }
        }
        for (Cell c : sc.birdRegion) {
            std::vector<Cell> options{c};
            for (int a = 0; a < 4; ++a) {
                const Cell to{c.x + kDx[a], c.y + kDy[a]};
                if (inside(to.x, to.y) && regionIndex[to.x + sc.width * to.y] >= 0) options.push_back(to);
            }
            auto& out = bird_.emplace_back();
            for (Cell o : options) addOutcome(out, o, 1.0 / double(options.size()));
        }
        auto weatherRow = [&](bool raining, const std::vector<double>& change, int k) {
            std::vector<Outcome<Weather>> out;
            addOutcome(out, Weather{!raining, 0}, change[k]);
            addOutcome(out, Weather{raining, std::min(k + 1, int(change.size()) - 1)}, 1.0 - change[k]);
            return out;
        };
        for (int k = 0; k < int(sc.rainStart.size()); ++k) weather_.push_back(weatherRow(false, sc.rainStart, k));
        for (int j = 0; j < int(sc.rainStop.size()); ++j) weather_.push_back(weatherRow(true, sc.rainStop, j));
    }

    /// Calls emit(successor, probability) for each successor of s under move or stay action a.
    template <class Emit>
    void forEachSuccessor(const GardenState& s, Action a, Emit&& emit) const {
        const Outcome<Cell> stay[] = {{s.bee, 1.0}};
        const std::span<const Outcome<Cell>> bee =
            a == kStay ? std::span<const Outcome<Cell>>(stay) : bee_[std::size_t(s.bee.x + width_ * s.bee.y) * 4 + a];
        const auto& bird = bird_[regionIndex_[s.bird.x + width_ * s.bird.y]];
        const auto& weather = weather_[weatherIndex(s.weather, dryCount_)];
        for (const auto& b : bee)
            for (const auto& f : bird)
                for (const auto& w : weather)
                    emit(GardenState{b.value, f.value, w.value, s.battery - 1},
                         b.probability * f.probability * w.probability);
    }

  private:
    int width_;
    int dryCount_;
    const std::vector<int>& regionIndex_;
    std::vector<std::vector<Outcome<Cell>>> bee_;         // [cell * 4 + move action]
    std::vector<std::vector<Outcome<Cell>>> bird_;        // [region index]
    std::vector<std::vector<Outcome<Weather>>> weather_;  // [weather index]
};

/// Per cell, the index of that cell in the bird's region, or -1.
std::vector<int> makeRegionIndex(const Scenario& sc) {
    POPLAR_ASSERT(sc.width > 0 && sc.height > 0, "empty grid");
    std::vector<int> index(std::size_t(sc.width) * sc.height, -1);
    for (std::size_t i = 0; i < sc.birdRegion.size(); ++i) {
        const Cell c = sc.birdRegion[i];
        POPLAR_ASSERT(c.x >= 0 && c.x < sc.width && c.y >= 0 && c.y < sc.height, "bird region outside the grid");
        POPLAR_ASSERT(index[c.x + sc.width * c.y] < 0, "bird region lists a cell twice");
        index[c.x + sc.width * c.y] = int(i);
    }
    return index;
}

}  // namespace

GardenMdp::GardenMdp(const Scenario& scenario, std::uint64_t maxBytes)
    : width_(scenario.width),
      height_(scenario.height),
      dryCount_(static_cast<int>(scenario.rainStart.size())),
      rainCount_(static_cast<int>(scenario.rainStop.size())),
      battery_(scenario.battery),
      regionCount_(static_cast<int>(scenario.birdRegion.size())),
      regionIndex_(makeRegionIndex(scenario)),
      mdp_(build(scenario, maxBytes)) {}

std::uint64_t GardenMdp::estimateBytes(std::uint64_t states, std::uint64_t rows, std::uint64_t transitions) {
    // A name such as "bee(10,12) bird(3,1) R2 b40" outgrows the short-string buffer: its heap block counts too.
    constexpr std::uint64_t kBytesPerName = sizeof(std::string) + 32;
    return states * (planner::SparseModel::kBytesPerState + sizeof(Label) + kBytesPerName) +
           rows * planner::SparseModel::kBytesPerRow + transitions * planner::SparseModel::kBytesPerEntry;
}

planner::LabeledMdp GardenMdp::build(const Scenario& sc, std::uint64_t maxBytes) {
    // loadScenario validates user input; a scenario built in code must satisfy the same rules.
    POPLAR_ASSERT(battery_ >= 0, "negative battery");
    POPLAR_ASSERT(dryCount_ > 0 && rainCount_ > 0, "empty rain arrays");
    POPLAR_ASSERT(sc.beeStart.x >= 0 && sc.beeStart.x < width_ && sc.beeStart.y >= 0 && sc.beeStart.y < height_,
                  "bee start outside the grid");
    POPLAR_ASSERT(sc.inBirdRegion(sc.birdStart), "bird start outside its region");
    POPLAR_ASSERT(sc.flowers.size() <= planner::kMaxPropositions, "more than 64 flower kinds");

    // The dense index: one slot per (bee cell, bird region cell, weather, battery).
    std::uint64_t keys = 1;
    for (std::uint64_t factor : {std::uint64_t(width_) * height_, std::uint64_t(regionCount_),
                                 std::uint64_t(dryCount_) + rainCount_, std::uint64_t(battery_) + 1}) {
        keys *= factor;
        if (keys > kMaxKeys) {
            const std::string limit = std::to_string(kMaxKeys);
            throw base::LimitError(
                base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                "more than " + limit + " abstract states (bee cells x bird cells x weather values x " +
                    "battery levels); shrink the grid, the bird's region, the rain arrays or the battery");
        }
    }
    index_.assign(keys, kNoState);

    // Breadth-first discovery of the reachable states.
    const StepTables steps(sc, regionIndex_);
    const GardenState start{sc.beeStart, sc.birdStart, Weather{false, 0}, sc.battery};
    index_[key(start)] = 0;
    states_.push_back(start);
    std::size_t rows = 0, entries = 0;  // to size the builder exactly
    for (std::size_t i = 0; i < states_.size(); ++i) {
        const GardenState s = states_[i];
        for (Action a : actionsOf(s)) {
            ++rows;
            if (a == kStop) {
                ++entries;
                continue;
            }
            steps.forEachSuccessor(s, a, [&](const GardenState& t, double) {
                ++entries;
                StateId& slot = index_[key(t)];
                if (slot == kNoState) {
                    slot = static_cast<StateId>(states_.size());
                    states_.push_back(t);
                }
            });
        }
    }

    // Counted, not yet allocated: refuse what would not fit.
    const std::uint64_t bytes = estimateBytes(states_.size() + 1, rows, entries);
    if (bytes > maxBytes)
        throw base::LimitError(base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                               "the garden MDP would have " + std::to_string(states_.size() + 1) + " states, " +
                                   std::to_string(rows) + " choices and " + std::to_string(entries) +
                                   " transitions, about " + base::formatMiB(bytes) + ", more than the limit of " +
                                   base::formatMiB(maxBytes) +
                                   " (--max-memory; default: the machine's memory or ulimit -v); shrink the grid, "
                                   "the bird's region or the battery");

    // The rows, state by state in discovery order; s_bot comes last.
    const auto terminal = static_cast<StateId>(states_.size());
    planner::SparseModelBuilder builder;
    builder.reserve(terminal + 1, rows, entries);
    for (const char* name : kActionNames) builder.actionId(name);
    builder.setMergeDuplicates(false);  // StepTables yields distinct successors
    std::vector<Label> labels;
    std::vector<std::string> names;
    labels.reserve(terminal + 1);
    names.reserve(terminal + 1);
    for (StateId id = 0; id < terminal; ++id) {
        const GardenState& s = states_[id];
        builder.startState();
        for (Action a : actionsOf(s)) {
            builder.startRow(a);
            if (a == kStop) {
                builder.addEntry(terminal, 1.0);
                continue;
            }
            steps.forEachSuccessor(s, a, [&](const GardenState& t, double p) { builder.addEntry(index_[key(t)], p); });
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
    const int weatherValues = s.weather.raining ? rainCount_ : dryCount_;
    return inGrid(s.bee) && inGrid(s.bird) && regionIndex_[s.bird.x + width_ * s.bird.y] >= 0 && s.weather.count >= 0 &&
           s.weather.count < weatherValues && s.battery >= 0 && s.battery <= battery_;
}

std::uint64_t GardenMdp::key(const GardenState& s) const {
    std::uint64_t k = std::uint64_t(s.bee.x + width_ * s.bee.y);
    k = k * regionCount_ + std::uint64_t(regionIndex_[s.bird.x + width_ * s.bird.y]);
    k = k * std::uint64_t(dryCount_ + rainCount_) + std::uint64_t(weatherIndex(s.weather, dryCount_));
    return k * std::uint64_t(battery_ + 1) + std::uint64_t(s.battery);
}

std::optional<StateId> GardenMdp::find(const GardenState& s) const {
    if (!inRange(s)) return std::nullopt;
    const StateId id = index_[key(s)];
    if (id == kNoState) return std::nullopt;
    return id;
}

Label GardenMdp::labelOf(const Scenario& scenario, const GardenState& s) {
    if (s.weather.raining || s.bird == s.bee) return 0;
    const int kind = scenario.flowerAt(s.bee);
    return kind < 0 ? 0 : Label{1} << kind;
}

std::string GardenMdp::nameOf(const GardenState& s) {
    auto cell = [](Cell c) { return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")"; };
    return "bee" + cell(s.bee) + " bird" + cell(s.bird) + " " + (s.weather.raining ? "R" : "D") +
           std::to_string(s.weather.count) + " b" + std::to_string(s.battery);
}

}  // namespace poplar::sim
