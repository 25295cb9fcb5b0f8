#include "poplar/regression/regression_report.h"

namespace poplar::eval {

nlohmann::json regressionJson(const std::vector<ScenarioReport>& reports) {
    nlohmann::json scenarios = nlohmann::json::array();
    std::size_t checks = 0, failures = 0, skipped = 0;
    double seconds = 0;
    for (const ScenarioReport& r : reports) {
        nlohmann::json list = nlohmann::json::array();
        for (const CheckResult& c : r.checks)
            list.push_back({{"check", c.name},
                            {"line", c.line},
                            {"expected", c.expected},
                            {"got", c.got},
                            {"passed", c.passed},
                            {"message", c.message},
                            {"seconds", c.seconds}});
        scenarios.push_back({{"scenario", r.scenario},
                             {"file", r.file},
                             {"seconds", r.seconds},
                             {"failures", r.failures()},
                             {"skipped", r.skipped},
                             {"checks", std::move(list)}});
        skipped += r.skipped.empty() ? 0 : 1;
        checks += r.checks.size();
        failures += r.failures();
        seconds += r.seconds;
    }
    return {{"passed", failures == 0}, {"checks", checks},   {"failures", failures},
            {"skipped", skipped},      {"seconds", seconds}, {"scenarios", std::move(scenarios)}};
}

}  // namespace poplar::eval
