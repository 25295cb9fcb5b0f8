#pragma once
// The garden's step semantics, shared by the stored GardenMdp and the generated GardenRows: the actions of a
// state, the tabulated independent parts of a step (bee, birds, weather), and the reachable abstract states
// numbered in breadth-first order from the start state, with the rows of each state generated from the tables.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/labeled_mdp.h"

namespace poplar::sim::detail {

// Action ids; C (charge) comes last so that a garden without chargers has exactly the paper's six actions. Rows
// follow the order N, S, E, W, T, C, stop.
enum Action : planner::ActionId { kNorth, kSouth, kEast, kWest, kStay, kStop, kCharge };

template <class T>
struct Outcome {
    T value;
    double probability;
};

// A state as the digits of its dense key: battery, bee cell (x + width * y), each bird's index in its region,
// weather index. The battery is the most significant digit, so that the successors of a level's states (one
// battery level lower) lie in one slice of the index.
struct Digits {
    int bee = 0;
    std::array<int, kMaxBirds> birds{};
    int weather = 0;
    int battery = 0;
};

// The independent parts of a step, tabulated over key digits: bee per (cell, move action), each bird per region
// index, weather per weather index. Each table's outcomes are distinct, so their products are distinct
// successors.
class StepTables {
  public:
    StepTables(const Scenario& sc, const std::vector<std::vector<int>>& regionIndex);

    // Calls emit(successor key, probability) for each successor of s under a move, T or C when the step does
    // not fail (probabilities times 1 - failure; those that become 0 are left out); the bee's outcomes vary
    // slowest, then each bird's in order, then the weather's.
    template <class Emit>
    void forEachSuccessor(const Digits& s, Action a, Emit&& emit) const {
        const Outcome<int> stay[] = {{s.bee, 1.0}};
        const std::span<const Outcome<int>> bee = beeOutcomes(s, a, stay);
        const std::uint64_t battery = batteryAfter(s, a);
        for (const auto& b : bee) forEachOutcome(s, battery, b, emit);
    }

    // Whether no product of probabilities in forEachSuccessor can be 0, so that every step yields every
    // combination of the bee's, the birds' and the weather's outcomes.
    bool complete() const { return complete_; }

    // With complete(): the number of successors of s under a move, T or C, calling emit(successor key,
    // probability) for those whose battery and bee cell are not in `seen` yet (and adding them there): over the
    // rows of a state, each successor once, in the order in which forEachSuccessor first yields it.
    template <class Emit>
    std::uint32_t forEachNewSuccessor(const Digits& s, Action a, std::vector<std::uint64_t>& seen, Emit&& emit) const {
        const Outcome<int> stay[] = {{s.bee, 1.0}};
        const std::span<const Outcome<int>> bee = beeOutcomes(s, a, stay);
        const std::uint64_t battery = batteryAfter(s, a);
        for (const auto& b : bee) {
            const std::uint64_t cell = battery * layer_ + std::uint64_t(b.value);  // distinct per (battery, cell)
            if (std::find(seen.begin(), seen.end(), cell) != seen.end()) continue;
            seen.push_back(cell);
            forEachOutcome(s, battery, b, emit);
        }
        auto combinations = static_cast<std::uint32_t>(weather_[std::size_t(s.weather)].size() * bee.size());
        for (std::size_t i = 0; i < birds_.size(); ++i)
            combinations *= static_cast<std::uint32_t>(birds_[i][std::size_t(s.birds[i])].size());
        return combinations;
    }

  private:
    // The bee's outcomes under a: `stay` (its own cell) under T and C.
    std::span<const Outcome<int>> beeOutcomes(const Digits& s, Action a, std::span<const Outcome<int>> stay) const {
        return a == kStay || a == kCharge ? stay : std::span<const Outcome<int>>(bee_[std::size_t(s.bee) * 4 + a]);
    }
    // The battery after a step of a: full after C, one lower after the others.
    std::uint64_t batteryAfter(const Digits& s, Action a) const {
        return std::uint64_t(a == kCharge ? full_ : s.battery - 1);
    }

    // The successors with the bee's outcome b and `battery`: each joint move of the birds in order, and for each
    // the weather's outcomes.
    template <class Emit>
    void forEachOutcome(const Digits& s, std::uint64_t battery, const Outcome<int>& b, Emit&& emit) const {
        const auto& weather = weather_[std::size_t(s.weather)];
        forEachBirds(s, 0, std::uint64_t(b.value), b.probability, [&](std::uint64_t code, double p) {
            for (const auto& w : weather) {
                const double q = p * w.probability * survival_;
                if (q > 0) emit(battery * layer_ + code * weatherValues_ + std::uint64_t(w.value), q);
            }
        });
    }

    // The key prefix and probability of every joint move of birds i, i + 1, ... (bird i slowest).
    template <class Emit>
    void forEachBirds(const Digits& s, std::size_t i, std::uint64_t code, double p, Emit&& emit) const {
        if (i == birds_.size()) {
            emit(code, p);
            return;
        }
        for (const auto& o : birds_[i][std::size_t(s.birds[i])])
            forEachBirds(s, i + 1, code * radix_[i] + std::uint64_t(o.value), p * o.probability, emit);
    }

