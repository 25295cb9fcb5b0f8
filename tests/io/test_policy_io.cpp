// Policy files: JSON and CSV written and read back; validation of a read policy against its model.

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/io/policy_io.h"

using namespace poplar::planner;
using poplar::base::InputError;

namespace {

/// 0: N -> {1: .5, 3: .5}, E -> {2}, N (again) -> {3}; 1: stop -> {3}; 2: W -> {0}, stop -> {3}; 3: goal.
/// State 0 has two choices named "N", so "N" alone does not identify a choice there.
SparseModel testModel() {
    SparseModelBuilder b;
    b.startState();
    b.startRow(b.actionId("N"));
    b.addEntry(1, 0.5);
    b.addEntry(3, 0.5);
    b.startRow(b.actionId("E"));
    b.addEntry(2, 1.0);
    b.startRow(b.actionId("N"));
    b.addEntry(3, 1.0);
    b.startState();
    b.startRow(b.actionId("stop"));
    b.addEntry(3, 1.0);
    b.startState();
    b.startRow(b.actionId("W"));
    b.addEntry(0, 1.0);
    b.startRow(b.actionId("stop"));
    b.addEntry(3, 1.0);
    b.startState();
    return std::move(b).build(0);
}

// Names with a comma and a quote, as product names "(s, q)" have, to exercise CSV quoting.
std::string nameOf(StateId s) { return s == 2 ? "(say \"hi\", q1)" : "(s" + std::to_string(s) + ", q0)"; }

/// rows: 0 N, 1 E, 2 N, 3 stop, 4 W, 5 stop. Stochastic in states 0 and 2.
Policy stochasticPolicy() { return Policy::stochastic(testModel(), {0.25, 0.75, 0.0, 1.0, 0.1, 0.9}); }

/// The probability of every row, in row order.
std::vector<double> rowProbs(const SparseModel& m, const Policy& p) {
    std::vector<double> out;
    for (StateId s = 0; s < m.numStates(); ++s)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) out.push_back(p.probability(s, r));
    return out;
}

std::string jsonOf(const SparseModel& m, const Policy& p, const StateNameFn& name = nameOf) {
    std::ostringstream out;
    writePolicyJson(out, m, p, name);
    return out.str();
}

