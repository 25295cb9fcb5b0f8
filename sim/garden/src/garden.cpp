#include "poplar/garden/garden.h"

#include <utility>

namespace poplar::sim {

Garden::Garden(Scenario scenario) : scenario_(std::move(scenario)), garden_(scenario_), engines_(scenario_, garden_) {}

WorldFormat gardenFormat() {
    return {"garden", [](const std::string& text, const std::string& file) -> std::unique_ptr<World> {
                return std::make_unique<Garden>(parseScenario(text, file));
            }};
}

}  // namespace poplar::sim