    std::uint64_t weatherValues_, layer_;  // weather values; keys per battery level
    int full_;
    double survival_;  // 1 - bee.failure
    bool complete_;
    std::vector<std::uint64_t> radix_;                           // per bird, its region's size
    std::vector<std::vector<Outcome<int>>> bee_;                 // [cell * 4 + move action]
    std::vector<std::vector<std::vector<Outcome<int>>>> birds_;  // [bird][region index]
    std::vector<std::vector<Outcome<int>>> weather_;             // [weather index]
};

// The reachable abstract states of a garden, numbered in breadth-first order from the start state (state 0; the
// termination state s_bot is numStates()), and their rows. Without chargers every step other than stop lowers the
// battery by one, so the states of one battery level are one range of ids.
class GardenSpace {
  public:
    // Discovers the reachable states on up to `threads` threads (the numbering does not depend on it). Throws
    // LimitError at the scenario's `garden:` line when the abstract state space is too large to index, or when the
    // index and the per-state arrays would exceed `maxBytes`.
    GardenSpace(const Scenario& scenario, std::uint64_t maxBytes, std::size_t threads);

    // The bytes per abstract state (dense key) and per reachable state this space takes at most.
    static constexpr std::uint64_t kBytesPerKey = sizeof(planner::StateId);
    static constexpr std::uint64_t kBytesPerState = sizeof(std::uint64_t);

    // The bytes of the index and the keys.
    std::uint64_t bytes() const {
        return index_.capacity() * sizeof(planner::StateId) + keys_.capacity() * sizeof(std::uint64_t);
    }
    // The non-terminal states; the termination state's id.
    planner::StateId numStates() const { return static_cast<planner::StateId>(keys_.size()); }
    planner::StateId terminal() const { return numStates(); }
    // Counted during discovery: every state's rows and entries (the termination state has none).
    std::uint64_t numRows() const { return rows_; }
    std::uint64_t numEntries() const { return entries_; }
    // The most entries one state's rows have.
    std::uint32_t maxEntries() const { return maxEntries_; }
    // N, S, E, W, T, stop and, with chargers, C: the action names by id.
    const std::vector<std::string>& actionNames() const { return actionNames_; }
    // The flower kinds' names.
    const std::vector<std::string>& propositions() const { return propositions_; }

    GardenState state(planner::StateId id) const { return decode(keys_[id]); }
    int battery(planner::StateId id) const { return digits(keys_[id]).battery; }
    std::optional<planner::StateId> find(const GardenState& s) const;
    std::uint32_t numChoices(planner::StateId id) const {
        return static_cast<std::uint32_t>(actions(digits(keys_[id])).size());
    }

    // onRow(action) for each row of state id in order, then onEntry(successor, probability) for each of the
    // row's entries (distinct successors; the termination state last).
    template <class OnRow, class OnEntry>
    void forEachRow(planner::StateId id, OnRow&& onRow, OnEntry&& onEntry) const {
        forEachRowByKey(
            digits(keys_[id]), onRow, [&](std::uint64_t t, double p) { onEntry(index_[t], p); },
            [&](double p) { onEntry(terminal(), p); });
    }

  private:
    // onRow(action) for each row of d, and onKey(successor key, probability) for each of its successors other
    // than s_bot, once or more, in the order in which forEachRowByKey first yields them; returns the number of
    // entries of the rows. `seen` is scratch.
    template <class OnRow, class OnKey>
    std::uint32_t forEachSuccessorKey(const Digits& d, std::vector<std::uint64_t>& seen, OnRow&& onRow,
                                      OnKey&& onKey) const {
        std::uint32_t entries = 0;
        if (!steps_.complete()) {  // some entries are left out: count them one by one
            forEachRowByKey(
                d, onRow,
                [&](std::uint64_t t, double p) {
                    ++entries;
                    onKey(t, p);
                },
                [&](double) { ++entries; });
            return entries;
        }
        seen.clear();
        for (Action a : actions(d)) {
            onRow(a);
            if (a != kStop) entries += steps_.forEachNewSuccessor(d, a, seen, onKey);
            entries += a == kStop || failure_ > 0;  // s_bot
        }
        return entries;
    }

    template <class OnRow, class OnKey, class OnTerminal>
    void forEachRowByKey(const Digits& d, OnRow&& onRow, OnKey&& onKey, OnTerminal&& onTerminal) const {
        for (Action a : actions(d)) {
            onRow(a);
            if (a == kStop) {
                onTerminal(1.0);
                continue;
            }
            steps_.forEachSuccessor(d, a, onKey);
            if (failure_ > 0) onTerminal(failure_);  // the step fails: the run ends
        }
    }

    Digits digits(std::uint64_t key) const;
    std::span<const Action> actions(const Digits& d) const;
    std::uint64_t key(const GardenState& s) const;  // s must be in range (see inRange)
    GardenState decode(std::uint64_t key) const;
    bool inRange(const GardenState& s) const;
    void discover(const Scenario& sc, std::uint64_t maxBytes, std::size_t threads);
    void discoverGeneration(std::size_t begin, std::size_t end, std::size_t threads);

    int width_ = 0, height_ = 0, dryCount_ = 0, rainCount_ = 0, battery_ = 0;
    std::vector<std::vector<int>> regionIndex_;  // per bird, per cell (x + width * y): index in its region or -1
    std::vector<std::vector<Cell>> regions_;     // per bird, its region's cells
    std::vector<std::vector<int>> regionCell_;   // per bird, per region index: the cell (x + width * y)
    std::vector<bool> charger_;                  // per cell
    double failure_;
    std::vector<std::string> actionNames_, propositions_;
    StepTables steps_;
    std::vector<planner::StateId> index_;  // dense key -> state id or kNoState
    std::vector<std::uint64_t> keys_;      // per state, its dense key
    std::uint64_t rows_ = 0, entries_ = 0;
    std::uint32_t maxEntries_ = 0;
};

}  // namespace poplar::sim::detail
