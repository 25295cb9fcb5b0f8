// poplar validate: plans, runs N rollouts of each selected policy (the Box2D garden or the product MDP), compares
// the outcome frequencies with the planner's predictions (intervals, goodness of fit, Holm across policies) and
// writes DIR/report.{json,csv,md} and one chart per policy (DIR/charts/). Exit code 1 when any policy fails.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "command.h"
#include "distributed.h"
#include "drawing.h"
#include "exit_codes.h"
#include "model_source.h"
#include "output_dir.h"
#include "policy_selection.h"
#include "poplar/base/errors.h"
#include "poplar/rollout/threads.h"
#include "poplar/stats/sample_size.h"
#include "poplar/validation/report.h"
#include "poplar/validation/rollout_tally.h"
#include "poplar/validation/validation.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

constexpr std::uint64_t kDefaultRollouts = 10'000;

struct ValidateOptions {
    ModelOptions model;
    PolicySelectionOptions selection;
    std::optional<std::uint64_t> rollouts;
    std::optional<double> epsilon, delta;  // sample size from the Okamoto/Hoeffding bound
    std::optional<std::uint64_t> rolloutSeed;
    std::string engine = "physics";
    int threads = 0;  // 0: one per core
    double alpha = 0.01;
    double level = 0.95;
    std::string interval = "wilson";
    std::string out;
    std::string table = "summary";
};

/// One policy to validate: the planner's prediction and the policies a rollout plays (a mixture draws one).
struct Candidate {
    eval::PolicyPrediction prediction;
    std::vector<const planner::Policy*> components;
    std::vector<double> componentWeights;
};

/// The plan and the policies to validate: all of the plan's policies, or the one --policy / --mixture selects.
/// Candidates point into the plan, so a selection is filled in place and never moved.
struct Selection {
    std::optional<SelectedPolicy> single;  // owns the plan when one policy was selected
    std::optional<planner::Plan> all;      // owns it otherwise
    std::vector<Candidate> candidates;

    Selection() = default;
    Selection(const Selection&) = delete;
    Selection& operator=(const Selection&) = delete;
    const planner::Plan& plan() const { return single ? single->plan : *all; }
};

void select(Selection& s, const LoadedModel& model, const PolicySelectionOptions& o,
            const planner::ProgressFn& progress) {
    if (o.policy != 0 || !o.mixture.empty() || !o.policyFile.empty()) {
        s.single.emplace(selectPolicy(model, o, progress));
        const SelectedPolicy& p = *s.single;
        Candidate c{{p.name, p.weights, p.outcomes, p.value}, {}, p.componentWeights};
        for (const planner::Policy& component : p.components) c.components.push_back(&component);
        s.candidates.push_back(std::move(c));
        return;
    }
    s.all.emplace(planFor(model, o.plan, progress));
    for (PlannedPolicy& p : plannedPolicies(*s.all))
        s.candidates.push_back(
            {{p.name, std::move(p.weights), std::move(p.outcomes), std::move(p.value)}, {p.policy}, {1.0}});
}

std::uint64_t rolloutCount(const ValidateOptions& o, std::size_t classes) {
    if (o.rollouts && o.epsilon) throw base::InputError("give either --rollouts or --epsilon/--delta, not both");
    if (o.epsilon.has_value() != o.delta.has_value()) throw base::InputError("--epsilon and --delta go together");
    if (o.epsilon) return eval::simultaneousSampleSize(*o.epsilon, *o.delta, classes);
    return o.rollouts.value_or(kDefaultRollouts);
}

/// "vertex 7" -> "vertex-7": a file name for the policy's chart.
std::string slug(const std::string& name) {
    std::string out;
    for (char ch : name) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
    return out;
}

