#include "poplar/validation/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "number_text.h"
#include "poplar/base/atomic_file.h"

namespace poplar::eval {
namespace {

using detail::formatNumber;

nlohmann::json rolloutJson(const std::optional<RolloutId>& id) {
    if (!id) return nullptr;
    return {{"seed", id->seed}, {"index", id->index}};
}

nlohmann::json checksJson(const std::vector<ProportionCheck>& checks) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& c : checks)
        out.push_back({{"name", c.name},
                       {"predicted", c.predicted},
                       {"count", c.count},
                       {"empirical", c.empirical},
                       {"interval", {c.interval.lower, c.interval.upper}},
                       {"difference", c.difference},
                       {"covered", c.covered}});
    return out;
}

nlohmann::json policyJson(const PolicyValidation& v, std::size_t position, const ValidationResult& result) {
    nlohmann::json j;
    j["number"] = position;
    j["name"] = v.prediction.name;
    j["weights"] = v.prediction.weights;
    j["rollouts"] = v.rollouts;
    j["completed"] = v.completed;
    j["verdict"] = toString(v.verdict);
    j["reasons"] = v.reasons;
    // JSON has no infinity: an impossible outcome's statistic is written as null.
    j["gof"] = {{"test", toString(v.gof.method)},
                {"statistic", std::isfinite(v.gof.statistic) ? nlohmann::json(v.gof.statistic) : nullptr},
                {"df", v.gof.degreesOfFreedom},
                {"p_value", v.gof.pValue},
                {"adjusted_p_value", v.adjustedPValue},
                {"rejected", v.gofRejected},
                {"min_expected", v.gof.minExpected},
                {"monte_carlo_samples", v.gof.samples}};
    j["classes"] = checksJson(v.classes);
    j["objectives"] = checksJson(v.objectives);
    j["impossible"] = v.impossible ? nlohmann::json{{"rollouts", v.impossible->rollouts},
                                                    {"class", result.classNames[v.impossible->cls]},
                                                    {"seed", v.impossible->rollout.seed},
                                                    {"index", v.impossible->rollout.index}}
                                   : nlohmann::json(nullptr);
    j["off_model"] = {{"count", v.offModel}, {"first", rolloutJson(v.firstOffModel)}};
    return j;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

std::string weightsText(const std::vector<double>& w) {
    if (w.empty()) return "-";
    std::string out;
    for (std::size_t i = 0; i < w.size(); ++i) out += (i ? ", " : "") + formatNumber(w[i], "%.3g");
    return out;
}

std::string intervalText(const Interval& i) {
    return "[" + formatNumber(i.lower, "%.4f") + ", " + formatNumber(i.upper, "%.4f") + "]";
}

std::string rolloutText(const RolloutId& id) {
    return "seed " + std::to_string(id.seed) + ", rollout " + std::to_string(id.index);
}

void checksTable(std::ostringstream& md, const char* kind, const std::vector<ProportionCheck>& checks,
                 const ValidationOptions& options) {
    md << "| " << kind << " | predicted | count | empirical | " << formatNumber(100 * options.level, "%g") << " % "
       << (options.interval == IntervalMethod::Wilson ? "Wilson" : "Clopper-Pearson")
       << " interval | difference | covered |\n| --- | ---: | ---: | ---: | --- | ---: | --- |\n";
    for (const auto& c : checks)
        md << "| " << c.name << " | " << formatNumber(c.predicted, "%.4f") << " | " << c.count << " | "
           << formatNumber(c.empirical, "%.4f") << " | " << intervalText(c.interval) << " | "
           << formatNumber(c.difference, "%+.4f") << " | " << (c.covered ? "yes" : "**no**") << " |\n";
}

}  // namespace

nlohmann::json reportJson(const ValidationResult& result, const ReportContext& context) {
    nlohmann::json j;
    j["format"] = "poplar-validation";
    j["version"] = 1;
    j["scenario"] = context.scenario;
    j["scenario_file"] = context.scenarioFile;
    j["engine"] = context.engine;
    j["seed"] = context.seed;
    j["rollouts_per_policy"] = context.rolloutsPerPolicy;
    j["epsilon"] = context.epsilon ? nlohmann::json(*context.epsilon) : nullptr;
    j["delta"] = context.delta ? nlohmann::json(*context.delta) : nullptr;
    j["threads"] = context.threads;
    j["seconds"] = context.seconds;
    const auto& o = result.options;
    j["alpha"] = o.alpha;
    j["interval"] = {{"method", toString(o.interval)}, {"level", o.level}};
    j["gof"] = {{"min_expected", o.gof.minExpected}, {"seed", o.gof.seed}};
    j["classes"] = result.classNames;
    j["order"] = toString(result.order);
    j["objectives"] = result.objectiveNames;
    j["verdict"] = toString(result.verdict);
    j["failures"] = result.failures();
    j["policies"] = nlohmann::json::array();
    for (std::size_t k = 0; k < result.policies.size(); ++k)
        j["policies"].push_back(policyJson(result.policies[k], k + 1, result));
    return j;
}

