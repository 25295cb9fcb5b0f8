#include <algorithm>
#include <cstdio>

#include "poplar/regression/regression_report.h"

namespace poplar::eval {

namespace {

/// A check's expected or got value for the table: reals with 6 significant digits.
std::string display(const nlohmann::json& v) {
    if (v.is_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + display(v[i]);
        return out + "]";
    }
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_float()) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
        return buf;
    }
    return v.dump();
}

std::string padded(const std::string& s, std::size_t width) {
    return s + std::string(width - std::min(width, s.size()), ' ');
}

}  // namespace

std::string regressionTable(const std::vector<ScenarioReport>& reports) {
    struct Row {
        std::string cells[5];
    };
    std::vector<Row> rows{{{"scenario", "check", "expected", "got", "verdict"}}};
    std::size_t checks = 0, failures = 0;
    for (const ScenarioReport& r : reports)
        for (const CheckResult& c : r.checks) {
            rows.push_back({{r.scenario, c.name, display(c.expected), display(c.got), c.passed ? "PASS" : "FAIL"}});
            ++checks;
            failures += c.passed ? 0 : 1;
        }
    std::size_t width[5] = {};
    for (const Row& row : rows)
        for (int k = 0; k < 5; ++k) width[k] = std::max(width[k], row.cells[k].size());
    std::string out;
    for (const Row& row : rows) {
        for (int k = 0; k < 4; ++k) out += padded(row.cells[k], width[k]) + "  ";
        out += row.cells[4] + "\n";
    }
    if (failures > 0) {
        out += "\nfailed:\n";
        for (const ScenarioReport& r : reports)
            for (const CheckResult& c : r.checks)
                if (!c.passed) out += "  " + c.message + "\n";
    }
    std::size_t skipped = 0;
    for (const ScenarioReport& r : reports)
        if (!r.skipped.empty()) out += (skipped++ == 0 ? "\nskipped:\n  " : "  ") + r.file + ": " + r.skipped + "\n";
    const std::size_t ran = reports.size() - skipped;
    char summary[200];
    std::snprintf(summary, sizeof summary, "\n%s: %zu of %zu checks failed in %zu scenario file%s%s\n",
                  failures > 0 ? "FAIL" : "PASS", failures, checks, ran, ran == 1 ? "" : "s",
                  skipped > 0 ? ("; " + std::to_string(skipped) + " skipped").c_str() : "");
    return out + summary;
}

}  // namespace poplar::eval
