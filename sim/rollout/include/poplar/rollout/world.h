#pragma once
/// \file
/// A world read from a scenario file, as the regression runner sees it: a name, the labeled MDP the planner plans
/// on, the preference file and stochastic order the scenario names, and the world's rollout engines. The runner reads
/// scenario files through a WorldFormat only, so a second world plugs into the regression suite by providing one (the
/// garden's: sim::gardenFormat()).

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "poplar/model/labeled_mdp.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/stochastic_order.h"
#include "poplar/rollout/engine_factory.h"

namespace poplar::sim {

class World : public EngineFactory {
  public:
    /// The scenario's name (reports, file names).
    virtual const std::string& name() const = 0;
    /// The abstract model the planner plans on, stored (for the stored product and rollouts). A world may build
    /// it on first use; the call is then safe from several threads.
    virtual const planner::LabeledMdp& mdp() const = 0;
    /// The same model read state by state, for the implicit product: mdp()'s rows, or rows the world generates
    /// on demand without storing mdp() (the garden's, when it is acyclic).
    virtual const planner::MdpRows& rows() const = 0;
    /// The preference (PDFA) file the scenario names, resolved against the scenario's folder; "" when none.
    virtual const std::string& preferences() const = 0;
    /// The stochastic order the scenario asks for (its `order:`), if any.
    virtual std::optional<planner::StochasticOrder> order() const = 0;
    /// What ends the planner's Assumption 1 error for this scenario: how to make every run end (the garden's:
    /// give bee.failure a positive probability); "" when there is nothing to suggest.
    virtual std::string assumptionHint() const { return ""; }
};

/// How the scenario files of one kind of world are recognised and read.
struct WorldFormat {
    /// A YAML file is a scenario of this world when its top level has this key (the garden's: "garden").
    std::string topLevelKey;
    /// Reads the world of a scenario file's text; throws InputError naming the file, line and key of a problem.
    std::function<std::unique_ptr<World>(const std::string& text, const std::string& file)> read;
};

}  // namespace poplar::sim
