#include "poplar/garden/garden_engines.h"

namespace poplar::sim {

std::vector<std::string> GardenEngines::engineNames() const { return {"physics", "model"}; }

std::unique_ptr<RolloutEngine> GardenEngines::makeEngine(const std::string& name, const planner::Product& product,
                                                         const planner::Pdfa& pdfa, const RolloutPolicy& policy) const {
    if (name == "physics")
        return std::make_unique<PhysicsExecutor>(simulated_, garden_, product, pdfa, policy, options_);
    return EngineFactory::makeEngine(name, product, pdfa, policy);
}

}  // namespace poplar::sim
