#include "poplar/regression/regression.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/base/yaml_reader.h"
#include "poplar/io/preferences.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/orders.h"
#include "poplar/product/product_space.h"
#include "poplar/rollout/rollout_policy.h"
#include "poplar/solve/plan.h"
#include "poplar/validation/rollout_tally.h"

namespace poplar::eval {

namespace {

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A folder's YAML file is a scenario when its top level has the format's key; one that is not valid YAML is
/// taken too, so that its error is reported rather than the file silently skipped.
bool looksLikeScenario(const fs::path& file, const sim::WorldFormat& format) {
    try {
        const YAML::Node root = base::parseYaml(base::readTextFile(file), file.string());
        return root.IsMap() && root[format.topLevelKey];
    } catch (const base::InputError&) {
        return true;
    }
}

std::string where(const std::string& file, int line, const std::string& key) {
    return base::InputError::format(base::SourceLocation{file, line, key}, "");
}

nlohmann::json toJson(const std::vector<double>& v) { return nlohmann::json(v); }

CheckResult makeCheck(std::string name, int line, nlohmann::json expected, nlohmann::json got) {
    CheckResult r;
    r.name = std::move(name);
    r.line = line;
    r.expected = std::move(expected);
    r.got = std::move(got);
    return r;
}

/// A vector check: every entry within tolerance. The message lists the entries that are not.
CheckResult vectorCheck(const std::string& file, const std::string& key, const ClassVector& expected,
                        const std::vector<double>& got, double tolerance) {
    CheckResult r = makeCheck(key, expected.line, toJson(expected.values()), toJson(got));
    const std::vector<std::string>& names = expected.names;
    std::string differences;
    for (std::size_t c = 0; c < names.size(); ++c) {
        const double e = expected.entries[c].value;
        if (withinTolerance(e, got[c], tolerance)) continue;
        differences += std::string(differences.empty() ? "" : "; ") + names[c] + " expected " + numberText(e) +
                       ", got " + numberText(got[c]) + " (|difference| " + numberText(std::abs(e - got[c])) +
                       " > tolerance " + numberText(tolerance) + ")";
    }
    r.passed = differences.empty();
    if (!r.passed) r.message = where(file, r.line, key) + differences;
    return r;
}

CheckResult countCheck(const std::string& file, const std::string& key, const ExpectedCount& expected,
                       std::uint64_t got, const std::string& what = "") {
    CheckResult r = makeCheck(key, expected.written.line, expected.value, got);
    r.passed = expected.value == got;
    if (!r.passed)
        r.message = where(file, r.line, key) + "expected " + std::to_string(expected.value) + what + ", got " +
                    std::to_string(got);
    return r;
}

}  // namespace

std::vector<std::string> regressionFiles(const std::vector<std::string>& paths, const sim::WorldFormat& format) {
    std::vector<std::string> files;
    for (const std::string& path : paths) {
        if (!fs::exists(path)) throw base::InputError(base::SourceLocation{path, 0, ""}, "no such file or folder");
        if (!fs::is_directory(path)) {
            files.push_back(path);
            continue;
        }
        std::vector<std::string> found;
        for (const fs::directory_entry& entry : fs::directory_iterator(path)) {
            const std::string ext = entry.path().extension().string();
            if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml") && looksLikeScenario(entry.path(), format))
                found.push_back(entry.path().lexically_normal().string());
        }
        if (found.empty())
            throw base::InputError(
                base::SourceLocation{path, 0, ""},
                "no scenario files in this folder (YAML files with a top-level `" + format.topLevelKey + "` key)");
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

std::vector<RegressionFile> selectRegressionFiles(const std::vector<std::string>& paths, const sim::WorldFormat& format,
                                                  std::optional<SlowScenarios> slow) {
    std::vector<RegressionFile> out;
    std::size_t skipped = 0;
    for (const std::string& path : paths) {
        const bool named = !fs::is_directory(path);
        for (std::string& file : regressionFiles({path}, format)) {
            const bool marked = markedSlow(base::readTextFile(file, "scenario file"), file);
            const SlowScenarios mode = slow.value_or(named ? SlowScenarios::Include : SlowScenarios::Skip);
            std::string why;
            if (marked && mode == SlowScenarios::Skip) why = "slow; --slow include to run";
            if (!marked && mode == SlowScenarios::Only) why = "not slow; --slow only runs the slow scenarios";
            skipped += why.empty() ? 0 : 1;
            out.push_back({std::move(file), std::move(why)});
        }
    }
    if (!out.empty() && skipped == out.size())
        throw base::InputError(
            base::SourceLocation{"", 0, "--slow"},
            "nothing to run: every scenario file is skipped (" + out.front().file + ": " + out.front().skipped + ")");
    return out;
}

RegressionCase loadRegressionCase(const std::string& file, const sim::WorldFormat& format,
                                  std::optional<planner::StochasticOrder> order) {
    std::string text = base::readTextFile(file, "scenario file");
    std::unique_ptr<sim::World> world = format.read(text, file);
    if (world->preferences().empty())
        throw base::InputError(base::SourceLocation{file, 0, "preferences"},
                               "missing: a regression run needs the preferences");
    planner::Pdfa pdfa = planner::loadPreferences(world->preferences());
    const planner::StochasticOrder entries = order.value_or(world->order().value_or(planner::StochasticOrder::weak));
    std::optional<Expectations> parsed = parseExpectations(text, file, pdfa, entries);
    const bool hasSection = parsed.has_value();
    Expectations expectations = hasSection ? std::move(*parsed) : defaultExpectations(file, pdfa, entries);
    return RegressionCase{file,       std::move(text),        std::move(world), std::move(pdfa),
                          hasSection, std::move(expectations)};
}

Expectations defaultExpectations(const std::string& file, const planner::Pdfa& pdfa, planner::StochasticOrder order) {
    Expectations e;
    e.file = file;
    e.order = order;
    for (ModelSize s : kModelSizes) e.sizes.push_back({s, {}});
    const planner::Objectives objectives = planner::makeObjectives(pdfa, order);
    PolicyExpectation equal;
    // Another order than the paper's is written out, so that the file says which order its numbers are for.
    if (order != planner::StochasticOrder::weak) equal.order = {order, {toString(order), 0}};
    equal.weights.assign(objectives.size(), ExpectedNumber{1, {"1", 0}});
    equal.value = ClassVector{objectives.names, std::vector<ExpectedNumber>(objectives.size()), 0};
    equal.outcomes = ClassVector{pdfa.classNames(), std::vector<ExpectedNumber>(pdfa.numClasses()), 0};
    e.policies.push_back(std::move(equal));
    return e;
}

namespace {

/// Runs every validation of `e` under `order` on the plan of that order; `start[i]` is the index in
/// plan.weighted of validation i's first policy.
void runValidations(const RegressionCase& c, const planner::Plan& plan, planner::StochasticOrder order,
                    const std::vector<std::size_t>& start, const RegressionOptions& options, Observed& o) {
    const Expectations& e = c.expectations;
    for (std::size_t i = 0; i < e.validations.size(); ++i) {
        const ValidationExpectation& v = e.validations[i];
        if (v.order.order != order) continue;
        const auto rolloutsStart = std::chrono::steady_clock::now();
        std::vector<PolicyPrediction> predictions;
        std::vector<RolloutTally> tallies;
        const std::size_t count = v.policies(plan.objectives.size()).size();
        for (std::size_t k = 0; k < count; ++k) {
            const planner::WeightedResult& r = plan.weighted[start[i] + k];
            const sim::RolloutPolicy policy(plan.product, r.policy);
            const std::unique_ptr<sim::RolloutEngine> engine =
                c.world->makeEngine(v.engine, plan.product, c.pdfa, policy);
            sim::RolloutOptions ro;
            ro.seed = v.seed.value;
            ro.rollouts = v.rollouts.value;
            ro.threads = std::max(1, options.threads);
            tallies.push_back(runAndTally(*engine, plan.objectives, ro).tally);
            predictions.push_back({"weights " + std::to_string(k + 1), r.weights, r.outcomes, r.value});
        }
        ValidationOptions vo;  // as `poplar validate`: only alpha and the Monte Carlo seed affect the verdict
        vo.alpha = v.alphaValue();
        vo.gof.seed = v.seed.value;
        const ValidationResult result = validate(c.pdfa.classNames(), plan.objectives, predictions, tallies, vo);
        Observed::Validation ov{result.verdict, {}, secondsSince(rolloutsStart)};
        for (const PolicyValidation& pv : result.policies)
            for (const std::string& reason : pv.reasons) ov.reasons.push_back(pv.prediction.name + ": " + reason);
        o.validations[i] = std::move(ov);
    }
}

}  // namespace

Observed observe(const RegressionCase& c, const RegressionOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const Expectations& e = c.expectations;

    // The orders the entries are checked under (the section's when no entry names one); one plan each.
    std::vector<planner::StochasticOrder> orders;
    auto use = [&](planner::StochasticOrder order) {
        if (std::find(orders.begin(), orders.end(), order) == orders.end()) orders.push_back(order);
    };
    for (const PolicyExpectation& p : e.policies) use(p.order.order);
    if (e.front) use(e.front->order.order);
    for (const ValidationExpectation& v : e.validations) use(v.order.order);
    if (orders.empty()) use(e.order);

    Observed o;
    o.policies.resize(e.policies.size());
    o.validations.resize(e.validations.size());
    for (const planner::StochasticOrder order : orders) {
        // One weighted solve per policy expectation of this order, then per validated policy.
        planner::PlanRequest request;
        request.order = order;
        const std::size_t objectives = planner::makeObjectives(c.pdfa, order).size();
        std::vector<std::size_t> policyAt(e.policies.size()), validationStart(e.validations.size());
        for (std::size_t k = 0; k < e.policies.size(); ++k)
            if (e.policies[k].order.order == order) {
                policyAt[k] = request.weights.size();
                request.weights.push_back(e.policies[k].normalisedWeights());
            }
        for (std::size_t i = 0; i < e.validations.size(); ++i)
            if (e.validations[i].order.order == order) {
                validationStart[i] = request.weights.size();
                for (const std::vector<double>& w : e.validations[i].policies(objectives)) request.weights.push_back(w);
            }
        request.front = e.front && e.front->order.order == order;
        if (request.front) request.frontOptions.epsilon = e.front->epsilon.value;
        request.solverOptions.threads = static_cast<std::size_t>(std::max(1, options.threads));
        request.productOptions.threads = request.solverOptions.threads;
        request.solverOptions.assumptionHint = c.world->assumptionHint();
        // As `poplar plan`: the implicit product unless rollouts need the stored one.
        const bool implicit = std::none_of(e.validations.begin(), e.validations.end(),
                                           [&](const ValidationExpectation& v) { return v.order.order == order; }) &&
                              planner::ProductSpace::supports(c.world->rows(), c.pdfa);
        const planner::Plan plan = implicit ? planner::makePlan(c.world->rows(), c.pdfa, request)
                                            : planner::makePlan(c.world->mdp(), c.pdfa, request);

        o.sizes[static_cast<std::size_t>(ModelSize::MdpStates)] = plan.sizes.mdpStates;
        o.sizes[static_cast<std::size_t>(ModelSize::MdpTransitions)] = plan.sizes.mdpTransitions;
        o.sizes[static_cast<std::size_t>(ModelSize::ProductStates)] = plan.sizes.productStates;
        o.sizes[static_cast<std::size_t>(ModelSize::ProductTransitions)] = plan.sizes.productTransitions;
        for (std::size_t k = 0; k < e.policies.size(); ++k)
            if (e.policies[k].order.order == order)
                o.policies[k] = {plan.weighted[policyAt[k]].value, plan.weighted[policyAt[k]].outcomes};
        if (plan.front) {
            o.frontVertices = plan.front->vertices.size();
            o.frontGap = plan.front->gap;
        }
        runValidations(c, plan, order, validationStart, options, o);
    }
    o.seconds = secondsSince(start);
    return o;
}

bool withinTolerance(double expected, double got, double tolerance) { return std::abs(expected - got) <= tolerance; }

std::size_t ScenarioReport::failures() const {
    return static_cast<std::size_t>(
        std::count_if(checks.begin(), checks.end(), [](const CheckResult& r) { return !r.passed; }));
}

ScenarioReport skippedReport(const RegressionFile& file) {
    return {fs::path(file.file).stem().string(), file.file, {}, 0, file.skipped};
}

ScenarioReport compare(const RegressionCase& c, const Observed& observed) {
    ScenarioReport report{c.world->name(), c.file, {}, observed.seconds, ""};
    const Expectations& e = c.expectations;
    const std::string& file = c.file;
    if (!c.hasSection) {
        CheckResult r = makeCheck("expect", 0, "an expect: section", "none");
        r.passed = false;
        r.message =
            where(file, 0, "expect") + "no expectations; record them with `poplar regress --update " + file + "`";
        report.checks.push_back(std::move(r));
        return report;
    }
    for (const SizeExpectation& s : e.sizes)
        report.checks.push_back(
            countCheck(file, std::string("expect.model.") + keyOf(s.size), s.count, observed.size(s.size)));
    for (std::size_t k = 0; k < e.policies.size(); ++k) {
        const PolicyExpectation& p = e.policies[k];
        const std::string key = "expect.policies[" + std::to_string(k) + "]";
        if (p.value)
            report.checks.push_back(vectorCheck(file, key + ".value", *p.value, observed.policies[k].value, p.tol()));
        if (p.outcomes)
            report.checks.push_back(
                vectorCheck(file, key + ".outcomes", *p.outcomes, observed.policies[k].outcomes, p.tol()));
    }
    if (e.front)
        report.checks.push_back(countCheck(file, "expect.front.vertices", e.front->vertices, *observed.frontVertices,
                                           " vertices at epsilon " + e.front->epsilon.written.text));
    for (std::size_t i = 0; i < e.validations.size(); ++i) {
        const ValidationExpectation& v = e.validations[i];
        const Observed::Validation& got = observed.validations[i];
        const std::string key = "expect.validation[" + std::to_string(i) + "].verdict";
        CheckResult r = makeCheck(key, v.verdictWritten.line, toString(v.verdict), toString(got.verdict));
        r.passed = v.verdict == got.verdict;
        r.seconds = got.seconds;
        if (!r.passed) {
            r.message = where(file, r.line, key) + "expected " + toString(v.verdict) + ", got " +
                        toString(got.verdict) + " (" + v.engine + " engine, seed " + std::to_string(v.seed.value) +
                        ", " + std::to_string(v.rollouts.value) + " rollouts per policy)";
            for (const std::string& reason : got.reasons) r.message += "; " + reason;
        }
        report.checks.push_back(std::move(r));
    }
    return report;
}

}  // namespace poplar::eval
