#pragma once
/// \file
/// The one way to make a rollout engine: by name, for a policy on a product. "model" (ModelSampler, which samples
/// the product itself) works for every model; a world adds its own engines by deriving (the garden adds
/// "physics", its Box2D executor: sim::GardenEngines). The CLI's simulate and validate and the regression runner
/// make their engines through this interface only, so a second world plugs in without touching them.

#include <memory>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/product/product.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/rollout_policy.h"

namespace poplar::sim {

class EngineFactory {
  public:
    virtual ~EngineFactory() = default;

    /// The names makeEngine() accepts, the world's own engines first. This class's: "model".
    virtual std::vector<std::string> engineNames() const;
    /// Engine `name` rolling out `policy` on `product`, the product of the world's MDP with `pdfa`; all three must
    /// outlive the engine. Throws InputError for a name that engineNames() does not list.
    virtual std::unique_ptr<RolloutEngine> makeEngine(const std::string& name, const planner::Product& product,
                                                      const planner::Pdfa& pdfa, const RolloutPolicy& policy) const;

    /// Whether engineNames() lists `name`.
    bool hasEngine(const std::string& name) const;
};

}  // namespace poplar::sim
