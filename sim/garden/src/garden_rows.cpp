#include "poplar/garden/garden_rows.h"

#include "garden_space.h"

namespace poplar::sim {

using planner::StateId;

namespace {

// The levels of an acyclic garden (as levelsOf computes them: the longest path to s_bot): s_bot is level 0, and a
// state of battery b is on level b + 1, since some step of it reaches battery b - 1 unless every step fails
// (with bee.failure 1 the start state is the only state). The states of a battery level are one range of ids, the
// lower battery the later.
planner::Levels gardenLevels(const detail::GardenSpace& space) {
    planner::Levels levels;
    levels.order.reserve(space.numStates() + 1);
    levels.order.push_back(space.terminal());
    levels.start.push_back(1);
    StateId end = space.numStates();
    while (end > 0) {
        // The batteries fall with the id: the level's first state by bisection in [0, end - 1].
        const int battery = space.battery(end - 1);
        StateId begin = 0, last = end - 1;
        while (begin < last) {
            const StateId mid = begin + (last - begin) / 2;
            if (space.battery(mid) > battery)
                begin = mid + 1;
            else
                last = mid;
        }
        for (StateId s = begin; s < end; ++s) levels.order.push_back(s);
        levels.start.push_back(levels.order.size());
        end = begin;
    }
    return levels;
}

}  // namespace

GardenRows::GardenRows(const Scenario& scenario, std::uint64_t maxBytes, std::size_t threads)
    : scenario_(scenario), space_(std::make_unique<const detail::GardenSpace>(scenario_, maxBytes, threads)) {
    if (supports(scenario_)) levels_ = gardenLevels(*space_);
}

GardenRows::~GardenRows() = default;

StateId GardenRows::numStates() const { return space_->numStates() + 1; }

StateId GardenRows::terminal() const { return space_->terminal(); }

const std::vector<std::string>& GardenRows::propositions() const { return space_->propositions(); }

const std::vector<std::string>& GardenRows::actionNames() const { return space_->actionNames(); }

planner::Label GardenRows::label(StateId s) const {
    return s == terminal() ? 0 : GardenMdp::labelOf(scenario_, state(s));
}

std::uint32_t GardenRows::numChoices(StateId s) const { return s == terminal() ? 0 : space_->numChoices(s); }

planner::StateRows GardenRows::rows(StateId s, planner::RowScratch& scratch) const {
    // The entries are written in place (the arrays only grow), the row offsets appended.
    scratch.actions.clear();
    scratch.rowStart.assign(1, 0);
    if (s == terminal()) return scratch.rows();
    if (scratch.successors.size() < space_->maxEntries()) {
        scratch.successors.resize(space_->maxEntries());
        scratch.probabilities.resize(space_->maxEntries());
    }
    StateId* successors = scratch.successors.data();
    double* probabilities = scratch.probabilities.data();
    std::size_t n = 0;  // not a StateId, so that the compiler keeps it in a register while writing successors
    space_->forEachRow(
        s,
        [&](planner::ActionId a) {
            if (!scratch.actions.empty()) scratch.rowStart.push_back(static_cast<std::uint32_t>(n));
            scratch.actions.push_back(a);
        },
        [successors, probabilities, &n](StateId t, double p) {
            successors[n] = t;
            probabilities[n] = p;
            ++n;
        });
    scratch.rowStart.push_back(static_cast<std::uint32_t>(n));
    return scratch.rows();
}

std::string GardenRows::stateName(StateId s) const { return s == terminal() ? "s_bot" : GardenMdp::nameOf(state(s)); }

std::optional<planner::MdpSize> GardenRows::storedSize() const {
    return planner::MdpSize{numStates(), static_cast<std::size_t>(space_->numEntries())};
}

std::uint64_t GardenRows::numRows() const { return space_->numRows(); }

std::uint64_t GardenRows::bytes() const { return space_->bytes() + (levels_ ? levels_->bytes() : 0); }

std::optional<StateId> GardenRows::find(const GardenState& s) const { return space_->find(s); }

GardenState GardenRows::state(StateId s) const {
    POPLAR_ASSERT(s < space_->numStates(), "GardenRows::state of the terminal state or out of range");
    return space_->state(s);
}

}  // namespace poplar::sim