std::string reportCsv(const ValidationResult& result) {
    std::ostringstream csv;
    csv << "policy,policy_name,kind,name,predicted,count,completed,empirical,lower,upper,difference,covered,test,"
           "statistic,df,p_value,adjusted_p_value,verdict\n";
    for (std::size_t k = 0; k < result.policies.size(); ++k) {
        const auto& v = result.policies[k];
        const auto rows = [&](const char* kind, const std::vector<ProportionCheck>& checks) {
            for (const auto& c : checks)
                csv << k + 1 << ',' << csvField(v.prediction.name) << ',' << kind << ',' << csvField(c.name) << ','
                    << formatNumber(c.predicted) << ',' << c.count << ',' << v.completed << ','
                    << formatNumber(c.empirical) << ',' << formatNumber(c.interval.lower) << ','
                    << formatNumber(c.interval.upper) << ',' << formatNumber(c.difference) << ','
                    << (c.covered ? "true" : "false") << ',' << csvField(toString(v.gof.method)) << ','
                    << formatNumber(v.gof.statistic) << ',' << v.gof.degreesOfFreedom << ','
                    << formatNumber(v.gof.pValue) << ',' << formatNumber(v.adjustedPValue) << ',' << toString(v.verdict)
                    << '\n';
        };
        rows("class", v.classes);
        rows("objective", v.objectives);
    }
    return csv.str();
}

std::string reportMarkdown(const ValidationResult& result, const ReportContext& context) {
    const auto& o = result.options;
    std::ostringstream md;
    md << "# Validation of " << context.scenario << ": " << toString(result.verdict) << "\n\n";
    md << "- scenario: `" << (context.scenarioFile.empty() ? context.scenario : context.scenarioFile) << "`\n";
    md << "- engine: " << context.engine << ", seed " << context.seed << ", " << context.rolloutsPerPolicy
       << " rollouts per policy";
    if (context.epsilon && context.delta)
        md << " (Okamoto/Hoeffding: every class within " << formatNumber(*context.epsilon, "%g") << " with probability "
           << formatNumber(1 - *context.delta, "%g") << ")";
    md << ", " << context.threads << " thread" << (context.threads == 1 ? "" : "s") << ", "
       << formatNumber(context.seconds, "%.1f") << " s\n";
    md << "- goodness of fit: G-test (Monte Carlo G-test where an expected count is below "
       << formatNumber(o.gof.minExpected, "%g") << "), Holm-corrected over " << result.policies.size() << " polic"
       << (result.policies.size() == 1 ? "y" : "ies") << " at alpha = " << formatNumber(o.alpha, "%g") << "\n";
    md << "- " << result.policies.size() - result.failures() << " passed, " << result.failures() << " failed\n\n";

    md << "| # | policy | weights | rollouts | test | statistic | df | p | Holm p | verdict |\n"
          "| ---: | --- | --- | ---: | --- | ---: | ---: | ---: | ---: | --- |\n";
    for (std::size_t k = 0; k < result.policies.size(); ++k) {
        const auto& v = result.policies[k];
        md << "| " << k + 1 << " | " << v.prediction.name << " | " << weightsText(v.prediction.weights) << " | "
           << v.rollouts << " | " << toString(v.gof.method) << " | " << formatNumber(v.gof.statistic, "%.3f") << " | "
           << v.gof.degreesOfFreedom << " | " << formatNumber(v.gof.pValue, "%.3g") << " | "
           << formatNumber(v.adjustedPValue, "%.3g") << " | " << (v.verdict == Verdict::Pass ? "PASS" : "**FAIL**")
           << " |\n";
    }
    for (std::size_t k = 0; k < result.policies.size(); ++k) {
        const auto& v = result.policies[k];
        md << "\n## " << k + 1 << ": " << v.prediction.name << " — " << toString(v.verdict) << "\n\n";
        for (const auto& reason : v.reasons) md << "- " << reason << "\n";
        if (v.impossible) md << "- replay the first impossible outcome: " << rolloutText(v.impossible->rollout) << "\n";
        if (v.firstOffModel) md << "- replay the first off-model rollout: " << rolloutText(*v.firstOffModel) << "\n";
        if (!v.reasons.empty()) md << "\n";
        md << v.completed << " of " << v.rollouts << " rollouts ended in a class.\n\n";
        checksTable(md, "class", v.classes, o);
        md << "\n";
        checksTable(md, "objective (reach Z_i)", v.objectives, o);
    }
    return md.str();
}

void writeReports(const std::filesystem::path& dir, const ValidationResult& result, const ReportContext& context) {
    std::filesystem::create_directories(dir);
    base::writeFileAtomically(dir / "report.json", reportJson(result, context).dump(2) + "\n");
    base::writeFileAtomically(dir / "report.csv", reportCsv(result));
    base::writeFileAtomically(dir / "report.md", reportMarkdown(result, context));
}

}  // namespace poplar::eval
