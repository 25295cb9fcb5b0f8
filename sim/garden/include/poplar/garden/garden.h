#pragma once
/// \file
/// The garden as a World: one scenario with its abstract MDP and its engines, and the format of garden scenario
/// files (how the regression runner reads them).

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/garden/garden_engines.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/garden_rows.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/rollout/world.h"

namespace poplar::sim {

class Garden final : public World {
  public:
    /// Reads nothing yet: the scenario's abstract MDP (GardenMdp, with the physics engines that fly the same
    /// scenario) and its generated rows (GardenRows) are built when first asked for.
    explicit Garden(Scenario scenario);
    ~Garden() override;
    Garden(const Garden&) = delete;
    Garden& operator=(const Garden&) = delete;

    const Scenario& scenario() const { return scenario_; }
    const GardenMdp& gardenMdp() const;

    const std::string& name() const override { return scenario_.name; }
    const planner::LabeledMdp& mdp() const override { return gardenMdp().mdp(); }
    /// GardenRows for an acyclic garden (no chargers), else the stored MDP's rows.
    const planner::MdpRows& rows() const override;
    const std::string& preferences() const override { return scenario_.preferences; }
    std::optional<planner::StochasticOrder> order() const override { return scenario_.order; }
    std::string assumptionHint() const override { return GardenMdp::assumptionHint(scenario_); }
    std::vector<std::string> engineNames() const override;
    std::unique_ptr<RolloutEngine> makeEngine(const std::string& name, const planner::Product& product,
                                              const planner::Pdfa& pdfa, const RolloutPolicy& policy) const override;

  private:
    struct Stored;  // the GardenMdp and its engines
    Scenario scenario_;
    mutable std::once_flag storedOnce_, rowsOnce_;
    mutable std::unique_ptr<const Stored> stored_;
    mutable std::unique_ptr<const planner::MdpRows> rows_;

    const Stored& stored() const;
};

/// Garden scenario files: a top-level `garden` key; read with parseScenario.
WorldFormat gardenFormat();

}  // namespace poplar::sim
