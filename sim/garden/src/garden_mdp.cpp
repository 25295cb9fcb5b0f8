#include "poplar/garden/garden_mdp.h"

#include <algorithm>
#include <utility>

#include "garden_space.h"
#include "poplar/base/memory_budget.h"
#include "poplar/model/sparse_model.h"

namespace poplar::sim {

using planner::Label;
using planner::StateId;

bool GardenState::birdOnBee() const { return std::find(birds.begin(), birds.end(), bee) != birds.end(); }

GardenMdp::GardenMdp(const Scenario& scenario, std::uint64_t maxBytes, std::size_t threads)
    : space_(std::make_shared<const detail::GardenSpace>(scenario, UINT64_MAX, threads)),
      mdp_(build(scenario, maxBytes)) {}

std::uint64_t GardenMdp::estimateBytes(std::uint64_t states, std::uint64_t rows, std::uint64_t transitions,
                                       std::uint64_t birds) {
    // A name such as "bee(10,12) bird(3,1) R2 b40" outgrows the short-string buffer: its heap block counts too,
    // 12 more characters (" bird(xx,yy)") per further bird; the state's bird cells are on the heap too.
    const std::uint64_t extraBirds = birds > 1 ? birds - 1 : 0;
    const std::uint64_t bytesPerName = sizeof(std::string) + 32 + 12 * extraBirds;
    const std::uint64_t bytesPerBirds = sizeof(Cell) * birds;
    return states * (planner::SparseModel::kBytesPerState + sizeof(Label) + bytesPerName + bytesPerBirds) +
           rows * planner::SparseModel::kBytesPerRow + transitions * planner::SparseModel::kBytesPerEntry;
}

planner::LabeledMdp GardenMdp::build(const Scenario& sc, std::uint64_t maxBytes) {
    const detail::GardenSpace& space = *space_;
    const StateId terminal = space.terminal();
    // Counted, not yet allocated: refuse what would not fit.
    const std::uint64_t rows = space.numRows(), entries = space.numEntries();
    const std::uint64_t bytes = estimateBytes(terminal + 1, rows, entries, sc.birds.size());
    if (bytes > maxBytes)
        throw base::LimitError(base::SourceLocation{sc.sourceFile, sc.gardenLine, "garden"},
                               "the garden MDP would have " + std::to_string(terminal + 1) + " states, " +
                                   std::to_string(rows) + " choices and " + std::to_string(entries) +
                                   " transitions, about " + base::formatMiB(bytes) + ", more than the limit of " +
                                   base::formatMiB(maxBytes) +
                                   " (--max-memory; default: the machine's memory or ulimit -v); shrink the grid, "
                                   "the birds' regions or the battery");

    // The rows, state by state in discovery order; s_bot comes last.
    planner::SparseModelBuilder builder;
    builder.reserve(terminal + 1, rows, entries);
    for (const std::string& name : space.actionNames()) builder.actionId(name);
    builder.setMergeDuplicates(false);  // the step tables yield distinct successors
    std::vector<Label> labels;
    std::vector<std::string> names;
    labels.reserve(terminal + 1);
    names.reserve(terminal + 1);
    states_.reserve(terminal);
    for (StateId id = 0; id < terminal; ++id) {
        builder.startState();
        space.forEachRow(
            id, [&](planner::ActionId a) { builder.startRow(a); },
            [&](StateId t, double p) { builder.addEntry(t, p); });
        const GardenState& s = states_.emplace_back(space.state(id));
        labels.push_back(labelOf(sc, s));
        names.push_back(nameOf(s));
    }
    builder.startState();
    labels.push_back(0);
    names.emplace_back("s_bot");
    return planner::LabeledMdp(std::move(builder).build(0), space.propositions(), std::move(labels), terminal,
                               std::move(names));
}

std::optional<StateId> GardenMdp::find(const GardenState& s) const { return space_->find(s); }

Label GardenMdp::labelOf(const Scenario& scenario, const GardenState& s) {
    if (s.weather.raining || s.birdOnBee()) return 0;
    const int kind = scenario.flowerAt(s.bee);
    return kind < 0 ? 0 : Label{1} << kind;
}

std::string GardenMdp::assumptionHint(const Scenario& scenario) {
    if (scenario.chargers.empty() || scenario.failure > 0) return "";
    return "With chargers and bee.failure 0 the bee can charge forever; give bee.failure a positive probability "
           "(the chance that a step ends the run, e.g. 0.01) in " +
           (scenario.sourceFile.empty() ? std::string("the scenario") : scenario.sourceFile);
}

std::string GardenMdp::nameOf(const GardenState& s) {
    auto cell = [](Cell c) { return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")"; };
    std::string out = "bee" + cell(s.bee);
    for (Cell b : s.birds) out += " bird" + cell(b);
    return out + " " + (s.weather.raining ? "R" : "D") + std::to_string(s.weather.count) + " b" +
           std::to_string(s.battery);
}

}  // namespace poplar::sim
