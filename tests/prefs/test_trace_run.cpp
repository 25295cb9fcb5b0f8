// Traces through a compiled specification: formulas and class agree with the recursive evaluator's outcome.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "poplar/prefs/trace_run.h"
#include "spec_builder.h"

using poplar::planner::Alphabet;
using poplar::planner::compilePrefs;
using poplar::planner::runTrace;

TEST_CASE("a trace's formulas and class") {
    // fa = F a > fb = F b; completion below both.
    auto spec = prefs_test::specOf({"a", "b"}, {{"fa", "F a"}, {"fb", "F b"}}, {{"fa", ">", "fb"}});
    const auto c = compilePrefs(spec);
    auto className = [&](const std::vector<std::uint32_t>& trace) {
        return c.pdfa.classNames()[runTrace(c, trace, {}).pdfaClass];
    };
    CHECK(runTrace(c, std::vector<std::uint32_t>{0, 2, 1}, {}).formulas == std::vector<std::uint32_t>{0, 1});
    CHECK(className({0, 2, 1}) == "fa");  // MaxAE: {fa, fb} compares as {fa}
    CHECK(runTrace(c, std::vector<std::uint32_t>{2}, {}).formulas == std::vector<std::uint32_t>{1});
    CHECK(className({2}) == "fb");
    CHECK(runTrace(c, std::vector<std::uint32_t>{0, 0}, {}).formulas == std::vector<std::uint32_t>{2});
    CHECK(className({0, 0}) == "completion");
    spec.alphabet = Alphabet::singletons();
    const auto s = compilePrefs(spec);
    CHECK_THROWS_WITH(runTrace(s, std::vector<std::uint32_t>{1, 3}, poplar::base::SourceLocation{"", 0, "--trace"}),
                      "--trace: label 2 {a, b} is not in the alphabet");
}
