// poplar simulate: plans, picks one policy and runs N rollouts of it in the Box2D garden (--engine physics) or
// directly in the product MDP (--engine model); prints the class frequencies next to the planner's prediction
// and writes DIR/simulate.json (and optionally DIR/rollouts.csv, one line per rollout).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "command.h"
#include "distributed.h"
#include "model_source.h"
#include "output_dir.h"
#include "policy_selection.h"
#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/rollout/rollout.h"
#include "poplar/rollout/threads.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

struct SimulateOptions {
    ModelOptions model;
    PolicySelectionOptions selection;
    std::uint64_t rollouts = 10'000;
    std::optional<std::uint64_t> rolloutSeed;
    int threads = 0;  // 0: one per core
    std::string engine = "physics";
    int slots = sim::kDefaultSlots;
    std::string out;
    bool perRollout = false;
};

double frequency(std::uint64_t count, std::uint64_t of) { return of == 0 ? 0.0 : double(count) / double(of); }

void printTable(const sim::RolloutSummary& s, const SelectedPolicy& selected, const planner::Pdfa& pdfa) {
    const std::uint64_t completed = s.rollouts - s.offModel;
    std::printf("\n%-10s %10s %10s %10s %10s\n", "class", "count", "frequency", "predicted", "std.err");
    for (std::size_t c = 0; c < s.classCounts.size(); ++c) {
        const double p = selected.outcomes[c];
        const double se = completed == 0 ? 0.0 : std::sqrt(p * (1 - p) / double(completed));
        std::printf("%-10s %10llu %10.4f %10.4f %10.4f\n", pdfa.classNames()[c].c_str(),
                    static_cast<unsigned long long>(s.classCounts[c]), frequency(s.classCounts[c], completed), p, se);
    }
    std::printf("\n%-18s %10s %10s %10s\n", "objective", "count", "frequency", "predicted");
    for (std::size_t i = 0; i < s.objectiveCounts.size(); ++i)
        std::printf("%-18s %10llu %10.4f %10.4f\n",
                    ("Z" + std::to_string(i + 1) + " " + selected.plan.objectives.names[i]).c_str(),
                    static_cast<unsigned long long>(s.objectiveCounts[i]), frequency(s.objectiveCounts[i], completed),
                    selected.value[i]);
}

nlohmann::json summaryJson(const SimulateOptions& o, const sim::RolloutSummary& s, const SelectedPolicy& selected,
                           const LoadedModel& model, std::uint64_t seed, int threads, int ranks) {
    const planner::Pdfa& pdfa = *model.pdfa;
    const std::uint64_t completed = s.rollouts - s.offModel;
    nlohmann::json counts = nlohmann::json::object(), freq = nlohmann::json::object();
    for (std::size_t c = 0; c < s.classCounts.size(); ++c) {
        counts[pdfa.classNames()[c]] = s.classCounts[c];
        freq[pdfa.classNames()[c]] = frequency(s.classCounts[c], completed);
    }
    nlohmann::json objectives = nlohmann::json::array();
    for (std::size_t i = 0; i < s.objectiveCounts.size(); ++i)
        objectives.push_back({{"name", selected.plan.objectives.names[i]},
                              {"count", s.objectiveCounts[i]},
                              {"frequency", frequency(s.objectiveCounts[i], completed)},
                              {"predicted", selected.value[i]}});
    nlohmann::json j;
    j["model"] = model.name();
    if (model.scenario) j["scenario"] = model.scenario->sourceFile;
    j["engine"] = o.engine;
    j["rollouts"] = s.rollouts;
    j["seed"] = seed;
    j["threads"] = threads;
    j["ranks"] = ranks;
    if (o.engine == "physics") j["slots"] = o.slots;
    j["policy"] = selected.toJson(pdfa);
    j["classes"] = pdfa.classNames();
    j["order"] = toString(selected.plan.objectives.order);
    j["counts"] = counts;
    j["frequencies"] = freq;
    j["objectives"] = objectives;
    j["completed"] = completed;
    j["off_model"] = {{"count", s.offModel},
                      {"first_index", s.firstOffModel ? nlohmann::json(*s.firstOffModel) : nlohmann::json()}};
    j["mean_steps"] = frequency(s.totalSteps, s.rollouts);
    j["seconds"] = s.seconds;
    j["rollouts_per_second"] = s.seconds > 0 ? double(s.rollouts) / s.seconds : 0.0;
    j["per_rollout"] = o.perRollout ? nlohmann::json("rollouts.csv") : nlohmann::json();
    return j;
}

