#include "poplar/garden/physics_executor.h"

#include <algorithm>
#include <optional>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/garden/garden_trace.h"

namespace poplar::sim {

namespace {

/// What the world does for one of the product's actions.
struct ActionKind {
    bool stop = false;
    Move move = Move::Stay;
    bool charge = false;  // the bee stays and its battery is full again
};

ActionKind actionKind(const std::string& name) {
    if (name == "N") return {false, Move::North};
    if (name == "S") return {false, Move::South};
    if (name == "E") return {false, Move::East};
    if (name == "W") return {false, Move::West};
    if (name == "T") return {false, Move::Stay};
    if (name == "C") return {false, Move::Stay, true};
    POPLAR_ASSERT(name == "stop", "the product's actions are not the garden's N, S, E, W, T, C, stop");
    return {true, Move::Stay};
}

/// The two moves perpendicular to m (N/S turn to E/W, E/W to N/S).
std::pair<Move, Move> perpendicular(Move m) {
    if (m == Move::North || m == Move::South) return {Move::East, Move::West};
    return {Move::North, Move::South};
}

}  // namespace

/// The constant description of the simulated system, shared by all workers.
struct PhysicsExecutor::Model {
    Model(const Scenario& scenario, const GardenMdp& garden, const planner::Product& product, const planner::Pdfa& pdfa,
          const RolloutPolicy& policy, const FlightParams& flight)
        : scenario(scenario),
          garden(garden),
          product(product),
          pdfa(pdfa),
          policy(policy),
          flight(flight),
          intended(scenario.simIntended()),
          wind(scenario.sim.wind),
          birdStarts(scenario.birdStarts()) {
        const planner::LabeledMdp& mdp = garden.mdp();
        const std::uint32_t nq = pdfa.numStates();
        productIndex.assign(std::size_t(mdp.numStates()) * nq, kUnknownState);
        for (planner::StateId x = 0; x < product.mdpState.size(); ++x) {
            const planner::StateId s = product.mdpState[x];
            POPLAR_ASSERT(s < mdp.numStates() && product.pdfaState[x] < nq, "the product is not of this garden");
            if (s != mdp.terminal()) productIndex[std::size_t(s) * nq + product.pdfaState[x]] = x;
        }
        // Flower kind i (the world's bit i) -> the PDFA's proposition of the same name.
        for (const FlowerKind& kind : scenario.flowers) {
            const auto& ap = pdfa.propositions();
            const auto it = std::find(ap.begin(), ap.end(), kind.name);
            symbolBit.push_back(it == ap.end() ? -1 : static_cast<int>(it - ap.begin()));
        }
        for (const std::string& name : product.model.actionNames()) actions.push_back(actionKind(name));
        for (const Bird& bird : scenario.birds) {
            auto& perCell = birdOptions.emplace_back(std::size_t(scenario.width) * scenario.height);
            for (const Cell c : bird.region) {
                std::vector<Cell>& options = perCell[cellIndex(c)];
                options.push_back(c);
                for (Move m : {Move::North, Move::South, Move::East, Move::West})
                    if (bird.roams(neighbour(c, m))) options.push_back(neighbour(c, m));
            }
        }
    }

    std::size_t cellIndex(Cell c) const { return std::size_t(c.x) + std::size_t(scenario.width) * c.y; }

    /// The product state of (s, q), or kUnknownState.
    planner::StateId lookup(const GardenState& s, std::uint32_t q) const {
        const std::optional<planner::StateId> id = garden.find(s);
        return id ? productIndex[std::size_t(*id) * pdfa.numStates() + q] : kUnknownState;
    }

    /// The PDFA symbol of a label over the scenario's flower kinds.
    std::uint32_t symbol(planner::Label label) const {
        std::uint32_t out = 0;
        for (std::size_t i = 0; i < symbolBit.size(); ++i)
            if (symbolBit[i] >= 0 && ((label >> i) & 1u)) out |= 1u << symbolBit[i];
        return out;
    }

    Move actuate(Move intendedMove, base::CounterRng& rng) const {
        if (intendedMove == Move::Stay) return Move::Stay;
        const double u = rng.uniform();
        if (u < intended) return intendedMove;
        const double side = (1 - intended) / 3;
        const auto [first, second] = perpendicular(intendedMove);
        if (u < intended + side) return first;
        if (u < intended + 2 * side) return second;
        return Move::Stay;
    }

    /// Each bird's next cell, bird by bird: one draw each.
    void birdSteps(const std::vector<Cell>& birds, std::vector<Cell>& targets, base::CounterRng& rng) const {
        targets.resize(birds.size());
        for (std::size_t b = 0; b < birds.size(); ++b) {
            POPLAR_ASSERT(scenario.birds[b].roams(birds[b]), "a bird left its region");
            const std::vector<Cell>& options = birdOptions[b][cellIndex(birds[b])];
            targets[b] = options[rng.below(options.size())];
        }
    }

    Weather weatherStep(Weather w, base::CounterRng& rng) const {
        const std::vector<double>& change = w.raining ? scenario.rainStop : scenario.rainStart;
        if (rng.uniform() < change[w.count]) return {!w.raining, 0};
        return {w.raining, std::min(w.count + 1, static_cast<int>(change.size()) - 1)};
    }

