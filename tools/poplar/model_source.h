#pragma once
// Where a command's model comes from: a garden scenario, or PRISM explicit files plus a PDFA (or a preference
// specification compiled to one).

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "poplar/automata/pdfa.h"
#include "poplar/base/errors.h"
#include "poplar/garden/garden_engines.h"
#include "poplar/garden/garden_mdp.h"
#include "poplar/garden/garden_rows.h"
#include "poplar/garden/scenario.h"
#include "poplar/model/labeled_mdp.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/product.h"
#include "poplar/rollout/engine_factory.h"
#include "pref_options.h"

namespace poplar::cli {

struct ModelOptions {
    std::string scenario;
    std::string tra, lab, sta, pdfa;
    std::uint64_t maxMemoryMiB = 0;  ///< --max-memory; 0: base::defaultMemoryBudget()
    PrefOptionTexts prefs;           ///< for a preference specification as --pdfa or as the scenario's preferences
};

/// Adds the positional SCENARIO, --tra/--lab/--sta/--pdfa, --max-memory and the preference specification options to
/// a subcommand.
void addModelOptions(CLI::App& cmd, ModelOptions& options);

/// A loaded model: the labeled MDP, its PDFA, and for scenarios the scenario and its garden MDP, stored or (for
/// `plan` on the implicit product) generated on demand.
struct LoadedModel {
    std::optional<sim::Scenario> scenario;
    std::unique_ptr<sim::GardenMdp> garden;
    std::unique_ptr<sim::GardenRows> gardenRows;  ///< instead of `garden` when loaded with GardenModel::generated
    std::unique_ptr<planner::LabeledMdp> imported;
    std::unique_ptr<planner::Pdfa> pdfa;
    double mdpSeconds = 0;
    std::uint64_t memoryBudget = UINT64_MAX;  ///< bytes the MDP, the product and the solver's arrays may take
    std::string traFile;                      ///< the .tra file of an imported model

    /// The stored MDP (not available when the garden's rows are generated).
    const planner::LabeledMdp& mdp() const;
    /// Whether the MDP is stored (mdp() is available).
    bool stored() const { return !gardenRows; }
    /// A short name for messages and file names.
    std::string name() const;
    /// The file (and line) the model comes from, for messages about its size.
    base::SourceLocation where() const;
};

/// Sets a product build's memory budget (the model's) and the model's file and line for its LimitErrors.
void limitProduct(const LoadedModel& model, planner::ProductOptions& options);

/// Checks a command's options against a model whose scenario and PDFA are read but whose MDP is not built yet
/// (mdp() is not available): the output folder, option values that depend on the PDFA.
using EarlyCheck = std::function<void(const LoadedModel&)>;

/// How a scenario's garden MDP is made: stored (GardenMdp), or generated on demand (GardenRows) when the garden
/// is acyclic, and stored otherwise.
enum class GardenModel { stored, generated };

/// Loads per the options: reads the scenario and the PDFA, runs `check` on them, then builds the garden MDP (as
/// `garden` says) or imports the PRISM files. Throws InputError for a missing or conflicting source.
LoadedModel loadModel(const ModelOptions& options, const EarlyCheck& check = {},
                      GardenModel garden = GardenModel::stored);

/// Replaces a generated garden MDP by the stored one (when its product needs storing after all).
void storeGarden(LoadedModel& model);

/// The model's rollout engines, made by name: for a scenario the garden's ("physics", with `physics` options, and
/// "model"), for PRISM files "model" only. The factory refers to the model, which must outlive it.
std::unique_ptr<sim::EngineFactory> engineFactory(const LoadedModel& model, const sim::ExecutorOptions& physics = {});

}  // namespace poplar::cli
