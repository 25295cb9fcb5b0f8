// poplar export: the MDP or the product to PRISM explicit / Storm DRN, the PDFA and its preference graph to DOT.

#include <cstdio>
#include <filesystem>
#include <optional>

#include "command.h"
#include "model_source.h"
#include "output_dir.h"
#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/io/dot.h"
#include "poplar/io/drn_io.h"
#include "poplar/io/prism_io.h"
#include "poplar/product/orders.h"
#include "product_estimate.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

struct ExportOptions {
    ModelOptions model;
    std::string format = "prism";
    std::string what = "product";
    std::string out;
    std::size_t maxStates = 50'000'000;
};

void run(const ExportOptions& o, const GlobalOptions& global) {
    LoadedModel model = loadModel(o.model, [&](const LoadedModel& m) { checkOutputDir(outputDir(o.out, m.name())); });
    const std::filesystem::path dir = outputDir(o.out, model.name());
    const std::string base = o.what;
    if (o.format == "dot") {
        prepareOutputDir(dir);
        base::writeFileAtomically(dir / "pdfa.dot", planner::pdfaToDot(*model.pdfa));
        base::writeFileAtomically(dir / "preferences.dot", planner::preferenceGraphToDot(*model.pdfa));
        std::printf("wrote %s and %s\n", (dir / "pdfa.dot").c_str(), (dir / "preferences.dot").c_str());
        return;
    }
    std::optional<planner::Product> product;  // the views refer to the product and the objectives
    planner::Objectives objectives;
    planner::ExplicitView view;
    if (o.what == "mdp") {
        view = planner::explicitView(model.mdp());
    } else {
        announceProduct(model, o.maxStates, global.verbose);
        ProgressBar bar("product", global.quiet);
        planner::ProductOptions po;
        po.maxStates = o.maxStates;
        limitProduct(model, po);
        po.progress = bar.callback();
        product = planner::buildProduct(model.mdp(), *model.pdfa, po);
        objectives = planner::makeObjectives(*model.pdfa);
        view = planner::explicitView(*product, objectives, *model.pdfa, model.mdp());
    }
    prepareOutputDir(dir);  // after the views checked the names, so that a refused export leaves no folder behind
    if (o.format == "prism")
        planner::exportPrism(view, dir, base);
    else
        planner::exportDrn(view, dir / (base + ".drn"));
    std::printf("wrote %s/%s.%s\n", dir.c_str(), base.c_str(), o.format == "prism" ? "{tra,lab,sta}" : "drn");
}

}  // namespace

void registerExport(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<ExportOptions>();
    CLI::App* cmd = app.add_subcommand("export", "Export the MDP or product (PRISM, DRN) or the PDFA (DOT)");
    addModelOptions(*cmd, options->model);
    cmd->add_option("--format", options->format, "prism, drn or dot")->check(CLI::IsMember({"prism", "drn", "dot"}));
    cmd->add_option("--what", options->what, "mdp or product (prism, drn)")->check(CLI::IsMember({"mdp", "product"}));
    cmd->add_option("--out", options->out, "Output folder (default out/<scenario name>)");
    cmd->add_option("--max-states", options->maxStates, "Refuse products with more states than this")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 32));
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
