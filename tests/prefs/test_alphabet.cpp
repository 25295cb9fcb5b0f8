// Alphabets, labels, traces and the option names.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/pref_spec.h"
#include "poplar/prefs/semantics.h"

using poplar::base::InputError;
using poplar::base::SourceLocation;
using namespace poplar::planner;

TEST_CASE("alphabets list their labels in a fixed order") {
    const std::vector<std::string> props = {"tulip", "daisy", "orchid"};
    CHECK(Alphabet().labels(props, {}) == std::vector<Symbol>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(Alphabet::singletons().labels(props, {}) == std::vector<Symbol>{0, 1, 2, 4});
    CHECK(Alphabet::explicitLabels({{"orchid"}, {}, {"daisy", "tulip"}}).labels(props, {}) ==
          std::vector<Symbol>{4, 0, 3});
    CHECK_THROWS_WITH(Alphabet::explicitLabels({}).labels(props, SourceLocation{"f", 3, "alphabet"}),
                      "f:3: alphabet: the explicit alphabet has no labels");
    CHECK(Alphabet::fromName("singletons", {}).kind() == Alphabet::Kind::kSingletons);
    CHECK(Alphabet::fromName("powerset", {}).name() == "powerset");
    CHECK(Alphabet::explicitLabels({{}}).name() == "explicit");
    CHECK_THROWS_WITH(Alphabet::fromName("letters", SourceLocation{"f", 2, "alphabet"}),
                      "f:2: alphabet: unknown alphabet 'letters'; expected powerset, singletons or an explicit "
                      "list of labels");
}

TEST_CASE("labels and traces as text") {
    const std::vector<std::string> props = {"tulip", "daisy", "orchid"};
    CHECK(formatLabel(0, props) == "{}");
    CHECK(formatLabel(5, props) == "{tulip, orchid}");
    const std::vector<Symbol> trace = {1, 0, 6};
    CHECK(formatTrace(trace, props) == "tulip;;daisy,orchid");
    CHECK(parseTrace("tulip;;daisy,orchid", props, {}) == trace);
    CHECK(parseTrace(" tulip ; ; orchid , daisy", props, {}) == trace);
    CHECK(parseTrace("", props, {}) == std::vector<Symbol>{0});  // one step, nothing holds
    CHECK(parseTrace(";", props, {}) == std::vector<Symbol>{0, 0});
    CHECK(splitTrace(";tulip;daisy,orchid", {}) ==
          std::vector<std::vector<std::string>>{{}, {"tulip"}, {"daisy", "orchid"}});
    const SourceLocation where{"--trace", 0, ""};
    CHECK_THROWS_WITH(parseTrace("tulip;rose", props, where),
                      "--trace: label 2: unknown proposition 'rose' (the propositions are tulip, daisy, orchid)");
    CHECK_THROWS_WITH(parseTrace("daisy,daisy", props, where), "--trace: label 1: proposition 'daisy' is named twice");
    CHECK_THROWS_WITH(parseTrace(";tulip,", props, where),
                      "--trace: label 2 'tulip,': an empty proposition name next to ','");
}

TEST_CASE("semantics and completeness names") {
    for (Semantics s :
         {Semantics::kAE, Semantics::kEA, Semantics::kAA, Semantics::kMaxAE, Semantics::kMaxEA, Semantics::kMaxAA})
        CHECK(parseSemantics(semanticsName(s), {}) == s);
    CHECK_THROWS_WITH(parseSemantics("maxae", SourceLocation{"f", 4, "semantics"}),
                      "f:4: semantics: unknown semantics 'maxae'; expected AE, EA, AA, MaxAE, MaxEA or MaxAA");
    for (Completeness c : {Completeness::kNone, Completeness::kIncomparable, Completeness::kMinimal})
        CHECK(parseCompleteness(completenessName(c), {}) == c);
    CHECK_THROWS_AS(parseCompleteness("all", {}), InputError);
}
