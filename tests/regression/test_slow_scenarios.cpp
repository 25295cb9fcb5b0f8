// Slow scenarios (`expect.slow: true`): which files a run covers under each `--slow` choice, that a skipped file is
// never loaded beyond its mark, how skipped files are reported, bad marks, and that --update keeps the mark.
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/regression/expectations.h"
#include "poplar/regression/regression.h"
#include "poplar/regression/regression_report.h"
#include "poplar/regression/regression_update.h"
#include "regression_fixtures.h"

using namespace poplar;
using namespace poplar::eval;
using namespace poplar::test;
namespace fs = std::filesystem;

namespace {

const char* const kSlowReason = "slow; --slow include to run";
const char* const kNotSlowReason = "not slow; --slow only runs the slow scenarios";

/// The tiny garden (every number solved by hand in its comments) with `slow: true` as the first key of its section.
std::string markedSlowCopy(const std::string& tiny) {
    return replacedOnce(tiny, "\nexpect:\n", "\nexpect:\n  slow: true\n");
}

/// "file name: why skipped" ("" when it runs) for each file of the run, in order.
std::vector<std::string> selection(const std::vector<std::string>& paths, std::optional<SlowScenarios> slow) {
    std::vector<std::string> out;
    for (const RegressionFile& f : selectRegressionFiles(paths, kGardenFormat, slow))
        out.push_back(fs::path(f.file).filename().string() + ": " + f.skipped);
    return out;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const base::InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("Regression: a scenario marked slow runs only when asked, and a skipped one is not loaded", "[regression]") {
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string quick = scratch.write("quick.yaml", tiny);
    const std::string slow = scratch.write("slow.yaml", markedSlowCopy(tiny));
    // Marked slow, with preferences that do not exist: loading it fails, so a run that skips it never loads it.
    const std::string broken = scratch.write(
        "broken.yaml",
        replacedOnce(markedSlowCopy(tiny), "preferences: garden.pdfa.yaml", "preferences: missing.pdfa.yaml"));
    const std::string dir = scratch.dir().string();

    CHECK_FALSE(markedSlow(tiny, quick));
    CHECK(markedSlow(readFile(slow), slow));
    CHECK_FALSE(markedSlow(replacedOnce(tiny, "\nexpect:\n", "\nexpect:\n  slow: false\n"), quick));

    const std::vector<std::string> skipSlow = {std::string("broken.yaml: ") + kSlowReason,
                                               "quick.yaml: ", std::string("slow.yaml: ") + kSlowReason};
    CHECK(selection({dir}, std::nullopt) == skipSlow);  // a folder: slow ones skipped by default
    CHECK(selection({dir}, SlowScenarios::Skip) == skipSlow);
    CHECK(selection({dir}, SlowScenarios::Include) ==
          std::vector<std::string>{"broken.yaml: ", "quick.yaml: ", "slow.yaml: "});
    CHECK(selection({dir}, SlowScenarios::Only) ==
          std::vector<std::string>{"broken.yaml: ", std::string("quick.yaml: ") + kNotSlowReason, "slow.yaml: "});
    // A file named runs unless --slow says otherwise.
    CHECK(selection({slow}, std::nullopt) == std::vector<std::string>{"slow.yaml: "});
    CHECK(selection({slow, quick}, SlowScenarios::Skip) ==
          std::vector<std::string>{std::string("slow.yaml: ") + kSlowReason, "quick.yaml: "});
    CHECK(errorOf([&] { selectRegressionFiles({quick}, kGardenFormat, SlowScenarios::Only); }) ==
          "--slow: nothing to run: every scenario file is skipped (" + quick + ": " + kNotSlowReason + ")");
    // Not skipped, the broken one fails to load: the selection above did not load it.
    CHECK_THAT(errorOf([&] { loadRegressionCase(broken, kGardenFormat); }), Catch::Contains("missing.pdfa.yaml"));

    // Run, the slow copy passes the tiny garden's hand-solved checks; the mark changes nothing else.
    const RegressionCase c = loadRegressionCase(slow, kGardenFormat);
    CHECK(c.expectations.slow.text == "true");
    const ScenarioReport ran = compare(c, observe(c));
    CHECK(ran.checks.size() == 10);
    CHECK(ran.failures() == 0);
    CHECK(ran.skipped.empty());

    // A skipped file is reported by its file's name, counted apart, and neither passes nor fails.
    const ScenarioReport skipped = skippedReport({quick, kNotSlowReason});
    CHECK(skipped.scenario == "quick");
    CHECK(skipped.checks.empty());
    const std::string table = regressionTable({ran, skipped});
    CHECK_THAT(table, Catch::Contains("\nskipped:\n  " + quick + ": " + kNotSlowReason + "\n") &&
                          Catch::EndsWith("\nPASS: 0 of 10 checks failed in 1 scenario file; 1 skipped\n"));
    const nlohmann::json j = regressionJson({ran, skipped});
    CHECK(j["passed"] == true);
    CHECK(j["checks"] == 10);
    CHECK(j["skipped"] == 1);
    CHECK(j["scenarios"][0]["skipped"] == "");
    CHECK(j["scenarios"][1]["skipped"] == kNotSlowReason);
    const std::string xml = regressionJunit({ran, skipped});
    CHECK_THAT(xml, Catch::Contains("<testsuites name=\"poplar regress\" tests=\"11\" failures=\"0\" errors=\"0\" "
                                    "skipped=\"1\""));
    CHECK_THAT(xml, Catch::Contains("<testsuite name=\"quick\" file=\"" + quick +
                                    "\" tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\" time=\"0.000\">\n"
                                    "    <testcase classname=\"quick\" name=\"expect\" file=\"" +
                                    quick + "\" time=\"0.000\">\n      <skipped message=\"" + kNotSlowReason +
                                    "\"/>\n    </testcase>\n  </testsuite>\n"));
}

TEST_CASE("Regression: a bad slow mark is an InputError naming file, line and key", "[regression]") {
    const planner::Pdfa pdfa = planner::loadPdfa(repositoryPath("scenarios/garden.pdfa.yaml"));
    const std::string head = "name: x\n";  // line 1; `expect:` is line 2, `slow:` line 3
    const std::string checks = "  model: {mdp_states: 3}\n";
    for (const auto& [value, shown] : std::vector<std::pair<std::string, std::string>>{
             {"yes", "'yes'"}, {"\"true\"", "'true'"}, {"1", "'1'"}, {"[true]", "a sequence"}, {"{}", "a mapping"}}) {
        INFO(value);
        const std::string text = head + "expect:\n  slow: " + value + "\n" + checks;
        const std::string message = "my.yaml:3: expect.slow: expected true or false, got " + shown;
        CHECK(errorOf([&] { markedSlow(text, "my.yaml"); }) == message);
        CHECK(errorOf([&] { parseExpectations(text, "my.yaml", pdfa); }) == message);
    }
    // The mark alone checks nothing; a repeated mark is a duplicate key, for the selection as for the parser.
    const std::string alone = head + "expect:\n  slow: true\n";
    CHECK(errorOf([&] { markedSlow(alone, "my.yaml"); }) ==
          "my.yaml:2: expect: expected a mapping with at least one of model, policies, front, validation");
    const std::string twice = head + "expect:\n  slow: true\n  slow: false\n" + checks;
    CHECK(errorOf([&] { markedSlow(twice, "my.yaml"); }) == "my.yaml:4: expect.slow: duplicate key (first on line 3)");

    // Through the selection of a folder: the file with the bad mark is named.
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string file = scratch.write("t.yaml", replacedOnce(tiny, "\nexpect:\n", "\nexpect:\n  slow: maybe\n"));
    CHECK_THAT(errorOf([&] { selectRegressionFiles({scratch.dir().string()}, kGardenFormat, std::nullopt); }),
               Catch::StartsWith(file + ":") && Catch::EndsWith(": expect.slow: expected true or false, got 'maybe'"));
}

TEST_CASE("Regression: --update keeps the slow mark", "[regression]") {
    const ScratchFolder scratch;
    const std::string tiny = readFile(repositoryPath("scenarios/garden-tiny.yaml"));
    const std::string file =
        scratch.write("slow.yaml", replacedOnce(markedSlowCopy(tiny), "rain: {start: [0.5]", "rain: {start: [0.75]"));
    const RegressionCase c = loadRegressionCase(file, kGardenFormat);
    const ExpectationsUpdate u = updateExpectations(c, observe(c));
    CHECK(u.changes.size() == 8);  // as without the mark: the values and outcomes of both policies
    const std::string section = renderExpectSection(u.expectations);
    CHECK_THAT(section, Catch::StartsWith("expect:\n  slow: true\n  model:\n"));
    CHECK(markedSlow(withExpectSection(c.text, file, section), file));
}