/// One row per policy with `table` "all" or at most kShownPolicies policies; else the rows of the failed
/// policies and of the --weights ones (named "weights K" by plannedPolicies), and how many passed unshown.
void printSummary(const eval::ValidationResult& r, const std::string& table) {
    constexpr std::size_t kShownPolicies = 10;
    const bool all = table == "all" || r.policies.size() <= kShownPolicies;
    std::printf("\n%-4s %-14s %-18s %12s %12s %s\n", "#", "policy", "test", "p", "Holm p", "verdict");
    std::size_t hidden = 0;
    for (std::size_t k = 0; k < r.policies.size(); ++k) {
        const eval::PolicyValidation& v = r.policies[k];
        if (!all && v.verdict == eval::Verdict::Pass && v.prediction.name.rfind("weights ", 0) != 0) {
            ++hidden;
            continue;
        }
        std::printf("%-4zu %-14s %-18s %12.4g %12.4g %s\n", k + 1, v.prediction.name.c_str(),
                    eval::toString(v.gof.method), v.gof.pValue, v.adjustedPValue, eval::toString(v.verdict));
        for (const std::string& reason : v.reasons) std::printf("     %s\n", reason.c_str());
    }
    if (hidden != 0) std::printf("(%zu more passed; every policy: --table all, and the reports)\n", hidden);
    std::printf("\nverdict: %s (%zu of %zu policies failed)\n", eval::toString(r.verdict), r.failures(),
                r.policies.size());
}

void run(const ValidateOptions& o, const GlobalOptions& global) {
    const Job& job = *global.job;
    const auto outputFolder = [&](const LoadedModel& m) {
        return o.out.empty() ? defaultOutputDir(m.name()) / "validation" : std::filesystem::path(o.out);
    };
    DrawingModule drawing;
    const LoadedModel model = job.rootFirst([&] {
        return loadModel(o.model, [&](const LoadedModel& m) {  // bad options fail before the work
            if (o.engine == "physics" && !m.scenario)
                throw base::InputError(
                    "--engine physics needs a garden scenario (PRISM models can only use --engine model)");
            checkSelection(o.selection, m, false);
            rolloutCount(o, m.pdfa->numClasses());
            if (!job.isRoot()) return;  // rank 0 writes the reports and charts
            checkOutputDir(outputFolder(m));
            drawing.get();  // a missing drawing module fails before the work too
        });
    });
    const std::uint64_t rollouts = rolloutCount(o, model.pdfa->numClasses());
    Selection selection;
    {
        ProgressBar bar("plan", global.quiet);
        select(selection, model, o.selection, bar.callback());
    }
    const planner::Plan& plan = selection.plan();
    const int threads = sim::threadsOrDefault(o.threads);
    const std::uint64_t seed = o.rolloutSeed.value_or(o.selection.plan.seed);
    if (job.isRoot())
        std::printf("product: %u states, %zu transitions; %zu polic%s x %llu %s rollouts (seed %llu, %d threads)\n",
                    plan.product.model.numStates(), plan.product.model.numTransitions(), selection.candidates.size(),
                    selection.candidates.size() == 1 ? "y" : "ies", static_cast<unsigned long long>(rollouts),
                    o.engine.c_str(), static_cast<unsigned long long>(seed), threads);

    std::vector<eval::PolicyPrediction> predictions;
    std::vector<eval::RolloutTally> tallies;
    double seconds = 0;
    {
        ProgressBar bar("rollouts", global.quiet);
        const RolloutRange share = job.share(rollouts);  // this rank's rollouts of each policy
        const std::size_t total = selection.candidates.size() * share.count;
        const std::unique_ptr<sim::EngineFactory> engines = engineFactory(model);
        for (const Candidate& c : selection.candidates) {
            const sim::RolloutPolicy policy(plan.product, c.components, c.componentWeights);
            const std::unique_ptr<sim::RolloutEngine> engine =
                engines->makeEngine(o.engine, plan.product, *model.pdfa, policy);
            sim::RolloutOptions ro;
            ro.seed = seed;
            ro.first = share.first;
            ro.rollouts = share.count;
            ro.threads = threads;
            const std::size_t before = predictions.size() * share.count;
            ro.progress = [&bar, before, total](std::size_t done, std::size_t) { bar.update(before + done, total); };
            eval::TalliedRun run = eval::runAndTally(*engine, plan.objectives, ro);
            job.reduce(run, seed);
            seconds += run.seconds;
            predictions.push_back(c.prediction);
            tallies.push_back(std::move(run.tally));
        }
    }
    if (!job.isRoot()) return;  // rank 0 validates the totals and writes the reports

    eval::ValidationOptions vo;
    vo.alpha = o.alpha;
    vo.level = o.level;
    vo.interval = o.interval == "wilson" ? eval::IntervalMethod::Wilson : eval::IntervalMethod::ClopperPearson;
    vo.gof.seed = seed;
    const eval::ValidationResult result =
        eval::validate(model.pdfa->classNames(), plan.objectives, predictions, tallies, vo);
    std::printf("rollouts took %.1f s (%.0f per second)\n", seconds,
                seconds > 0 ? double(rollouts * predictions.size()) / seconds : 0.0);
    printSummary(result, o.table);

    eval::ReportContext context;
    context.scenario = model.name();
    context.scenarioFile = model.scenario ? model.scenario->sourceFile : o.model.tra;
    context.engine = o.engine;
    context.seed = seed;
    context.rolloutsPerPolicy = rollouts;
    context.epsilon = o.epsilon;
    context.delta = o.delta;
    context.threads = threads;
    context.seconds = seconds;
    const std::filesystem::path dir = outputFolder(model);
    prepareOutputDir(dir);
    eval::writeReports(dir, result, context);
    std::filesystem::create_directories(dir / "charts");
    for (const eval::PolicyValidation& v : result.policies)
        drawing.get().writeValidationChart(dir / "charts" / (slug(v.prediction.name) + ".png"), v, vo.level,
                                           model.name());
    std::printf("\nwrote %s/report.{json,csv,md} and %zu chart%s in %s/charts\n", dir.string().c_str(),
                result.policies.size(), result.policies.size() == 1 ? "" : "s", dir.string().c_str());
    if (result.verdict == eval::Verdict::Fail) throw VerdictFailed();
}

}  // namespace