std::string readError(const std::string& text, const SparseModel& m, const StateNameFn& name = {}) {
    try {
        parsePolicyJson(text, m, "pol.json", name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// The JSON of a valid policy for testModel() with `edit` applied to its parsed document.
template <class Edit>
std::string edited(Edit edit) {
    const SparseModel m = testModel();
    nlohmann::json doc = nlohmann::json::parse(jsonOf(m, stochasticPolicy()));
    edit(doc);
    return doc.dump();
}

}  // namespace

TEST_CASE("Policy JSON lists each non-goal state with its names, actions and probabilities", "[policy-io]") {
    const SparseModel m = testModel();
    const std::string text = jsonOf(m, stochasticPolicy());
    const nlohmann::json doc = nlohmann::json::parse(text);
    CHECK(doc["format"] == "poplar-policy");
    CHECK(doc["version"] == 1);
    CHECK(doc["deterministic"] == false);
    CHECK(doc["num_states"] == 4);
    CHECK(doc["num_rows"] == 6);
    REQUIRE(doc["states"].size() == 3);  // the goal state 3 has no entry
    const auto& s0 = doc["states"][0];
    CHECK(s0["state"] == 0);
    CHECK(s0["name"] == "(s0, q0)");
    // Only the choices with positive probability: N (choice 0) and E (choice 1), not the second N.
    REQUIRE(s0["choices"].size() == 2);
    CHECK(s0["choices"][0] == nlohmann::json({{"choice", 0}, {"action", "N"}, {"probability", 0.25}}));
    CHECK(s0["choices"][1] == nlohmann::json({{"choice", 1}, {"action", "E"}, {"probability", 0.75}}));
    CHECK(doc["states"][2]["name"] == "(say \"hi\", q1)");
    CHECK(doc["states"][2]["choices"][1]["probability"] == 0.9);
    // One state per line: 7 header lines, 3 entries, 2 closing lines.
    CHECK(std::count(text.begin(), text.end(), '\n') == 7 + 3 + 2);

    // Read back: exactly the same row probabilities, with and without name checking.
    CHECK(rowProbs(m, parsePolicyJson(text, m, "pol.json")) == rowProbs(m, stochasticPolicy()));
    CHECK(rowProbs(m, parsePolicyJson(text, m, "pol.json", nameOf)) == rowProbs(m, stochasticPolicy()));

    // A deterministic policy is flagged as such and also reads back exactly.
    const Policy det = Policy::deterministic(m, {2, 3, 4, 0});
    const std::string detText = jsonOf(m, det, {});
    CHECK(nlohmann::json::parse(detText)["deterministic"] == true);
    CHECK(detText.find("\"name\"") == std::string::npos);  // no name function, no names
    CHECK(rowProbs(m, parsePolicyJson(detText, m, "det.json")) == rowProbs(m, det));
}

TEST_CASE("Policy JSON may name a choice by a unique action alone", "[policy-io]") {
    const SparseModel m = testModel();
    // States 1 and 2 have distinct action names (state 0 has two "N" and keeps its choice indices).
    const std::string text = edited([](nlohmann::json& doc) {
        for (int s = 1; s <= 2; ++s)
            for (auto& choice : doc["states"][s]["choices"]) choice.erase("choice");
    });
    CHECK(rowProbs(m, parsePolicyJson(text, m, "pol.json")) == rowProbs(m, stochasticPolicy()));
}

TEST_CASE("Policy JSON files are written atomically and read back", "[policy-io]") {
    const SparseModel m = testModel();
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("poplar-policy-" + std::to_string(::getpid()) + ".json");
    writePolicyJson(path, m, stochasticPolicy(), nameOf);
    CHECK(rowProbs(m, readPolicyJson(path, m, nameOf)) == rowProbs(m, stochasticPolicy()));
    std::filesystem::remove(path);
    CHECK_THROWS_WITH(readPolicyJson(path, m), Catch::Contains(path.string()) && Catch::Contains("cannot open"));
    CHECK_THROWS_AS(writePolicyJson(path / "not-a-dir" / "p.json", m, stochasticPolicy(), nameOf), InputError);
}

TEST_CASE("Policy JSON problems are InputErrors naming the file, the key and the problem", "[policy-io]") {
    const SparseModel m = testModel();
    using nlohmann::json;
    struct Case {
        std::string text, expected;
    };
    auto choice = [](json& doc, int s, int c) -> json& { return doc["states"][s]["choices"][c]; };
    const std::vector<Case> cases = {
        {"{\"format\": ", "pol.json: invalid JSON"},
        {"[1, 2]", "pol.json: the policy must be a JSON object"},
        {edited([](json& d) { d["format"] = "other"; }), "pol.json: format: expected \"poplar-policy\""},
        {edited([](json& d) { d["version"] = 2; }), "pol.json: version: version 2 is not supported"},
        {edited([](json& d) { d["num_states"] = 5; }), "pol.json: num_states: the policy is for a model with 5"},
        {edited([](json& d) { d.erase("states"); }), "pol.json: states: missing"},
        {edited([](json& d) { d["states"][1]["state"] = 9; }), "pol.json: states[1].state: unknown state 9"},
        {edited([](json& d) { d["states"][1]["state"] = 3; }),
         "pol.json: states[1].state: state 3 has no choices (a goal state)"},
        {edited([](json& d) { d["states"][1]["state"] = -1; }),
         "pol.json: states[1].state: expected a non-negative integer"},
        {edited([](json& d) { d["states"][1]["state"] = 0; }), "pol.json: states[1].state: state 0 has a second entry"},
        {edited([](json& d) { d["states"].erase(1); }), "pol.json: states: state 1 has choices but no entry"},
        {edited([&](json& d) { choice(d, 0, 1)["choice"] = 7; }),
         "pol.json: states[0].choices[1].choice: unknown choice 7 of state 0"},
        {edited([&](json& d) { choice(d, 0, 1)["action"] = "W"; }),
         "pol.json: states[0].choices[1].action: choice 1 of state 0 is action 'E', not 'W'"},
        {edited([&](json& d) { choice(d, 0, 0).erase("choice"); }),
         "pol.json: states[0].choices[0].action: action 'N' names several choices of state 0"},
        {edited([&](json& d) {
             choice(d, 1, 0).erase("choice");
             choice(d, 1, 0)["action"] = "fly";
         }),
         "pol.json: states[1].choices[0].action: unknown action 'fly' of state 1"},
        {edited([&](json& d) {
             choice(d, 1, 0).erase("choice");
             choice(d, 1, 0).erase("action");
         }),
         "pol.json: states[1].choices[0]: needs \"choice\" or \"action\""},
        {edited([&](json& d) { choice(d, 0, 0)["probability"] = -0.25; }),
         "pol.json: states[0].choices[0].probability: probability -0.25 is not in [0, 1]"},
        {edited([&](json& d) { choice(d, 0, 0)["probability"] = 1.5; }),
         "pol.json: states[0].choices[0].probability: probability 1.5 is not in [0, 1]"},
        {edited([&](json& d) { choice(d, 0, 0)["probability"] = "half"; }),
         "pol.json: states[0].choices[0].probability: expected a number"},
        {edited([&](json& d) { choice(d, 0, 0)["probability"] = 0.125; }),
         "pol.json: states[0].choices: the probabilities of state 0 sum to 0.875, not 1"},
        {edited([&](json& d) { choice(d, 0, 1) = choice(d, 0, 0); }),
         "pol.json: states[0].choices[1]: choice 0 of state 0 is listed twice"},
        {edited([](json& d) { d["states"][0]["choices"] = json::array(); }),
         "pol.json: states[0].choices: expected a non-empty array"},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        CHECK_THAT(readError(c.text, m), Catch::Contains(c.expected));
    }
    // Names are checked only when the reader is given them.
    const std::string renamed = edited([](json& d) { d["states"][1]["name"] = "(s7, q3)"; });
    CHECK(readError(renamed, m).empty());
    CHECK_THAT(readError(renamed, m, nameOf),
               Catch::Contains("pol.json: states[1].name: state 1 is named '(s7, q3)' in the file but '(s1, q0)'"));
}

TEST_CASE("Policy CSV has one row per non-goal state with quoted names", "[policy-io]") {
    const SparseModel m = testModel();
    std::ostringstream out;
    writePolicyCsv(out, m, stochasticPolicy(), nameOf);
    CHECK(out.str() ==
          "state,name,actions,choices,probabilities\n"
          "0,\"(s0, q0)\",N;E,0;1,0.25;0.75\n"
          "1,\"(s1, q0)\",stop,0,1.0\n"
          "2,\"(say \"\"hi\"\", q1)\",W;stop,0;1,0.1;0.9\n");

    std::ostringstream det;
    writePolicyCsv(det, m, Policy::deterministic(m, {2, 3, 5, 0}), {});
    CHECK(det.str() == "state,name,actions,choices,probabilities\n0,0,N,2,1.0\n1,1,stop,0,1.0\n2,2,stop,1,1.0\n");
}

namespace {

std::string csvOf(const SparseModel& m, const Policy& p, const StateNameFn& name = nameOf) {
    std::ostringstream out;
    writePolicyCsv(out, m, p, name);
    return out.str();
}

std::string csvError(const std::string& text, const StateNameFn& name = nameOf) {
    try {
        parsePolicyCsv(text, testModel(), "pol.csv", name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("Policy CSV reads back exactly what was written", "[policy-io]") {
    const SparseModel m = testModel();
    const std::string text = csvOf(m, stochasticPolicy());
    CHECK(rowProbs(m, parsePolicyCsv(text, m, "pol.csv", nameOf)) == rowProbs(m, stochasticPolicy()));
    CHECK(rowProbs(m, parsePolicyCsv(text, m, "pol.csv")) == rowProbs(m, stochasticPolicy()));
    // Without names the writer puts the state number in the name column; that reads back with names checked too.
    const Policy det = Policy::deterministic(m, {2, 3, 5, 0});
    CHECK(rowProbs(m, parsePolicyCsv(csvOf(m, det, {}), m, "det.csv", nameOf)) == rowProbs(m, det));
    // Probabilities that are not short decimals: the writer's shortest round-trip form reads back exactly.
    const Policy odd = Policy::stochastic(m, {1.0 / 3, 2.0 / 3, 0.0, 1.0, 1e-7, 1 - 1e-7});
    CHECK(rowProbs(m, parsePolicyCsv(csvOf(m, odd), m, "odd.csv", nameOf)) == rowProbs(m, odd));
    // CRLF line ends, and no line break after the last row.
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    crlf.resize(crlf.size() - 2);
    CHECK(rowProbs(m, parsePolicyCsv(crlf, m, "pol.csv", nameOf)) == rowProbs(m, stochasticPolicy()));

    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("poplar-policy-" + std::to_string(::getpid()) + ".csv");
    writePolicyCsv(path, m, stochasticPolicy(), nameOf);
    CHECK(rowProbs(m, readPolicyCsv(path, m, nameOf)) == rowProbs(m, stochasticPolicy()));
    std::filesystem::remove(path);
    CHECK_THROWS_WITH(readPolicyCsv(path, m), Catch::Contains(path.string()) && Catch::Contains("cannot open"));
}

TEST_CASE("Policy CSV problems are InputErrors naming the file, the line, the column and the problem", "[policy-io]") {
    const std::string header = "state,name,actions,choices,probabilities\n";
    const std::string s1 = "1,\"(s1, q0)\",stop,0,1.0\n", s2 = "2,\"(say \"\"hi\"\", q1)\",W;stop,0;1,0.1;0.9\n";
    const std::string s0 = "0,\"(s0, q0)\",N;E,0;1,0.25;0.75\n";
    struct Case {
        std::string text, expected;
    };
    const std::vector<Case> cases = {
        {"", "pol.csv:1: expected the header state,name,actions,choices,probabilities"},
        {"state,name\n" + s0, "pol.csv:1: expected the header"},
        {header + "0,\"(s0, q0)\",N;E,0;1\n", "pol.csv:2: expected 5 fields, got 4"},
        {header + "x,\"(s0, q0)\",N;E,0;1,0.25;0.75\n", "pol.csv:2: state: 'x' is not a non-negative integer"},
        {header + "-1,\"(s0, q0)\",N;E,0;1,0.25;0.75\n", "pol.csv:2: state: '-1' is not a non-negative integer"},
        {header + s0 + s1 + "9,a,W,0,1\n", "pol.csv:4: state: unknown state 9 (the model has 4 states)"},
        {header + s0 + s1 + "3,a,W,0,1\n", "pol.csv:4: state: state 3 '(s3, q0)' has no choices (a goal state)"},
        {header + s0 + s0, "pol.csv:3: state: state 0 has a second entry"},
        {header + s0 + s2, "pol.csv: state 1 '(s1, q0)' has choices but no entry (a policy for another model?)"},
        {header + "0,\"(s0, q1)\",N;E,0;1,0.25;0.75\n",
         "pol.csv:2: name: state 0 is named '(s0, q1)' in the file but '(s0, q0)' in the model (a policy for another "
         "model?)"},
        {header + "0,\"(s0, q0)\",N;E,0,0.25;0.75\n",
         "pol.csv:2: probabilities: 2 actions, 1 choices and 2 probabilities: expected as many of each"},
        {header + "0,\"(s0, q0)\",N;E,0;7,0.25;0.75\n", "pol.csv:2: choices: unknown choice 7 of state 0"},
        {header + "0,\"(s0, q0)\",N;W,0;1,0.25;0.75\n",
         "pol.csv:2: actions: choice 1 of state 0 '(s0, q0)' is action 'E', not 'W'"},
        {header + "0,\"(s0, q0)\",N;N,0;0,0.25;0.75\n",
         "pol.csv:2: probabilities: choice 0 of state 0 is listed twice"},
        {header + "0,\"(s0, q0)\",N;E,0;1,0.25;x\n", "pol.csv:2: probabilities: 'x' is not a number"},
        {header + "0,\"(s0, q0)\",N;E,0;1,-0.25;1.25\n",
         "pol.csv:2: probabilities: probability -0.25 is not in [0, 1]"},
        {header + "0,\"(s0, q0)\",N;E,0;1,0.25;0.5\n",
         "pol.csv:2: probabilities: the probabilities of state 0 '(s0, q0)' sum to 0.75, not 1"},
        {header + "0,\"(s0, q0),N;E,0;1,0.25;0.75\n", "pol.csv:2: a quoted field is not closed"},
        {header + "0,\"(s0, q0)\"x,N;E,0;1,0.25;0.75\n", "pol.csv:2: text after the closing quote of a field"},
        {header + "0,(s0\"q0),N;E,0;1,0.25;0.75\n", "pol.csv:2: a quote inside an unquoted field"},
        {header + s0 + "\n" + s1 + s2, "pol.csv:3: expected 5 fields, got 1"},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        CHECK_THAT(csvError(c.text), Catch::Contains(c.expected));
    }
    // A quoted line break moves the numbers of the following lines (names are not checked here).
    CHECK_THAT(csvError(header + s0 + "1,\"(s1,\nq0)\",stop,0,1.0\n" + "2,x,W,0,2\n", {}),
               Catch::Contains("pol.csv:5: probabilities: probability 2 is not in [0, 1]"));
}
