#pragma once
/// \file
/// The garden's MDP generated on demand (docs/garden.md): the same MDP as the stored GardenMdp, with the same
/// state numbering, labels, names and rows, but a state's rows are generated from the independent parts of a step
/// (bee x birds x weather) when they are read, so its transitions are never stored. Both come from one definition
/// of the garden's steps. What it keeps: the reachable states' dense keys and the key -> state index (12 bytes per
/// reachable state and 4 per abstract state), and the levels. It is the implicit product's input
/// (poplar/product/product_space.h) for gardens without chargers; a garden with chargers has cycles and levels()
/// is nullptr.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/mdp_rows.h"

namespace poplar::sim {

class GardenRows final : public planner::MdpRows {
  public:
    /// Whether the garden is acyclic (no chargers: every step other than stop lowers the battery), so that the
    /// implicit product can plan on it.
    static bool supports(const Scenario& scenario) { return scenario.chargers.empty(); }

    /// Discovers the reachable states of `scenario` as GardenMdp does, on up to `threads` threads (the states,
    /// their numbering and the levels do not depend on it). Throws LimitError at the scenario's `garden:` line when
    /// its abstract state space is too large to index, or when the index and the per-state arrays could take more
    /// than `maxBytes`.
    explicit GardenRows(const Scenario& scenario, std::uint64_t maxBytes = UINT64_MAX, std::size_t threads = 1);
    ~GardenRows() override;

    planner::StateId numStates() const override;
    planner::StateId initial() const override { return 0; }
    planner::StateId terminal() const override;
    const std::vector<std::string>& propositions() const override;
    planner::Label label(planner::StateId s) const override;
    const std::vector<std::string>& actionNames() const override;
    std::uint32_t numChoices(planner::StateId s) const override;
    planner::StateRows rows(planner::StateId s, planner::RowScratch& scratch) const override;
    const planner::Levels* levels() const override { return levels_ ? &*levels_ : nullptr; }
    std::string stateName(planner::StateId s) const override;
    /// Every state is reachable: all states and transitions.
    std::optional<planner::MdpSize> storedSize() const override;
    /// The index, the keys and the levels.
    std::uint64_t bytes() const override;
    /// The number of choices (rows) of all states.
    std::uint64_t numRows() const;

    /// The state of a reachable abstract state.
    std::optional<planner::StateId> find(const GardenState& s) const;
    /// The abstract state of state s (not s_bot).
    GardenState state(planner::StateId s) const;

  private:
    Scenario scenario_;
    std::unique_ptr<const detail::GardenSpace> space_;
    std::optional<planner::Levels> levels_;
};

}  // namespace poplar::sim