void registerValidate(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<ValidateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "validate", "Run rollouts of planned policies and test the outcome frequencies against the plan");
    addModelOptions(*cmd, options->model);
    addPolicySelectionOptions(*cmd, options->selection);
    // Here --epsilon is the accuracy of the estimates; the front's tolerance moves to --front-epsilon.
    cmd->remove_option(cmd->get_option("--epsilon"));
    cmd->add_option("--front-epsilon", options->selection.plan.epsilon,
                    "Front: stop when no weight improves by more than this (plan's --epsilon)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--rollouts", options->rollouts, "Rollouts per policy (default 10000)")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1'000'000'000}));
    cmd->add_option("--epsilon", options->epsilon,
                    "Instead of --rollouts: enough rollouts for every class frequency to be within this of its "
                    "probability at once, with probability 1 - delta (Okamoto/Hoeffding)")
        ->check(CLI::Range(1e-6, 0.5));
    cmd->add_option("--delta", options->delta, "With --epsilon: the risk delta")->check(CLI::Range(1e-12, 0.5));
    cmd->add_option("--rollout-seed", options->rolloutSeed,
                    "Seed of the rollouts (default: --seed); rollout i uses the random stream (seed, i)");
    cmd->add_option("--engine", options->engine, "physics (the Box2D garden) or model (the product MDP)")
        ->check(CLI::IsMember({"physics", "model"}));
    cmd->add_option("--threads", options->threads, "Threads (default: one per core)")->check(CLI::Range(1, 1024));
    cmd->add_option("--alpha", options->alpha, "Family-wise error rate of the verdicts (Holm over the policies)")
        ->check(CLI::Range(1e-12, 0.5));
    cmd->add_option("--interval", options->interval, "Confidence intervals: wilson or clopper-pearson")
        ->check(CLI::IsMember({"wilson", "clopper-pearson"}));
    cmd->add_option("--level", options->level, "Confidence level of the intervals")->check(CLI::Range(0.5, 0.9999));
    cmd->add_option("--out", options->out, "Output folder (default out/<scenario name>/validation)");
    cmd->add_option("--table", options->table,
                    "What to print: summary (every policy when at most 10, else the failed and the --weights ones) "
                    "or all (every policy)")
        ->check(CLI::IsMember({"summary", "all"}));
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
