// poplar plan: product, weighted policies, random weights, exact front; prints a summary (or, with --table all,
// the paper-style table of every policy) and writes DIR/plan.json (and optionally every policy as JSON and CSV).

#include <cstdio>
#include <filesystem>

#include "command.h"
#include "drawing.h"
#include "model_source.h"
#include "output_dir.h"
#include "plan_options.h"
#include "plan_table.h"
#include "policy_file.h"
#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/base/memory_budget.h"
#include "poplar/io/policy_io.h"
#include "poplar/model/mdp_rows.h"
#include "product_estimate.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

struct PlanCommandOptions {
    ModelOptions model;
    PlanOptions plan;
    std::string out;
    bool writePolicies = false;
    std::string plot;
    std::string table = "summary";
    std::string product = "auto";  ///< auto, implicit or stored
};

/// Whether to plan on the implicit product (its transitions never stored): --product implicit, or auto when the
/// MDP is acyclic, the PDFA has at most 64 states and no policies are written (they need the stored product).
bool useImplicit(const PlanCommandOptions& o, const planner::MdpRows& rows, const planner::Pdfa& pdfa) {
    if (o.product == "stored") return false;
    const bool supported = planner::ProductSpace::supports(rows, pdfa);
    if (o.product == "auto") return supported && !o.writePolicies;
    if (o.writePolicies)
        throw base::InputError("--write-policies needs the stored product: give --product stored or auto");
    if (!supported)
        throw base::InputError(
            "--product implicit needs an acyclic MDP (every step other than stop lowers the battery) and a PDFA of "
            "at most 64 states");
    return true;
}

void writePolicies(const std::filesystem::path& dir, const planner::Plan& plan, const LoadedModel& model) {
    const planner::StateNameFn name = productStateNames(plan.product, model);
    auto write = [&](const std::string& stem, const planner::Policy& policy) {
        planner::writePolicyJson(dir / (stem + ".json"), plan.product.model, policy, name);
        planner::writePolicyCsv(dir / (stem + ".csv"), plan.product.model, policy, name);
    };
    for (std::size_t k = 0; k < plan.weighted.size(); ++k)
        write("policy-weights-" + std::to_string(k + 1), plan.weighted[k].policy);
    for (std::size_t k = 0; k < plan.random.size(); ++k)
        write("policy-random-" + std::to_string(k + 1), plan.random[k].policy);
    if (plan.front)
        for (std::size_t k = 0; k < plan.front->vertices.size(); ++k)
            write("policy-vertex-" + std::to_string(k + 1), plan.front->vertices[k].policy);
}

// The front vertices, random-weight and given-weight policies over the non-constant objectives; the first
// --weights policy highlighted.
void writePlot(const Drawing& drawing, const std::filesystem::path& file, const planner::Plan& plan,
               const std::string& name) {
    drawing.writeFrontPlot(file, plan,
                           name + ", " + toString(plan.objectives.order) + " order: Pareto front and planned policies");
    std::printf("wrote %s\n", file.string().c_str());
}

void run(const PlanCommandOptions& o, const GlobalOptions& global) {
    // The garden's rows generated on demand unless the stored product is asked for or needed.
    const bool generated = o.product != "stored" && !o.writePolicies;
    DrawingModule drawing;
    LoadedModel model = loadModel(
        o.model,
        [&](const LoadedModel& m) {  // bad options fail before the work
            checkPlanOptions(o.plan, m);
            checkOutputDir(outputDir(o.out, m.name()));
            if (o.plot.empty()) return;
            probeWritableFolder(std::filesystem::path(o.plot).parent_path());
            drawing.get();  // and so does a missing drawing module
        },
        generated ? GardenModel::generated : GardenModel::stored);
    if (!model.stored() && !planner::ProductSpace::supports(*model.gardenRows, *model.pdfa) && o.product == "auto")
        storeGarden(model);  // a PDFA of more than 64 states: the stored product
    const std::filesystem::path dir = outputDir(o.out, model.name());
    std::optional<planner::StoredMdpRows> storedRows;
    if (model.stored()) storedRows.emplace(model.mdp());
    const planner::MdpRows& rows =
        model.stored() ? static_cast<const planner::MdpRows&>(*storedRows) : *model.gardenRows;
    const planner::MdpSize size = *rows.storedSize();
    std::printf("MDP: %zu states, %zu transitions (%s in %.3f s)\n", size.states, size.transitions,
                model.stored() ? "built" : "generated on demand, indexed", model.mdpSeconds);
    planner::PlanRequest request = makeRequest(o.plan, model);
    const bool implicit = useImplicit(o, rows, *model.pdfa);
    if (!implicit) announceProduct(model, request.productOptions.maxStates, global.verbose);
    ProgressBar bar("product", global.quiet);
    request.productOptions.progress = bar.callback();
    request.frontOptions.progress = bar.callback();
    const planner::Plan plan = implicit ? planner::makePlan(rows, *model.pdfa, request, model.mdpSeconds)
                                        : planner::makePlan(model.mdp(), *model.pdfa, request, model.mdpSeconds);
    std::printf("product%s: %zu states, %llu transitions (%s in %.3f s)\n", implicit ? " (implicit)" : "",
                plan.sizes.productStates, static_cast<unsigned long long>(plan.sizes.productTransitions),
                implicit ? "explored, not stored," : "built", plan.timings.product);
    std::printf("solve: set-up in %.3f s, %zu weighted in %.3f s, %zu random in %.3f s, front in %.3f s\n",
                plan.timings.setup, plan.weighted.size(), plan.timings.weighted, plan.random.size(),
                plan.timings.random, plan.timings.front);
    if (global.verbose)
        std::printf(
            "memory estimate: at most %s at once (the MDP %s, the product %s, then the solver's arrays), "
            "counted before allocation against the limit of %s\n",
            base::formatMiB(plan.memory.peak).c_str(), base::formatMiB(plan.memory.mdp).c_str(),
            base::formatMiB(plan.memory.product).c_str(), base::formatMiB(model.memoryBudget).c_str());
    printPolicies(plan, o.table);

    prepareOutputDir(dir);
    base::writeFileAtomically(dir / "plan.json", planner::planToJson(plan, *model.pdfa, request).dump(2) + "\n");
    if (o.writePolicies) writePolicies(dir, plan, model);
    std::printf("\nwrote %s\n", (dir / "plan.json").string().c_str());
    if (!o.plot.empty()) writePlot(drawing.get(), o.plot, plan, model.name());
}

}  // namespace

void registerPlan(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<PlanCommandOptions>();
    CLI::App* cmd = app.add_subcommand("plan", "Build the product and compute Pareto-optimal policies");
    addModelOptions(*cmd, options->model);
    addPlanOptions(*cmd, options->plan);
    cmd->add_option("--out", options->out, "Output folder (default out/<scenario name>)");
    cmd->add_flag("--write-policies", options->writePolicies, "Also write every policy as JSON and CSV");
    cmd->add_option("--table", options->table,
                    "What to print about the policies: summary (counts, the front's gap, the --weights policies, the "
                    "best policy for each objective) or all (every policy as a row)")
        ->check(CLI::IsMember({"summary", "all"}));
    cmd->add_option("--product", options->product,
                    "auto (default): the implicit product, whose transitions are never stored, when the MDP is "
                    "acyclic and no policies are written, else the stored one; implicit; or stored")
        ->check(CLI::IsMember({"auto", "implicit", "stored"}));
    cmd->add_option("--plot", options->plot,
                    "Write the policies' value vectors as a scatter-plot matrix PNG (front vertices, random and "
                    "given weights; the first --weights policy highlighted)");
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
