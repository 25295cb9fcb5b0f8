#pragma once
/// \file
/// The garden's rollout engines: "physics" (PhysicsExecutor: the Box2D garden of a scenario) and "model".

#include <memory>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/physics_executor.h"
#include "poplar/garden/scenario.h"
#include "poplar/product/product.h"
#include "poplar/rollout/engine_factory.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"

namespace poplar::sim {

class GardenEngines final : public EngineFactory {
  public:
    /// Physics engines fly `simulated` and name the observed states with `garden` (the planner's model, normally
    /// of the same scenario) with `options`; both must outlive the factory and its engines.
    GardenEngines(const Scenario& simulated, const GardenMdp& garden, ExecutorOptions options = {})
        : simulated_(simulated), garden_(garden), options_(options) {}

    /// "physics", "model".
    std::vector<std::string> engineNames() const override;
    std::unique_ptr<RolloutEngine> makeEngine(const std::string& name, const planner::Product& product,
                                              const planner::Pdfa& pdfa, const RolloutPolicy& policy) const override;

  private:
    const Scenario& simulated_;
    const GardenMdp& garden_;
    ExecutorOptions options_;
};

}  // namespace poplar::sim
