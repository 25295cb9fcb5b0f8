#include "poplar/rollout/engine_factory.h"

#include <algorithm>

#include "poplar/base/errors.h"
#include "poplar/rollout/model_sampler.h"

namespace poplar::sim {

std::vector<std::string> EngineFactory::engineNames() const { return {"model"}; }

std::unique_ptr<RolloutEngine> EngineFactory::makeEngine(const std::string& name, const planner::Product& product,
                                                         const planner::Pdfa& /*pdfa*/,
                                                         const RolloutPolicy& policy) const {
    if (name != "model") {
        std::string names;
        for (const std::string& n : engineNames()) names += (names.empty() ? "" : ", ") + n;
        throw base::InputError("unknown rollout engine '" + name + "' (this model has: " + names + ")");
    }
    return std::make_unique<ModelSampler>(product, policy);
}

bool EngineFactory::hasEngine(const std::string& name) const {
    const std::vector<std::string> names = engineNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace poplar::sim
