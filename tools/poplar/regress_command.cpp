// poplar regress [DIR|FILE...]: the scenario regression suite. Runs the `expect:` section of every scenario file
// (default: the folder scenarios/), prints a table (scenario, check, expected, got, verdict), writes --junit FILE
// and --json FILE, and exits with 1 when a check failed. Scenarios marked `slow: true` in their expect: section
// run only when named or asked for (--slow include|only). --update rewrites the expectations that no longer hold
// from the run (docs/regression.md).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "command.h"
#include "exit_codes.h"
#include "output_dir.h"
#include "poplar/base/atomic_file.h"
#include "poplar/garden/garden.h"
#include "poplar/regression/regression.h"
#include "poplar/regression/regression_report.h"
#include "poplar/regression/regression_update.h"
#include "poplar/rollout/threads.h"

namespace poplar::cli {

namespace {

struct RegressOptions {
    std::vector<std::string> paths;
    std::string order;  // empty: each scenario's order
    std::string slow;   // empty: skip the slow scenarios of folders, run the files named
    std::string junit, json;
    bool update = false;
    int threads = 0;  // 0: one per core
};

void writeOutput(const std::string& file, const std::string& content) {
    const std::filesystem::path path(file);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    base::writeFileAtomically(path, content);
    std::printf("wrote %s\n", file.c_str());
}

/// Rewrites the case's file when some expectation changed; prints the changes.
void update(const eval::RegressionCase& c, const eval::Observed& observed) {
    const eval::ExpectationsUpdate u = eval::updateExpectations(c, observed);
    if (u.changes.empty()) {
        std::printf("  %s: every expectation holds; nothing to update\n", c.file.c_str());
        return;
    }
    const std::string text = eval::withExpectSection(c.text, c.file, eval::renderExpectSection(u.expectations));
    eval::parseExpectations(text, c.file, c.pdfa, c.expectations.order);  // the rewritten section must read back
    base::writeFileAtomically(c.file, text);
    std::printf("  updated %s (%zu change%s):\n", c.file.c_str(), u.changes.size(), u.changes.size() == 1 ? "" : "s");
    for (const eval::ExpectationChange& ch : u.changes)
        std::printf("    %s: %s -> %s\n", ch.key.c_str(), ch.before.c_str(), ch.after.c_str());
}

void run(const RegressOptions& o) {
    for (const std::string& report : {o.junit, o.json})  // an unwritable report fails before the run
        if (!report.empty()) probeWritableFolder(std::filesystem::path(report).parent_path());
    const sim::WorldFormat format = sim::gardenFormat();  // the scenarios are gardens
    std::optional<eval::SlowScenarios> slow;
    if (o.slow == "skip") slow = eval::SlowScenarios::Skip;
    if (o.slow == "include") slow = eval::SlowScenarios::Include;
    if (o.slow == "only") slow = eval::SlowScenarios::Only;
    const std::vector<eval::RegressionFile> files =
        eval::selectRegressionFiles(o.paths.empty() ? std::vector<std::string>{"scenarios"} : o.paths, format, slow);
    // Every file and every expectation that runs is read before anything runs, so that bad input fails fast; a
    // skipped file only as far as its slow mark, so that its model is never built.
    std::optional<planner::StochasticOrder> order;
    if (!o.order.empty()) order = planner::parseStochasticOrder(o.order, {"", 0, "--order"});
    std::vector<std::optional<eval::RegressionCase>> cases;
    for (const eval::RegressionFile& f : files) {
        cases.emplace_back();
        if (f.skipped.empty()) cases.back() = eval::loadRegressionCase(f.file, format, order);
    }
    if (o.update)  // the rewritten scenario replaces the old one through a temporary file in its folder
        for (const eval::RegressionFile& f : files)
            if (f.skipped.empty()) probeWritableFolder(std::filesystem::path(f.file).parent_path());

    eval::RegressionOptions ro;
    ro.threads = sim::threadsOrDefault(o.threads);
    std::vector<eval::ScenarioReport> reports;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (!cases[i]) {
            reports.push_back(eval::skippedReport(files[i]));
            std::printf("%s (%s): skipped (%s)\n", reports.back().scenario.c_str(), files[i].file.c_str(),
                        files[i].skipped.c_str());
            continue;
        }
        const eval::RegressionCase& c = *cases[i];
        const eval::Observed observed = eval::observe(c, ro);
        reports.push_back(eval::compare(c, observed));
        const eval::ScenarioReport& r = reports.back();
        std::printf("%s (%s): %zu checks, %zu failed, %.1f s\n", r.scenario.c_str(), r.file.c_str(), r.checks.size(),
                    r.failures(), r.seconds);
        std::fflush(stdout);
        if (o.update) update(c, observed);
    }
    std::printf("\n%s", eval::regressionTable(reports).c_str());
    if (!o.junit.empty()) writeOutput(o.junit, eval::regressionJunit(reports));
    if (!o.json.empty()) writeOutput(o.json, eval::regressionJson(reports).dump(2) + "\n");
    const bool failed = std::any_of(reports.begin(), reports.end(), [](const auto& r) { return r.failures() > 0; });
    if (failed && !o.update) throw VerdictFailed();
}

}  // namespace

void registerRegress(CLI::App& app, const GlobalOptions& /*global*/) {
    auto options = std::make_shared<RegressOptions>();
    CLI::App* cmd = app.add_subcommand(
        "regress", "Run the expectations of scenario files (default: the folder scenarios/) and report failures");
    cmd->add_option("paths", options->paths,
                    "Scenario files, or folders whose YAML files with a top-level `garden` key are run");
    cmd->add_option("--order", options->order,
                    "Check the entries that name no order under this stochastic order (weak, weak-star, strong) "
                    "instead of the scenario's order: (else weak); a file without expectations records it")
        ->check(CLI::IsMember({"weak", "weak-star", "strong"}));
    cmd->add_option("--slow", options->slow,
                    "Which scenarios run by their expect.slow mark: skip (the others), include (all) or only (the "
                    "slow ones); default: skip the slow scenarios of a folder, run the files named")
        ->check(CLI::IsMember({"skip", "include", "only"}));
    cmd->add_option("--junit", options->junit, "Also write the results as JUnit XML to this file");
    cmd->add_option("--json", options->json, "Also write the results as JSON to this file");
    cmd->add_flag("--update", options->update,
                  "Rewrite the expectations that no longer hold from this run (deliberate changes); exit 0");
    cmd->add_option("--threads", options->threads, "Threads (default: one per core); results do not depend on it")
        ->check(CLI::Range(1, 1024));
    cmd->callback([options] { run(*options); });
}

}  // namespace poplar::cli