void writePerRollout(const std::filesystem::path& path, const sim::RolloutSummary& s, const planner::Pdfa& pdfa) {
    base::AtomicFile file(path);
    std::ostream& out = file.stream();
    out << "index,class,steps,off_model\n";
    for (const sim::RolloutRecord& r : s.records)
        out << r.index << ',' << pdfa.classNames()[r.finalClass] << ',' << r.steps << ',' << (r.offModel ? 1 : 0)
            << '\n';
    file.commit();
}

void run(const SimulateOptions& o, const GlobalOptions& global) {
    const Job& job = *global.job;
    const LoadedModel model = job.rootFirst([&] {
        return loadModel(o.model, [&](const LoadedModel& m) {  // bad options fail before the work
            if (o.engine == "physics" && !m.scenario)
                throw base::InputError(
                    "--engine physics needs a garden scenario (PRISM models can only use --engine model)");
            checkSelection(o.selection, m, true);
            if (job.isRoot()) checkOutputDir(outputDir(o.out, m.name()));
        });
    });
    std::optional<SelectedPolicy> selected;
    {
        ProgressBar bar("plan", global.quiet);
        selected.emplace(selectPolicy(model, o.selection, bar.callback()));
    }
    const planner::Plan& plan = selected->plan;
    if (job.isRoot())
        std::printf("product: %u states, %zu transitions; policy: %s\n", plan.product.model.numStates(),
                    plan.product.model.numTransitions(), selected->name.c_str());

    const sim::RolloutPolicy policy = selected->rolloutPolicy();
    const std::unique_ptr<sim::EngineFactory> engines = engineFactory(model, {.slots = o.slots, .flight = {}});
    const std::unique_ptr<sim::RolloutEngine> engine = engines->makeEngine(o.engine, plan.product, *model.pdfa, policy);

    const int threads = sim::threadsOrDefault(o.threads);
    const std::uint64_t seed = o.rolloutSeed.value_or(o.selection.plan.seed);
    sim::RolloutOptions ro;
    ro.seed = seed;
    const RolloutRange share = job.share(o.rollouts);  // this rank's rollouts
    ro.first = share.first;
    ro.rollouts = share.count;
    ro.threads = threads;
    ro.keepRecords = o.perRollout;
    sim::RolloutSummary summary;
    {
        ProgressBar bar("rollouts", global.quiet);
        ro.progress = bar.callback();
        summary = sim::runRollouts(*engine, plan.objectives, ro);
    }
    job.reduce(summary);
    if (!job.isRoot()) return;  // rank 0 prints and writes the totals
    std::printf("%llu %s rollouts (seed %llu) on %d threads in %.3f s (%.0f rollouts/s)\n",
                static_cast<unsigned long long>(summary.rollouts), o.engine.c_str(),
                static_cast<unsigned long long>(seed), threads, summary.seconds,
                summary.seconds > 0 ? double(summary.rollouts) / summary.seconds : 0.0);
    printTable(summary, *selected, *model.pdfa);
    if (summary.offModel > 0)
        std::printf("\nwarning: %llu rollouts left the model (first: rollout %llu); they are not counted above\n",
                    static_cast<unsigned long long>(summary.offModel),
                    static_cast<unsigned long long>(*summary.firstOffModel));

    const std::filesystem::path dir = outputDir(o.out, model.name());
    prepareOutputDir(dir);
    base::writeFileAtomically(dir / "simulate.json",
                              summaryJson(o, summary, *selected, model, seed, threads, job.size()).dump(2) + "\n");
    if (o.perRollout) writePerRollout(dir / "rollouts.csv", summary, *model.pdfa);
    std::printf("\nwrote %s\n", (dir / "simulate.json").string().c_str());
    if (o.perRollout) std::printf("wrote %s\n", (dir / "rollouts.csv").string().c_str());
}

}  // namespace

void registerSimulate(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "Run rollouts of one planned policy and compare with the plan");
    addModelOptions(*cmd, options->model);
    addPolicySelectionOptions(*cmd, options->selection);
    cmd->add_option("--rollouts", options->rollouts, "Number of rollouts")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1'000'000'000'000}));
    cmd->add_option("--rollout-seed", options->rolloutSeed,
                    "Seed of the rollouts (default: --seed); rollout i uses the random stream (seed, i)");
    cmd->add_option("--threads", options->threads, "Threads (default: one per core)")->check(CLI::Range(1, 1024));
    cmd->add_option("--engine", options->engine, "physics (the Box2D garden) or model (the product MDP)")
        ->check(CLI::IsMember({"physics", "model"}));
    cmd->add_option("--slots", options->slots, "Physics: rollouts per Box2D world, in lockstep")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--out", options->out, "Output folder (default out/<scenario name>)");
    cmd->add_flag("--per-rollout", options->perRollout, "Also write rollouts.csv: index, class, steps, off_model");
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
