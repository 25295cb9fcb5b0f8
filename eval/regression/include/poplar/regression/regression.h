#pragma once
/// \file
/// The scenario regression suite: a folder of scenario files, each with an `expect:` section (expectations.h),
/// is run on every change; every expectation becomes one check (expected, got, PASS/FAIL). docs/regression.md
/// describes the suite, regression_report.h its outputs and regression_update.h how expectations are rewritten.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "poplar/automata/pdfa.h"
#include "poplar/regression/expectations.h"
#include "poplar/rollout/world.h"
#include "poplar/validation/validation.h"

namespace poplar::eval {

/// The scenario files a run covers: each path that is a file, as given; for each folder, its `*.yaml` and
/// `*.yml` files whose top level has the format's key (the garden's: `garden`, so PDFA files next to the
/// scenarios are skipped), sorted by name, not recursing. Throws InputError for a path that does not exist and
/// for a folder without scenarios.
std::vector<std::string> regressionFiles(const std::vector<std::string>& paths, const sim::WorldFormat& format);

/// Which scenarios a run covers by their `expect.slow` mark (`poplar regress --slow`).
enum class SlowScenarios {
    Skip,     ///< the scenarios not marked slow
    Include,  ///< all
    Only,     ///< the slow ones only
};

/// A scenario file of a run, and why it does not run.
struct RegressionFile {
    std::string file;
    std::string skipped;  ///< "" when it runs, else why not, e.g. "slow; --slow include to run"
};

/// The files of regressionFiles(paths, format), each with its verdict under `slow`. Without `slow` (no --slow
/// flag), a slow scenario found in a folder is skipped and one named as a file runs (naming it asks for it).
/// Only each file's `expect.slow` mark is read (markedSlow), so a skipped scenario's preferences and model are
/// never loaded. Throws InputError for a bad mark, and when every file is skipped (a run that checks nothing must
/// not pass).
std::vector<RegressionFile> selectRegressionFiles(const std::vector<std::string>& paths, const sim::WorldFormat& format,
                                                  std::optional<SlowScenarios> slow);

/// A scenario file ready to run.
struct RegressionCase {
    std::string file;
    std::string text;                   ///< the file's content
    std::unique_ptr<sim::World> world;  ///< the scenario's world: its MDP and its rollout engines
    planner::Pdfa pdfa;
    bool hasSection = false;    ///< the file has an `expect:` section
    Expectations expectations;  ///< the section; without one, defaultExpectations (what an update records)
};

/// Reads a scenario file (as `format` says; this builds the world's MDP), its PDFA and its expectations. Entries
/// that name no `order` are checked under `order` when given (`regress --order`), else under the scenario's
/// `order:`, else the weak order. Throws InputError naming the file, line and key of any problem in any of them
/// (e.g. a class name that the PDFA does not have, or a weight vector of the wrong length).
RegressionCase loadRegressionCase(const std::string& file, const sim::WorldFormat& format,
                                  std::optional<planner::StochasticOrder> order = std::nullopt);

/// What an update records for a file without expectations: all four model sizes and the equal-weight policy
/// (weights all 1) under `order` (written as the entry's `order` unless weak) with its value and outcomes. The
/// counts and numbers are placeholders until observed.
Expectations defaultExpectations(const std::string& file, const planner::Pdfa& pdfa,
                                 planner::StochasticOrder order = planner::StochasticOrder::weak);

struct RegressionOptions {
    int threads = 1;  ///< for the solves and the rollouts; results do not depend on it
};

/// What a run computed, in the shape of the case's expectations.
struct Observed {
    struct Policy {
        std::vector<double> value, outcomes;
    };
    struct Validation {
        Verdict verdict = Verdict::Pass;
        std::vector<std::string> reasons;  ///< per failing policy: "weights k: reason"
        double seconds = 0;                ///< wall-clock time of the rollouts
    };
    std::uint64_t sizes[std::size(kModelSizes)] = {};  ///< indexed by ModelSize
    std::vector<Policy> policies;                      ///< one per PolicyExpectation
    std::optional<std::size_t> frontVertices;          ///< when a front is expected
    double frontGap = 0;
    std::vector<Validation> validations;  ///< one per ValidationExpectation
    double seconds = 0;  ///< the whole case: product, solves, front, rollouts (not the MDP: see loadRegressionCase)

    std::uint64_t size(ModelSize s) const { return sizes[static_cast<std::size_t>(s)]; }
};

/// Builds the product of the world's MDP, solves every weight vector the expectations name, computes the front
/// when one is expected and runs every validation with the world's engine of that name.
Observed observe(const RegressionCase& c, const RegressionOptions& options = {});

/// Whether `got` is within `tolerance` of `expected` (a NaN is never within).
bool withinTolerance(double expected, double got, double tolerance);

/// One row of a regression report.
struct CheckResult {
    std::string name;  ///< the dotted key, e.g. "expect.policies[0].outcomes"
    int line = 0;      ///< its line in the scenario file
    nlohmann::json expected, got;
    bool passed = true;
    std::string message;  ///< when failed: "file:line: key: what differs", readable on its own
    double seconds = 0;   ///< time spent on this check alone, when it has one (validation rollouts)
};

/// The checks of one scenario file.
struct ScenarioReport {
    std::string scenario;  ///< its name
    std::string file;
    std::vector<CheckResult> checks;
    double seconds = 0;
    std::string skipped;  ///< why the file did not run (RegressionFile::skipped); then it has no checks

    std::size_t failures() const;
};

/// The report of a file that did not run, named after the file (its world is not read).
ScenarioReport skippedReport(const RegressionFile& file);

/// Compares what was observed with what the case expects: one check per model size, per policy value vector
/// and outcome distribution, for the front and per validation. A case without expectations gives one failed
/// check, `expect`, that says how to record them.
ScenarioReport compare(const RegressionCase& c, const Observed& observed);

}  // namespace poplar::eval
