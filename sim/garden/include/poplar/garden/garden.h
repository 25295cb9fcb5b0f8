#pragma once
/// \file
/// The garden as a World: one scenario with its abstract MDP and its engines, and the format of garden scenario
/// files (how the regression runner reads them).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/garden/garden_engines.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/product/product.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/rollout/world.h"

namespace poplar::sim {

class Garden final : public World {
  public:
    /// Builds the scenario's abstract MDP (GardenMdp); its physics engines fly the same scenario.
    explicit Garden(Scenario scenario);
    Garden(const Garden&) = delete;
    Garden& operator=(const Garden&) = delete;

    const Scenario& scenario() const { return scenario_; }
    const GardenMdp& gardenMdp() const { return garden_; }

    const std::string& name() const override { return scenario_.name; }
    const planner::LabeledMdp& mdp() const override { return garden_.mdp(); }
    const std::string& preferences() const override { return scenario_.preferences; }
    std::optional<planner::StochasticOrder> order() const override { return scenario_.order; }
    std::string assumptionHint() const override { return GardenMdp::assumptionHint(scenario_); }
    std::vector<std::string> engineNames() const override { return engines_.engineNames(); }
    std::unique_ptr<RolloutEngine> makeEngine(const std::string& name, const planner::Product& product,
                                              const planner::Pdfa& pdfa, const RolloutPolicy& policy) const override {
        return engines_.makeEngine(name, product, pdfa, policy);
    }

  private:
    Scenario scenario_;
    GardenMdp garden_;
    GardenEngines engines_;
};

/// Garden scenario files: a top-level `garden` key; read with parseScenario.
WorldFormat gardenFormat();

}  // namespace poplar::sim
