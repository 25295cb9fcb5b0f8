#pragma once
/// \file
/// The outputs of a regression run: a readable table, a JSON document and JUnit XML (for CI dashboards).
/// docs/regression.md describes their fields.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "poplar/regression/regression.h"

namespace poplar::eval {

/// One row per check (scenario, check, expected, got, verdict), then the message of every failed check, the
/// skipped files with their reasons and a summary line (skipped files count as neither passed nor failed). Reals in the
/// table are shown with 6 significant digits; messages give them exactly.
std::string regressionTable(const std::vector<ScenarioReport>& reports);

/// {"passed", "checks", "failures", "skipped", "seconds", "scenarios": [{"scenario", "file", "seconds", "failures",
/// "skipped", "checks": [{"check", "line", "expected", "got", "passed", "message", "seconds"}]}]}; a scenario's
/// "skipped" is why it did not run ("" when it ran), the top level's the number of such scenarios.
nlohmann::json regressionJson(const std::vector<ScenarioReport>& reports);

/// JUnit XML: one <testsuite> per scenario file, one <testcase> per check (classname the scenario, name the
/// check, with file and line), a <failure> with the message for each failed check; a skipped file is one
/// <testcase name="expect"> with <skipped message="why">.
std::string regressionJunit(const std::vector<ScenarioReport>& reports);

}  // namespace poplar::eval