    const Scenario& scenario;
    const GardenMdp& garden;
    const planner::Product& product;
    const planner::Pdfa& pdfa;
    const RolloutPolicy& policy;
    FlightParams flight;
    double intended;
    WindField wind;
    std::vector<Cell> birdStarts;
    std::vector<planner::StateId> productIndex;  // s * |Q| + q -> product state
    std::vector<int> symbolBit;                  // flower kind -> PDFA proposition bit, or -1
    std::vector<ActionKind> actions;             // per product action id
    // Per bird, per cell of its region: stay, then its neighbours in the region.
    std::vector<std::vector<std::vector<Cell>>> birdOptions;
};

namespace {

using Model = PhysicsExecutor::Model;

/// One thread's world and the rollouts in flight in its slots.
class PhysicsWorker final : public RolloutWorker {
  public:
    PhysicsWorker(const Model& model, int slots)
        : m_(model), world_(model.scenario, slots, model.flight), slots_(static_cast<std::size_t>(slots)) {}

    void run(std::uint64_t seed, std::uint64_t begin, std::uint64_t end, const RecordOptions& record,
             RolloutSink& sink) override {
        record_ = record;
        record_.trajectory |= record.poses;
        seed_ = seed;
        next_ = begin;
        end_ = end;
        for (int k = 0; k < world_.slots(); ++k) startNext(k);
        for (;;) {
            bool anyFlying = false;
            for (int k = 0; k < world_.slots(); ++k) {
                Slot& slot = slots_[std::size_t(k)];
                while (slot.active && !decide(k)) {
                    finish(slot, sink);
                    startNext(k);
                }
                anyFlying |= slot.flying;
            }
            if (!anyFlying) break;
            for (int p = 0; p < world_.physicsStepsPerDecision(); ++p) {
                world_.step();
                if (record_.poses)
                    for (int k = 0; k < world_.slots(); ++k)
                        if (slots_[std::size_t(k)].flying) pushSnapshot(k, -1);
            }
            for (int k = 0; k < world_.slots(); ++k)
                if (slots_[std::size_t(k)].flying) observe(k);
        }
    }

  private:
    struct Slot {
        bool active = false;
        bool flying = false;  // commanded for the current decision step
        base::CounterRng rng{0, 0};
        RolloutRecord record;
        std::uint32_t component = 0;
        std::uint32_t q = 0;
        GardenState state;
        bool failed = false;  // the last step failed (bee.failure)
        Weather nextWeather;
        std::vector<Cell> birdTargets;
        planner::ActionId action = 0;
        Trajectory trajectory;
        GardenTrace* trace = nullptr;  // the garden part of `trajectory`, when trajectories are recorded
    };

    /// Starts the next rollout of the block in slot k, or leaves the slot idle when the block is done.
    void startNext(int k) {
        Slot& slot = slots_[std::size_t(k)];
        slot.active = next_ < end_;
        if (!slot.active) return;
        const std::uint64_t index = next_++;
        slot.rng = base::CounterRng(seed_, index);
        slot.record = RolloutRecord{};
        slot.record.index = index;
        slot.trajectory.clear();
        if (record_.trajectory) {
            slot.trace = std::any_cast<GardenTrace>(&slot.trajectory.world);
            if (!slot.trace) slot.trace = &slot.trajectory.world.emplace<GardenTrace>();
            slot.trace->states.clear();
            slot.trace->poses.clear();
        }
        world_.resetSlot(k, m_.scenario.beeStart, m_.birdStarts);
        slot.state.bee = world_.beeCell(k);
        readBirds(k);
        slot.state.weather = Weather{false, 0};
        slot.state.battery = m_.scenario.battery;
        slot.failed = false;
        slot.component = m_.policy.drawComponent(slot.rng);
        slot.q = m_.pdfa.initial();
        observeLabel(k);
        if (record_.poses) pushSnapshot(k, 0);
    }

    /// Reads the birds' cells of slot k off the physics into its state.
    void readBirds(int k) {
        std::vector<Cell>& birds = slots_[std::size_t(k)].state.birds;
        birds.resize(world_.birds());
        for (std::size_t b = 0; b < birds.size(); ++b) birds[b] = world_.birdCell(k, b);
    }

    /// Reads the label of the slot's current state off the physics and moves the automaton.
    void observeLabel(int k) {
        Slot& slot = slots_[std::size_t(k)];
        const bool visible = !slot.state.weather.raining && !slot.state.birdOnBee();
        const planner::Label label = visible ? world_.flowersAt(k) : 0;
        slot.q = m_.pdfa.next(slot.q, m_.symbol(label));
        if (record_.trajectory) {
            slot.trace->states.push_back(slot.state);
            slot.trajectory.labels.push_back(label);
            slot.trajectory.pdfaStates.push_back(slot.q);
        }
    }

