#pragma once
/// \file
/// `poplar regress --update`: rewrites a scenario's expectations from what a run observed, for deliberate
/// changes. Only the `expect:` section changes (the lines from `expect:` to the next top-level key or the end of
/// the file, without the blank lines and column-0 comments just before that point); everything else, comments
/// included, stays byte for byte, wherever the section is. Within the section,
/// entries that still hold keep the text they were written with; comments inside the section are not kept.

#include <string>
#include <vector>

#include "poplar/regression/expectations.h"
#include "poplar/regression/regression.h"

namespace poplar::eval {

/// One expectation an update changed.
struct ExpectationChange {
    std::string key;  ///< dotted key, e.g. "expect.policies[0].outcomes.p1"
    int line = 0;     ///< its line before the update (0: it was not written)
    std::string before, after;
};

struct ExpectationsUpdate {
    Expectations expectations;
    std::vector<ExpectationChange> changes;  ///< empty: nothing to rewrite
};

/// The case's expectations with every entry that does not hold replaced by what was observed (model sizes and the
/// front's vertex count when they differ, value and outcome entries beyond their tolerance, verdicts). Settings
/// (weights, orders, tolerances, epsilon, engine, seed, rollouts, alpha) are kept. A case without a section gets
/// defaultExpectations filled in.
ExpectationsUpdate updateExpectations(const RegressionCase& c, const Observed& observed);

/// The text of an `expect:` section in the canonical layout (docs/regression.md), ending with a newline. An
/// entry's `order` is written when the file wrote it (or defaultExpectations did).
std::string renderExpectSection(const Expectations& e);

/// `text` with its `expect:` section (ExpectSection) replaced by `section`, or with `section` appended when it has
/// none. Throws InputError when the section does not start its line.
std::string withExpectSection(const std::string& text, const std::string& sourceName, const std::string& section);

}  // namespace poplar::eval
