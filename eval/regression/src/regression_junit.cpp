#include <cstdio>

#include "poplar/regression/regression_report.h"

namespace poplar::eval {

namespace {

/// Text escaped for an XML attribute or element; control characters other than tab and newline are dropped
/// (XML 1.0 cannot carry them).
std::string xmlEscaped(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            case '\n':
                out += "&#10;";
                break;
            case '\t':
                out += "&#9;";
                break;
            default:
                if (static_cast<unsigned char>(ch) >= 0x20) out += ch;
        }
    }
    return out;
}

std::string attr(const char* name, const std::string& value) {
    return std::string(" ") + name + "=\"" + xmlEscaped(value) + "\"";
}

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    return buf;
}

}  // namespace

std::string regressionJunit(const std::vector<ScenarioReport>& reports) {
    std::size_t checks = 0, failures = 0, skipped = 0;
    double total = 0;
    std::string suites;
    for (const ScenarioReport& r : reports) {
        // A skipped file is one skipped test case, `expect`, with the reason.
        const bool skip = !r.skipped.empty();
        suites += "  <testsuite" + attr("name", r.scenario) + attr("file", r.file) +
                  attr("tests", std::to_string(skip ? 1 : r.checks.size())) +
                  attr("failures", std::to_string(r.failures())) + attr("errors", "0") +
                  attr("skipped", skip ? "1" : "0") + attr("time", seconds(r.seconds)) + ">\n";
        if (skip)
            suites += "    <testcase" + attr("classname", r.scenario) + attr("name", "expect") + attr("file", r.file) +
                      attr("time", seconds(0)) + ">\n      <skipped" + attr("message", r.skipped) +
                      "/>\n    </testcase>\n";
        for (const CheckResult& c : r.checks) {
            suites += "    <testcase" + attr("classname", r.scenario) + attr("name", c.name) + attr("file", r.file) +
                      attr("line", std::to_string(c.line)) + attr("time", seconds(c.seconds));
            if (c.passed) {
                suites += "/>\n";
                continue;
            }
            suites += ">\n      <failure" + attr("type", "regression") + attr("message", c.message) + ">" +
                      xmlEscaped("expected " + c.expected.dump() + ", got " + c.got.dump()) + "</failure>\n";
            suites += "    </testcase>\n";
        }
        suites += "  </testsuite>\n";
        checks += r.checks.size();
        failures += r.failures();
        skipped += skip ? 1 : 0;
        total += r.seconds;
    }
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" + attr("name", "poplar regress") +
           attr("tests", std::to_string(checks + skipped)) + attr("failures", std::to_string(failures)) +
           attr("errors", "0") + attr("skipped", std::to_string(skipped)) + attr("time", seconds(total)) + ">\n" +
           suites + "</testsuites>\n";
}

}  // namespace poplar::eval