    /// Chooses and starts the slot's next action; false when the rollout ends (stop or off-model).
    bool decide(int k) {
        Slot& slot = slots_[std::size_t(k)];
        const planner::StateId x = m_.lookup(slot.state, slot.q);
        if (record_.trajectory) slot.trajectory.productStates.push_back(x);
        if (x == kUnknownState) {
            slot.record.offModel = true;
            return false;
        }
        const planner::RowId row = m_.policy.choose(slot.component, x, slot.rng);
        slot.action = m_.product.model.action(row);
        ++slot.record.steps;
        if (record_.trajectory) slot.trajectory.actions.push_back(slot.action);
        const ActionKind kind = m_.actions[slot.action];
        if (kind.stop) {
            if (record_.poses) pushSnapshot(k, static_cast<int>(slot.record.steps));
            return false;
        }
        // One uniform when steps can fail: the step ends the run instead (s_bot; q keeps its state).
        slot.failed = m_.scenario.failure > 0 && slot.rng.uniform() < m_.scenario.failure;
        if (slot.failed) {
            if (record_.poses) pushSnapshot(k, static_cast<int>(slot.record.steps));
            return false;
        }
        const Move move = m_.actuate(kind.move, slot.rng);
        m_.birdSteps(slot.state.birds, slot.birdTargets, slot.rng);
        slot.nextWeather = m_.weatherStep(slot.state.weather, slot.rng);
        const Vec2 wind = m_.wind.sample(slot.rng);
        world_.command(k, move, slot.birdTargets, wind);
        slot.flying = true;
        return true;
    }

    /// Reads the state at the end of the slot's decision step.
    void observe(int k) {
        Slot& slot = slots_[std::size_t(k)];
        slot.flying = false;
        slot.state.bee = world_.beeCell(k);
        readBirds(k);
        slot.state.weather = slot.nextWeather;
        slot.state.battery = m_.actions[slot.action].charge ? m_.scenario.battery : slot.state.battery - 1;
        observeLabel(k);
        if (record_.poses) fillBookkeeping(slot, static_cast<int>(slot.record.steps), slot.trace->poses.back());
    }

    void finish(Slot& slot, RolloutSink& sink) {
        slot.record.finalPdfaState = slot.q;
        slot.record.finalClass = m_.pdfa.classOf(slot.q);
        sink.add(slot.record, record_.trajectory ? &slot.trajectory : nullptr);
        slot.active = false;
    }

    /// The abstract part of a snapshot: the slot's current state, `step` decision steps taken.
    void fillBookkeeping(const Slot& slot, int step, Snapshot& s) const {
        s.step = step;
        s.battery = slot.state.battery;
        s.raining = slot.state.weather.raining;
        s.pdfaState = m_.pdfa.states()[slot.q];
        s.className = m_.pdfa.classNames()[m_.pdfa.classOf(slot.q)];
        s.actionName = slot.record.steps == 0 ? "" : m_.product.model.actionNames()[slot.action];
        s.hidden = slot.state.birdOnBee();
        s.failed = slot.failed;
    }

    /// Appends a snapshot of slot k; step < 0 means "during the current decision step".
    void pushSnapshot(int k, int step) {
        Slot& slot = slots_[std::size_t(k)];
        Snapshot& s = slot.trace->poses.emplace_back();
        world_.fillSnapshot(k, s);
        fillBookkeeping(slot, step < 0 ? static_cast<int>(slot.record.steps) - 1 : step, s);
    }

    const Model& m_;
    GardenWorld world_;
    std::vector<Slot> slots_;
    RecordOptions record_;
    std::uint64_t seed_ = 0, next_ = 0, end_ = 0;
};

/// Keeps the one rollout of a replay.
class ReplaySink final : public RolloutSink {
  public:
    void add(const RolloutRecord& record, Trajectory* trajectory) override {
        replayed.record = record;
        replayed.trajectory = std::move(*trajectory);
    }
    ReplayedRollout replayed;
};

}  // namespace

PhysicsExecutor::PhysicsExecutor(const Scenario& scenario, const GardenMdp& garden, const planner::Product& product,
                                 const planner::Pdfa& pdfa, const RolloutPolicy& policy, ExecutorOptions options)
    : options_(options) {
    POPLAR_ASSERT(options.slots >= 1, "a world needs at least one slot");
    GardenWorld probe(scenario, 1, options.flight);  // throws InputError when the scenario cannot be simulated
    model_ = std::make_unique<Model>(scenario, garden, product, pdfa, policy, options.flight);
}

PhysicsExecutor::~PhysicsExecutor() = default;

std::unique_ptr<RolloutWorker> PhysicsExecutor::makeWorker() const {
    return std::make_unique<PhysicsWorker>(*model_, options_.slots);
}

std::uint32_t PhysicsExecutor::numClasses() const { return model_->pdfa.numClasses(); }

ReplayedRollout PhysicsExecutor::replay(std::uint64_t seed, std::uint64_t index, bool recordPoses) const {
    PhysicsWorker worker(*model_, 1);
    ReplaySink sink;
    worker.run(seed, index, index + 1, RecordOptions{true, recordPoses}, sink);
    return std::move(sink.replayed);
}

}  // namespace poplar::sim
