#include "model_source.h"

#include <chrono>
#include <filesystem>

#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"
#include "poplar/io/preferences.h"
#include "poplar/io/prism_io.h"
#include "poplar/rollout/threads.h"

namespace poplar::cli {

void addModelOptions(CLI::App& cmd, ModelOptions& options) {
    cmd.add_option("scenario", options.scenario, "Garden scenario file (YAML)");
    cmd.add_option("--tra", options.tra, "PRISM explicit transitions (.tra) of a terminating labeled MDP");
    cmd.add_option("--lab", options.lab, "PRISM explicit labels (.lab), with --tra");
    cmd.add_option("--sta", options.sta, "PRISM explicit state names (.sta), optional with --tra");
    cmd.add_option("--pdfa", options.pdfa,
                   "Preferences: a PDFA (YAML) or a specification (.prefs.yaml, .prefltlf); with --tra, or to "
                   "override a scenario's");
    cmd.add_option("--max-memory", options.maxMemoryMiB,
                   "Refuse a model whose MDP, product and solver arrays, each counted before it is allocated, "
                   "would take more than this many MiB (default: the machine's memory, or ulimit -v when smaller)")
        ->check(CLI::PositiveNumber);
    addPrefOptions(cmd, options.prefs);
}

const planner::LabeledMdp& LoadedModel::mdp() const {
    POPLAR_ASSERT(stored(), "LoadedModel::mdp of a garden whose rows are generated");
    return garden ? garden->mdp() : *imported;
}

std::string LoadedModel::name() const {
    if (scenario) return scenario->name;
    return "model";
}

base::SourceLocation LoadedModel::where() const {
    if (scenario) return base::SourceLocation{scenario->sourceFile, scenario->gardenLine, "garden"};
    return base::SourceLocation{traFile, 1, ""};
}

void limitProduct(const LoadedModel& model, planner::ProductOptions& options) {
    options.maxBytes = model.memoryBudget;
    options.source = model.where();
}

namespace {

// The wall-clock seconds that build() takes.
template <class Build>
double timed(Build&& build) {
    const auto start = std::chrono::steady_clock::now();
    build();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Builds the scenario's garden MDP, stored or generated, and times it; its states are discovered on the
// planner's threads (one per core, as makeRequest gives the product and the solver).
void buildGarden(LoadedModel& m, GardenModel how) {
    const auto threads = static_cast<std::size_t>(sim::defaultThreads());
    m.mdpSeconds = timed([&] {
        if (how == GardenModel::generated && sim::GardenRows::supports(*m.scenario))
            m.gardenRows = std::make_unique<sim::GardenRows>(*m.scenario, m.memoryBudget, threads);
        else
            m.garden = std::make_unique<sim::GardenMdp>(*m.scenario, m.memoryBudget, threads);
    });
}

}  // namespace

LoadedModel loadModel(const ModelOptions& o, const EarlyCheck& check, GardenModel garden) {
    LoadedModel m;
    if (!o.scenario.empty()) {
        if (!o.tra.empty() || !o.lab.empty() || !o.sta.empty())
            throw base::InputError("give either a scenario or --tra/--lab, not both");
        m.scenario = sim::loadScenario(o.scenario);
    } else {
        if (o.tra.empty() || o.lab.empty())
            throw base::InputError("no model: give a scenario file, or --tra and --lab with --pdfa");
        if (o.pdfa.empty()) throw base::InputError("--tra/--lab need --pdfa (the preference automaton)");
    }
    const std::string pdfaPath = o.pdfa.empty() ? m.scenario->preferences : o.pdfa;
    if (pdfaPath.empty())
        throw base::InputError(base::SourceLocation{o.scenario, 0, "preferences"},
                               "the scenario names no preference automaton; add the key or give --pdfa");
    m.pdfa = std::make_unique<planner::Pdfa>(planner::loadPreferences(pdfaPath, parsePrefOptions(o.prefs)));
    if (check) check(m);
    m.memoryBudget = base::memoryBudget(o.maxMemoryMiB);
    m.traFile = o.tra;
    if (m.scenario) {
        buildGarden(m, garden);
    } else {
        m.mdpSeconds = timed(
            [&] { m.imported = std::make_unique<planner::LabeledMdp>(planner::importPrism(o.tra, o.lab, o.sta)); });
    }
    return m;
}

void storeGarden(LoadedModel& model) {
    if (model.stored()) return;
    model.gardenRows.reset();
    buildGarden(model, GardenModel::stored);
}

std::unique_ptr<sim::EngineFactory> engineFactory(const LoadedModel& model, const sim::ExecutorOptions& physics) {
    if (model.garden) return std::make_unique<sim::GardenEngines>(*model.scenario, *model.garden, physics);
    return std::make_unique<sim::EngineFactory>();
}

}  // namespace poplar::cli
