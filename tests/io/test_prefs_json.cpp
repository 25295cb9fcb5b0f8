// prefs.json and the --trace --json line on a specification solved by hand: over a and b, fa = F a, fa2 = F a & true
// (the same language: merged into fa), fb = F b, fa > fb, completion minimal (the completion !(fa | fb) below
// both). Outcomes: {fa, fb} and {fa} have the same maximal element fa, so under MaxAE they are one class, above
// {fb}, above {completion}. The minimal PDFA: one state per class (the initial state reads like "nothing yet",
// whose class is the completion's).

#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "poplar/io/prefs_json.h"
#include "poplar/io/prefs_spec_yaml.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/prefs_compiler.h"
#include "poplar/prefs/trace_run.h"

using namespace poplar::planner;
using Json = nlohmann::ordered_json;

namespace {

TraceVerdict verdictOf(const std::string& trace, const CompiledPrefs& compiled) {
    const poplar::base::SourceLocation where{"--trace", 0, ""};
    return runTrace(compiled, parseTrace(trace, compiled.propositions, where), where);
}

const char* kSpec = R"(propositions: [a, b]
formulas:
  fa: "F a"
  fa2: "F a & true"
  fb: "F b"
preferences:
  - "fa > fb"
)";

/// The class (by name) holding exactly the outcome `outcome` (a list of formula names), from prefs.json.
std::string classOf(const Json& json, const std::vector<std::string>& outcome) {
    for (const Json& c : json["classes"])
        for (const Json& o : c["outcomes"])
            if (o.get<std::vector<std::string>>() == outcome) return c["name"].get<std::string>();
    return "";
}

}  // namespace

TEST_CASE("prefs.json: a specification solved by hand", "[prefs]") {
    const PrefSpec spec = parsePrefSpecYaml(kSpec, "small.prefs.yaml");
    const CompiledPrefs compiled = compilePrefs(spec);
    const Json json = prefsToJson(spec, compiled);

    CHECK(json["source"] == "small.prefs.yaml");
    CHECK(json["propositions"] == Json({"a", "b"}));
    CHECK(json["semantics"] == "MaxAE");
    CHECK(json["complete"] == "minimal");
    CHECK(json["alphabet"]["kind"] == "powerset");
    const std::set<std::vector<std::string>> labels(json["alphabet"]["labels"].begin(),
                                                    json["alphabet"]["labels"].end());
    CHECK(labels == std::set<std::vector<std::string>>{{}, {"a"}, {"b"}, {"a", "b"}});

    const Json& formulas = json["formulas"];
    REQUIRE(formulas.size() == 4);  // the three of the file, then the completion
    CHECK(formulas[0]["name"] == "fa");
    CHECK(formulas[0]["line"] == 3);
    CHECK(formulas[0]["dfa_states"] == 2);  // F a: not yet, seen
    CHECK(formulas[1]["name"] == "fa2");
    CHECK(formulas[1]["same_as"] == "fa");
    CHECK(formulas[2]["name"] == "fb");
    CHECK(formulas[2]["same_as"] == "fb");
    CHECK(formulas[2]["text"] == "F b");
    CHECK(formulas[3]["completion"] == true);
    CHECK(formulas[0]["completion"] == false);

    REQUIRE(json["preferences"].size() == 1);
    CHECK(json["preferences"][0] == Json({{"left", "fa"}, {"op", ">"}, {"right", "fb"}, {"line", 7}}));

    CHECK(json["pdfa"]["classes"] == 3);
    CHECK(json["pdfa"]["states"] == 3);
    CHECK(json["pdfa"]["states"] == compiled.pdfa.numStates());
    const std::string top = classOf(json, {"fa"});
    const std::string middle = classOf(json, {"fb"});
    const std::string bottom = classOf(json, {"completion"});
    REQUIRE(!top.empty());
    CHECK(classOf(json, {"fa", "fb"}) == top);
    REQUIRE(!middle.empty());
    REQUIRE(!bottom.empty());
    CHECK(std::set<std::string>{top, middle, bottom}.size() == 3);
    const std::set<std::vector<std::string>> better(json["better"].begin(), json["better"].end());
    CHECK(better.count({top, middle}) == 1);
    CHECK(better.count({middle, bottom}) == 1);
    CHECK(better.count({middle, top}) == 0);
    CHECK(better.count({bottom, middle}) == 0);

    const Json& t = json["timings_seconds"];
    CHECK(t["total"].get<double>() == Approx(t["formulas"].get<double>() + t["product"].get<double>() +
                                             t["classes"].get<double>() + t["minimise"].get<double>()));
    CHECK(t["formulas"].get<double>() >= 0);
}

TEST_CASE("prefs --trace --json: a trace's formulas in spec order and its class", "[prefs]") {
    const PrefSpec spec = parsePrefSpecYaml(kSpec, "small.prefs.yaml");
    const CompiledPrefs compiled = compilePrefs(spec);
    const Json json = prefsToJson(spec, compiled);
    const std::string trace = "b;;a,b";  // F a and F b hold, so fa, fa2 and fb
    const Json line = traceToJson(trace, compiled, verdictOf(trace, compiled));
    CHECK(line["trace"] == trace);
    CHECK(line["formulas"] == Json({"fa", "fa2", "fb"}));
    CHECK(line["class"] == classOf(json, {"fa"}));
    const std::string onlyB = "b";
    const Json lineB = traceToJson(onlyB, compiled, verdictOf(onlyB, compiled));
    CHECK(lineB["formulas"] == Json({"fb"}));
    CHECK(lineB["class"] == classOf(json, {"fb"}));
}
