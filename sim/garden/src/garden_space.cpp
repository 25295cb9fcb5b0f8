#include "garden_space.h"

#include <algorithm>
#include <atomic>
#include <utility>

#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"
#include "poplar/base/parallel.h"

namespace poplar::sim::detail {

namespace {

using planner::StateId;

constexpr StateId kNoState = UINT32_MAX;
// Largest dense index (4 bytes per entry).
constexpr std::uint64_t kMaxKeys = std::uint64_t{1} << 24;
// A generation of the discovery is split into at most this many chunks of at least kStatesPerChunk states (a
// generation of fewer states is one chunk, explored on the calling thread).
constexpr std::size_t kChunksPerGeneration = 64, kStatesPerChunk = 8;

constexpr std::array<const char*, 7> kActionNames{"N", "S", "E", "W", "T", "stop", "C"};
constexpr std::array<int, 4> kDx{0, 0, 1, -1};  // per move action N, S, E, W
constexpr std::array<int, 4> kDy{1, -1, 0, 0};

int weatherIndex(Weather w, int dryCount) { return w.raining ? dryCount + w.count : w.count; }

// Adds an outcome unless its probability is 0, merging it with an equal one.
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

// Per bird, per cell, the index of that cell in the bird's region, or -1.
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

std::vector<std::vector<int>> regionCellsOf(const Scenario& sc) {
    std::vector<std::vector<int>> out;
    for (const Bird& bird : sc.birds) {
        std::vector<int>& cells = out.emplace_back();
        for (Cell c : bird.region) cells.push_back(c.x + sc.width * c.y);
    }
    return out;
}

std::vector<bool> chargersOf(const Scenario& sc) {
    std::vector<bool> out(std::size_t(sc.width) * sc.height, false);
    for (int i = 0; i < sc.width * sc.height; ++i) out[std::size_t(i)] = sc.isCharger(Cell{i % sc.width, i / sc.width});
    return out;
}

// Checks what loadScenario validates in user input: a scenario built in code must satisfy the same rules.
const Scenario& checked(const Scenario& sc) {
    POPLAR_ASSERT(sc.battery >= 0, "negative battery");
    POPLAR_ASSERT(!sc.rainStart.empty() && !sc.rainStop.empty(), "empty rain arrays");
    POPLAR_ASSERT(sc.beeStart.x >= 0 && sc.beeStart.x < sc.width && sc.beeStart.y >= 0 && sc.beeStart.y < sc.height,
                  "bee start outside the grid");
    POPLAR_ASSERT(!sc.isObstacle(sc.beeStart), "bee start on an obstacle");
    POPLAR_ASSERT(sc.failure >= 0 && sc.failure <= 1, "bee.failure outside [0, 1]");
    POPLAR_ASSERT(sc.birds.size() <= kMaxBirds, "more than kMaxBirds birds");
    for (const Bird& bird : sc.birds) POPLAR_ASSERT(bird.roams(bird.start), "bird start outside its region");
    POPLAR_ASSERT(sc.flowers.size() <= planner::kMaxPropositions, "more than 64 flower kinds");
    return sc;
}

}  // namespace

StepTables::StepTables(const Scenario& sc, const std::vector<std::vector<int>>& regionIndex)
    : weatherValues_(sc.rainStart.size() + sc.rainStop.size()),
      layer_(weatherValues_ * std::uint64_t(sc.width) * std::uint64_t(sc.height)),
      full_(sc.battery),
      survival_(1.0 - sc.failure) {
    for (const Bird& bird : sc.birds) layer_ *= bird.region.size();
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
    // The least product of a step's probabilities, bounded below by the product of each table's least
    // probability; far above the smallest normal double, so that no rounding makes a product 0.
    auto least = [](const auto& table) {
        double out = 1.0;
        for (const auto& outcomes : table)
            for (const auto& o : outcomes) out = std::min(out, o.probability);
        return out;
    };
    double bound = survival_ * least(bee_) * least(weather_);
    for (const auto& table : birds_) bound *= least(table);
    complete_ = bound > 1e-300;
}

GardenSpace::GardenSpace(const Scenario& scenario, std::uint64_t maxBytes, std::size_t threads)
    : width_(checked(scenario).width),
      height_(scenario.height),
      dryCount_(static_cast<int>(scenario.rainStart.size())),
      rainCount_(static_cast<int>(scenario.rainStop.size())),
      battery_(scenario.battery),
      regionIndex_(makeRegionIndex(scenario)),
      regions_(regionsOf(scenario)),
      regionCell_(regionCellsOf(scenario)),
      charger_(chargersOf(scenario)),
      failure_(scenario.failure),
      steps_(scenario, regionIndex_) {
    for (std::size_t a = 0; a < kActionNames.size(); ++a)
        if (a != kCharge || !scenario.chargers.empty()) actionNames_.emplace_back(kActionNames[a]);
    for (const FlowerKind& k : scenario.flowers) propositions_.push_back(k.name);
    discover(scenario, maxBytes, threads);
}

void GardenSpace::discover(const Scenario& sc, std::uint64_t maxBytes, std::size_t threads) {
    // The dense index: one slot per (battery, bee cell, each bird's region cell, weather).
    std::vector<std::uint64_t> factors{std::uint64_t(battery_) + 1, std::uint64_t(width_) * height_};
    for (const auto& region : regions_) factors.push_back(region.size());
    factors.push_back(std::uint64_t(dryCount_) + rainCount_);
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
    const std::uint64_t bytes = keys * (kBytesPerKey + kBytesPerState);  // every key reachable at worst
    if (bytes > maxBytes)
        throw base::LimitError(base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                               "indexing the garden's " + std::to_string(keys) + " abstract states needs up to " +
                                   base::formatMiB(bytes) + ", more than the limit of " + base::formatMiB(maxBytes) +
                                   " (--max-memory; default: the machine's memory or ulimit -v); shrink the grid, "
                                   "the birds' regions or the battery");
    index_.assign(keys, kNoState);

    // Breadth-first discovery of the reachable states, counting their rows and entries: one generation (the
    // states the previous one discovered) at a time.
    const GardenState start{sc.beeStart, sc.birdStarts(), Weather{false, 0}, sc.battery};
    keys_.push_back(key(start));
    index_[keys_[0]] = 0;
    for (std::size_t begin = 0, end = 1; begin < end; begin = end, end = keys_.size())
        discoverGeneration(begin, end, threads);
}

void GardenSpace::discoverGeneration(std::size_t begin, std::size_t end, std::size_t threads) {
    // The states [begin, end) are split into chunks explored in parallel. A state i claims each successor key
    // whose slot holds kNoState or a higher claim by writing its claim end + (i - begin) there: claims lie above
    // every id given so far, so they never replace one, and the lowest claim, the one left in the slot, is that
    // of the first state to reach the key in breadth-first order. A state's claims that are still in place
    // after all chunks are done are its new states, in the order in which it reached them: numbered in chunk
    // order, they get the ids a sequential breadth-first search gives, for any number of threads.
    struct Chunk {
        std::vector<std::pair<std::uint64_t, StateId>> claims;  // (key, claim) in the order made
        std::uint64_t rows = 0, entries = 0;
        std::uint32_t maxEntries = 0;
    };
    const std::size_t count = end - begin;
    std::vector<Chunk> chunks(std::clamp<std::size_t>(count / kStatesPerChunk, 1, kChunksPerGeneration));
    base::forEachRange(count, chunks.size(), threads, [&](std::size_t k, std::size_t from, std::size_t to) {
        Chunk c;  // filled here, not in place: neighbouring chunks share cache lines
        std::vector<std::uint64_t> cells;
        for (std::size_t i = begin + from; i < begin + to; ++i) {
            const auto claim = static_cast<StateId>(end + (i - begin));
            const std::uint32_t entries = forEachSuccessorKey(
                digits(keys_[i]), cells, [&](Action) { ++c.rows; },
                [&](std::uint64_t t, double) {
                    std::atomic_ref<StateId> slot(index_[t]);
                    for (StateId seen = slot.load(std::memory_order_relaxed); seen > claim;)
                        if (slot.compare_exchange_weak(seen, claim, std::memory_order_relaxed)) {
                            c.claims.emplace_back(t, claim);
                            break;
                        }
                });
            c.entries += entries;
            c.maxEntries = std::max(c.maxEntries, entries);
        }
        chunks[k] = std::move(c);
    });
    // The claims still in place, numbered in chunk order (a state claims a key at most once: a second try finds
    // its own claim or a lower one). Few and cheap: on the calling thread, with no more threads to wait for.
    for (Chunk& c : chunks)
        std::erase_if(c.claims, [&](const auto& claim) { return index_[claim.first] != claim.second; });
    for (const Chunk& c : chunks) {
        for (const auto& claim : c.claims) {
            index_[claim.first] = static_cast<StateId>(keys_.size());
            keys_.push_back(claim.first);
        }
        rows_ += c.rows;
        entries_ += c.entries;
        maxEntries_ = std::max(maxEntries_, c.maxEntries);
    }
}

Digits GardenSpace::digits(std::uint64_t k) const {
    // The key is the mixed-radix number (battery, bee cell, each bird's region index, weather), battery most
    // significant, with radices (battery levels, cells, region sizes, weather values).
    Digits d;
    d.weather = int(k % std::uint64_t(dryCount_ + rainCount_));
    k /= std::uint64_t(dryCount_ + rainCount_);
    for (std::size_t b = regions_.size(); b-- > 0;) {
        d.birds[b] = int(k % regions_[b].size());
        k /= regions_[b].size();
    }
    d.bee = int(k % std::uint64_t(width_ * height_));
    d.battery = int(k / std::uint64_t(width_ * height_));
    return d;
}

std::span<const Action> GardenSpace::actions(const Digits& d) const {
    // On an empty battery stop, and C on a charger; under a bird hide (T), C on a charger below full and stop;
    // else N, S, E, W, T, C on a charger below full and stop.
    static constexpr Action kAll[] = {kNorth, kSouth, kEast, kWest, kStay, kStop};
    static constexpr Action kAllCharge[] = {kNorth, kSouth, kEast, kWest, kStay, kCharge, kStop};
    static constexpr Action kHide[] = {kStay, kStop};
    static constexpr Action kHideCharge[] = {kStay, kCharge, kStop};
    static constexpr Action kLand[] = {kStop};
    static constexpr Action kLandCharge[] = {kCharge, kStop};
    using Actions = std::span<const Action>;
    const bool onCharger = charger_[std::size_t(d.bee)];
    if (d.battery == 0) return onCharger ? Actions(kLandCharge) : Actions(kLand);
    const bool charge = onCharger && d.battery < battery_;
    bool birdOnBee = false;
    for (std::size_t b = 0; b < regionCell_.size(); ++b) birdOnBee |= regionCell_[b][std::size_t(d.birds[b])] == d.bee;
    if (birdOnBee) return charge ? Actions(kHideCharge) : Actions(kHide);
    return charge ? Actions(kAllCharge) : Actions(kAll);
}

bool GardenSpace::inRange(const GardenState& s) const {
    auto inGrid = [&](Cell c) { return c.x >= 0 && c.x < width_ && c.y >= 0 && c.y < height_; };
    if (s.birds.size() != regions_.size()) return false;
    for (std::size_t b = 0; b < s.birds.size(); ++b)
        if (!inGrid(s.birds[b]) || regionIndex_[b][s.birds[b].x + width_ * s.birds[b].y] < 0) return false;
    const int weatherValues = s.weather.raining ? rainCount_ : dryCount_;
    return inGrid(s.bee) && s.weather.count >= 0 && s.weather.count < weatherValues && s.battery >= 0 &&
           s.battery <= battery_;
}

std::uint64_t GardenSpace::key(const GardenState& s) const {
    std::uint64_t k =
        std::uint64_t(s.battery) * std::uint64_t(width_ * height_) + std::uint64_t(s.bee.x + width_ * s.bee.y);
    for (std::size_t b = 0; b < regions_.size(); ++b)
        k = k * regions_[b].size() + std::uint64_t(regionIndex_[b][s.birds[b].x + width_ * s.birds[b].y]);
    return k * std::uint64_t(dryCount_ + rainCount_) + std::uint64_t(weatherIndex(s.weather, dryCount_));
}

GardenState GardenSpace::decode(std::uint64_t k) const {
    const Digits d = digits(k);
    GardenState s;
    s.bee = {d.bee % width_, d.bee / width_};
    for (std::size_t b = 0; b < regions_.size(); ++b) s.birds.push_back(regions_[b][std::size_t(d.birds[b])]);
    s.weather = d.weather < dryCount_ ? Weather{false, d.weather} : Weather{true, d.weather - dryCount_};
    s.battery = d.battery;
    return s;
}

std::optional<StateId> GardenSpace::find(const GardenState& s) const {
    if (!inRange(s)) return std::nullopt;
    const StateId id = index_[key(s)];
    if (id == kNoState) return std::nullopt;
    return id;
}

}  // namespace poplar::sim::detail
