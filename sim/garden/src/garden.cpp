#include "poplar/garden/garden.h"

#include <utility>

namespace poplar::sim {

struct Garden::Stored {
    explicit Stored(const Scenario& scenario) : garden(scenario), engines(scenario, garden) {}
    GardenMdp garden;
    GardenEngines engines;  // refers to garden
};

Garden::Garden(Scenario scenario) : scenario_(std::move(scenario)) {}

Garden::~Garden() = default;

const Garden::Stored& Garden::stored() const {
    std::call_once(storedOnce_, [&] { stored_ = std::make_unique<const Stored>(scenario_); });
    return *stored_;
}

const GardenMdp& Garden::gardenMdp() const { return stored().garden; }

const planner::MdpRows& Garden::rows() const {
    std::call_once(rowsOnce_, [&] {
        if (GardenRows::supports(scenario_))
            rows_ = std::make_unique<const GardenRows>(scenario_);
        else
            rows_ = std::make_unique<const planner::StoredMdpRows>(mdp());
    });
    return *rows_;
}

std::vector<std::string> Garden::engineNames() const { return stored().engines.engineNames(); }

std::unique_ptr<RolloutEngine> Garden::makeEngine(const std::string& name, const planner::Product& product,
                                                  const planner::Pdfa& pdfa, const RolloutPolicy& policy) const {
    return stored().engines.makeEngine(name, product, pdfa, policy);
}

WorldFormat gardenFormat() {
    return {"garden", [](const std::string& text, const std::string& file) -> std::unique_ptr<World> {
                return std::make_unique<Garden>(parseScenario(text, file));
            }};
}

}  // namespace poplar::sim
