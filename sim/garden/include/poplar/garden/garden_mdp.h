#pragma once
/// \file
/// The planner's abstract view of a garden scenario: the terminating labeled MDP of docs/garden.md (actions N,
/// S, E, W, T, C, stop; hiding; battery; weather; labels; several birds, obstacles, chargers, failures), reachable
/// part only.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/labeled_mdp.h"

namespace poplar::sim {

namespace detail {
class GardenSpace;
}

/// Weather: dry for `count` steps (raining = false) or raining for `count` steps.
struct Weather {
    bool raining = false;
    int count = 0;
    friend bool operator==(const Weather&, const Weather&) = default;
};

/// One abstract garden state (not the termination state).
struct GardenState {
    Cell bee;
    std::vector<Cell> birds;  ///< one cell per bird, in the scenario's order
    Weather weather;
    int battery = 0;
    friend bool operator==(const GardenState&, const GardenState&) = default;

    /// Whether some bird is in the bee's cell (the bee hides, and no flower is seen).
    bool birdOnBee() const;
};

/// The abstract garden MDP with its state encoding (for the simulator to map observed states to MDP states).
/// States 0..n-1 are the reachable abstract states in breadth-first order from the start state (so the initial
/// state is 0); state n is the termination state s_bot. GardenRows (garden_rows.h) is the same MDP generated on
/// demand. Actions are named N, S, E, W, T, stop and, when the
/// garden has chargers, C. With chargers the MDP has cycles (charging restores the battery).
class GardenMdp {
  public:
    /// Builds the reachable MDP of `scenario` (bee.intended is the planner's actuation probability), discovering
    /// its states on up to `threads` threads (the MDP does not depend on it). Throws LimitError at the scenario's
    /// `garden:` line when its abstract state space is too large to index, or when the MDP, counted before it is
    /// allocated, would take more than `maxBytes` (estimateBytes).
    explicit GardenMdp(const Scenario& scenario, std::uint64_t maxBytes = UINT64_MAX, std::size_t threads = 1);

    /// The bytes an MDP of these sizes with `birds` birds takes: the sparse model, a label and a state name per
    /// state (and, with several birds, the state's bird cells).
    static std::uint64_t estimateBytes(std::uint64_t states, std::uint64_t rows, std::uint64_t transitions,
                                       std::uint64_t birds = 1);

    const planner::LabeledMdp& mdp() const { return mdp_; }
    /// The MDP state of an abstract state, if it is reachable.
    std::optional<planner::StateId> find(const GardenState& s) const;
    /// The abstract state of MDP state id (asserts id is not the terminal state).
    const GardenState& state(planner::StateId id) const {
        POPLAR_ASSERT(id < states_.size(), "GardenMdp::state of the terminal state or out of range");
        return states_[id];
    }
    /// The labels of an abstract state per the spec (flower under the bee, dry, no bird in the bee's cell).
    static planner::Label labelOf(const Scenario& scenario, const GardenState& s);
    /// A readable name such as "bee(0,0) bird(3,1) D0 b12" (one "bird(x,y)" per bird).
    static std::string nameOf(const GardenState& s);
    /// What to tell a user whose garden violates Assumption 1 (some policy never ends the run): with chargers and
    /// bee.failure 0 the bee can charge forever, so "set bee.failure > 0"; "" when the scenario is not such a one.
    static std::string assumptionHint(const Scenario& scenario);

  private:
    std::shared_ptr<const detail::GardenSpace> space_;  // the states' numbering and rows
    std::vector<GardenState> states_;                   // per non-terminal MDP state
    planner::LabeledMdp mdp_;

    planner::LabeledMdp build(const Scenario& scenario, std::uint64_t maxBytes);
};

}  // namespace poplar::sim
