#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "class_orders.h"
#include "poplar/automata/pdfa.h"
#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/io/dot.h"
#include "poplar/io/pdfa_yaml.h"

using Catch::Contains;
using poplar::base::InputError;
using poplar::planner::ClassMask;
using poplar::planner::Guard;
using poplar::planner::loadPdfa;
using poplar::planner::Pdfa;
using poplar::planner::PdfaSpec;
using poplar::test::classGraphSpec;
using poplar::test::classSet;

namespace {

const std::string kSourceDir = POPLAR_SOURCE_DIR;

std::uint32_t indexOf(const std::vector<std::string>& names, const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<std::uint32_t>(i);
    FAIL("no name '" << name << "'");
    return 0;
}

// a weak-stochastic dominates b on the given vectors: >= everywhere and > somewhere.
bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
    bool strict = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] < b[i]) return false;
        strict = strict || a[i] > b[i];
    }
    return strict;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no InputError");
    return "";
}

// A scratch directory removed at the end of the test.
class TempDir {
  public:
    TempDir() {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("poplar_test_pdfa_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string file = (path_ / name).string();
        std::ofstream(file) << text;
        return file;
    }
    std::string path(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

// A valid PDFA file; the error cases below edit its lines (numbered from 1).
const std::vector<std::string> kBase = {
    "propositions: [a, b]",                     // 1
    "states:",                                  // 2
    "  - q0",                                   // 3
    "  - q1",                                   // 4
    "  - q2",                                   // 5
    "initial: q0",                              // 6
    "transitions:",                             // 7
    "  - {from: q0, guard: \"a\", to: q1}",     // 8
    "  - {from: q0, guard: \"!a\", to: q2}",    // 9
    "  - {from: q1, guard: \"true\", to: q1}",  // 10
    "  - {from: q2, guard: \"true\", to: q2}",  // 11
    "classes:",                                 // 12
    "  best: [q1]",                             // 13
    "  mid: [q2]",                              // 14
    "  worst: [q0]",                            // 15
    "better:",                                  // 16
    "  - [best, mid]",                          // 17
    "  - [mid, worst]",                         // 18
};

// kBase with line `line` replaced by `text` (which may hold several lines, or none when empty).
std::string edited(std::map<int, std::string> edits, std::vector<std::string> append = {}) {
    std::string out;
    for (std::size_t i = 0; i < kBase.size(); ++i) {
        auto it = edits.find(static_cast<int>(i + 1));
        if (it == edits.end())
            out += kBase[i] + "\n";
        else if (!it->second.empty())
            out += it->second + "\n";
    }
    for (const auto& line : append) out += line + "\n";
    return out;
}

std::string joinedBase() { return edited({}); }

// Loading `text` from a file must fail with a message starting "file:line: " ("file: " for line 0).
std::string fileError(const TempDir& dir, const std::string& text, int line) {
    const std::string file = dir.write("case.pdfa.yaml", text);
    const std::string message = errorOf([&] { loadPdfa(file); });
    INFO(message);
    CHECK(message.rfind(file + (line > 0 ? ":" + std::to_string(line) : "") + ": ", 0) == 0);
    return message;
}

// The spec's rule for the garden automaton: `flower` is the single flower of the label, or "" for any other label.
std::string gardenNext(const std::string& q, const std::string& flower) {
    if (flower.empty()) return q;
    if (q == "q0") return flower == "tulip" ? "q1" : flower == "daisy" ? "q3" : "q5";
    if (q == "q1") return flower == "tulip" ? "q1" : "q2";
    if (q == "q3") return flower == "daisy" ? "q3" : "q4";
    if (q == "q5") return flower == "orchid" ? "q5" : "q4";
    return q;  // q2 and q4 absorb
}

struct DotGraph {
    std::map<std::string, std::string> labels;      // node id -> label
    std::map<std::string, std::string> clusters;    // node id -> cluster label
    std::vector<std::array<std::string, 3>> edges;  // from id, to id, label
    std::set<std::string> points;                   // ids of shape=point nodes
};

DotGraph parseDot(const std::string& dot) {
    static const std::regex edge(R"re(^\s*"([^"]+)" -> "([^"]+)"(?: \[label="([^"]*)"\])?;$)re");
    static const std::regex node(R"re(^\s*"([^"]+)" \[(.*)\];$)re");
    static const std::regex label(R"re(label="((?:[^"\\]|\\.)*)")re");
    static const std::regex clusterLabel(R"re(^\s*label="([^"]*)";$)re");
    DotGraph g;
    std::istringstream in(dot);
    std::string line, cluster;
    std::smatch m;
    while (std::getline(in, line)) {
        if (line.find("subgraph cluster_") != std::string::npos)
            cluster = "?";
        else if (line == "  }")
            cluster.clear();
        else if (!cluster.empty() && std::regex_match(line, m, clusterLabel))
            cluster = m[1];
        else if (std::regex_match(line, m, edge))
            g.edges.push_back({m[1], m[2], m[3]});
        else if (std::regex_match(line, m, node)) {
            const std::string id = m[1], attrs = m[2];
            if (std::regex_search(attrs, m, label)) g.labels[id] = m[1];
            if (attrs.find("shape=point") != std::string::npos) g.points.insert(id);
            if (!cluster.empty()) g.clusters[id] = cluster;
        }
    }
    return g;
}

}  // namespace

TEST_CASE("paper Example 1: weak-stochastic ordering and dominance", "[pdfa]") {
    const Pdfa pdfa = loadPdfa(kSourceDir + "/tests/data/pdfa/example1.pdfa.yaml");
    REQUIRE(pdfa.classNames() == std::vector<std::string>{"a", "b", "c", "d"});
    std::vector<std::set<std::string>> ewk;
    for (ClassMask m : pdfa.weakStochasticOrdering()) ewk.push_back(classSet(pdfa, m));
    CHECK(ewk == std::vector<std::set<std::string>>{{"a"}, {"a", "b"}, {"a", "c"}, {"a", "b", "c", "d"}, {}});

    // Distributions over the outcomes a, b, c, d; vectors of P({x}^up) for x = a, b, c, d.
    auto upVector = [&](const std::vector<double>& p) {
        std::vector<double> v;
        for (std::uint32_t x = 0; x < 4; ++x) {
            double sum = 0;
            for (std::uint32_t y = 0; y < 4; ++y)
                if ((pdfa.upClosure(x) >> y) & 1u) sum += p[y];
            v.push_back(sum);
        }
        return v;
    };
    const auto v1 = upVector({0.5, 0.5, 0, 0});
    const auto v2 = upVector({0.5, 0, 0.5, 0});
    const auto v3 = upVector({0.5, 0, 0, 0.5});
    CHECK(v1 == std::vector<double>{0.5, 1, 0.5, 1});
    CHECK(v2 == std::vector<double>{0.5, 0.5, 1, 1});
    CHECK(v3 == std::vector<double>{0.5, 0.5, 0.5, 1});
    CHECK(dominates(v1, v3));
    CHECK(dominates(v2, v3));
    CHECK_FALSE(dominates(v1, v2));
    CHECK_FALSE(dominates(v2, v1));
    CHECK_FALSE(dominates(v3, v1));
}

TEST_CASE("the garden PDFA follows the spec's rules", "[pdfa]") {
    const Pdfa pdfa = loadPdfa(kSourceDir + "/scenarios/garden.pdfa.yaml");
    const std::vector<std::string> flowers = {"tulip", "daisy", "orchid"};
    REQUIRE(std::set<std::string>(pdfa.propositions().begin(), pdfa.propositions().end()) ==
            std::set<std::string>(flowers.begin(), flowers.end()));
    REQUIRE(pdfa.states() == std::vector<std::string>{"q0", "q1", "q2", "q3", "q4", "q5"});
    CHECK(pdfa.states()[pdfa.initial()] == "q0");

    // All 6 states x 8 labels, each label built by name.
    int checked = 0;
    for (std::uint32_t subset = 0; subset < 8; ++subset) {
        std::uint32_t symbol = 0;
        std::vector<std::string> members;
        for (std::uint32_t f = 0; f < 3; ++f)
            if ((subset >> f) & 1u) {
                symbol |= 1u << indexOf(pdfa.propositions(), flowers[f]);
                members.push_back(flowers[f]);
            }
        const std::string single = members.size() == 1 ? members[0] : "";
        for (std::uint32_t q = 0; q < 6; ++q) {
            INFO("state " << pdfa.states()[q] << ", label of " << members.size() << " flowers " << single);
            CHECK(pdfa.states()[pdfa.next(q, symbol)] == gardenNext(pdfa.states()[q], single));
            ++checked;
        }
    }
    CHECK(checked == 48);

    const std::map<std::string, std::set<std::string>> classes = {
        {"p1", {"q2"}}, {"p2", {"q4"}}, {"p3", {"q1"}}, {"p4", {"q0", "q3", "q5"}}};
    REQUIRE(pdfa.classNames() == std::vector<std::string>{"p1", "p2", "p3", "p4"});
    for (std::uint32_t q = 0; q < 6; ++q)
        CHECK(classes.at(pdfa.classNames()[pdfa.classOf(q)]).count(pdfa.states()[q]) == 1);

    const std::vector<std::set<std::string>> z = {{"p1"}, {"p1", "p2"}, {"p1", "p3"}, {"p1", "p2", "p3", "p4"}};
    for (std::uint32_t c = 0; c < 4; ++c) CHECK(classSet(pdfa, pdfa.upClosure(c)) == z[c]);
    CHECK(pdfa.weakStochasticOrdering().size() == 5);  // Z1..Z4 (Z4 = U) and the empty set
    CHECK(pdfa.better(0, 3));                          // p1 > p4 by transitivity
    CHECK_FALSE(pdfa.better(1, 2));                    // p2 and p3 incomparable
    CHECK_FALSE(pdfa.better(2, 1));
    CHECK_FALSE(pdfa.better(3, 0));
}

TEST_CASE("the preference closure matches brute-force reachability; cycles are named", "[pdfa]") {
    poplar::base::CounterRng rng(77, 3);
    int acyclic = 0, cyclic = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const auto m = static_cast<std::uint32_t>(1 + rng.below(7));
        std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
        std::vector<std::vector<bool>> reach(m, std::vector<bool>(m, false));  // reach[a][b]: a preferred to b
        const auto count = rng.below(m * 2);
        for (std::uint64_t e = 0; e < count; ++e) {
            const auto a = static_cast<std::uint32_t>(rng.below(m)), b = static_cast<std::uint32_t>(rng.below(m));
            if (a == b) continue;
            pairs.emplace_back(a, b);
            reach[a][b] = true;
        }
        for (std::uint32_t k = 0; k < m; ++k)
            for (std::uint32_t i = 0; i < m; ++i)
                for (std::uint32_t j = 0; j < m; ++j)
                    if (reach[i][k] && reach[k][j]) reach[i][j] = true;
        bool hasCycle = false;
        for (std::uint32_t i = 0; i < m; ++i) hasCycle = hasCycle || reach[i][i];

        PdfaSpec spec = classGraphSpec(m, pairs);
        if (hasCycle) {
            ++cyclic;
            const std::string message = errorOf([&] { Pdfa{spec}; });
            const std::string prefix = "better: preference cycle: ";
            REQUIRE(message.rfind(prefix, 0) == 0);
            // Parse "k0 -> k2 -> k0 (...": consecutive classes must be given pairs, ending where it started.
            std::string cycle = message.substr(prefix.size(), message.find(" (") - prefix.size());
            std::vector<std::uint32_t> path;
            for (std::size_t pos = 0;;) {
                const std::size_t arrow = cycle.find(" -> ", pos);
                path.push_back(indexOf(spec.classNames, cycle.substr(pos, arrow - pos)));
                if (arrow == std::string::npos) break;
                pos = arrow + 4;
            }
            INFO(message);
            REQUIRE(path.size() >= 3);
            CHECK(path.front() == path.back());
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
                CHECK(std::find(pairs.begin(), pairs.end(), std::make_pair(path[i], path[i + 1])) != pairs.end());
            continue;
        }
        ++acyclic;
        const Pdfa pdfa(spec);
        for (std::uint32_t a = 0; a < m; ++a)
            for (std::uint32_t b = 0; b < m; ++b) {
                CHECK(pdfa.better(a, b) == reach[a][b]);
                CHECK(((pdfa.upClosure(b) >> a) & 1u) == (a == b || reach[a][b]));
            }
    }
    CHECK(acyclic > 50);
    CHECK(cyclic > 50);
}

TEST_CASE("DOT export of the garden PDFA has every state, transition and class", "[pdfa]") {
    const Pdfa pdfa = loadPdfa(kSourceDir + "/scenarios/garden.pdfa.yaml");
    const DotGraph g = parseDot(poplar::planner::pdfaToDot(pdfa));
    const auto& spec = pdfa.spec();

    std::map<std::string, std::string> idOf;  // state name -> node id
    for (const auto& [id, label] : g.labels)
        if (!g.points.count(id)) idOf[label] = id;
    REQUIRE(idOf.size() == pdfa.numStates());
    for (std::uint32_t q = 0; q < pdfa.numStates(); ++q) {
        REQUIRE(idOf.count(pdfa.states()[q]));
        CHECK(g.clusters.at(idOf[pdfa.states()[q]]) == pdfa.classNames()[pdfa.classOf(q)]);
    }
    std::multiset<std::array<std::string, 3>> expected, actual;
    for (const auto& t : spec.transitions)
        expected.insert({idOf[pdfa.states()[t.from]], idOf[pdfa.states()[t.to]], t.guard.text()});
    REQUIRE(g.points.size() == 1);
    int initialArrows = 0;
    for (const auto& e : g.edges) {
        if (g.points.count(e[0])) {
            CHECK(e[1] == idOf["q0"]);
            ++initialArrows;
        } else {
            actual.insert(e);
        }
    }
    CHECK(initialArrows == 1);
    CHECK(actual == expected);
}

TEST_CASE("DOT export of the garden preference graph draws improving edges worse -> better", "[pdfa]") {
    const Pdfa pdfa = loadPdfa(kSourceDir + "/scenarios/garden.pdfa.yaml");
    const DotGraph g = parseDot(poplar::planner::preferenceGraphToDot(pdfa));
    std::map<std::string, std::string> nameOf;  // node id -> class name (first line of the label)
    for (const auto& [id, label] : g.labels) nameOf[id] = label.substr(0, label.find("\\n"));
    CHECK(nameOf.size() == 4);
    CHECK_THAT(
        g.labels.at(std::find_if(nameOf.begin(), nameOf.end(), [](auto& kv) { return kv.second == "p4"; })->first),
        Contains("q0") && Contains("q3") && Contains("q5"));
    std::set<std::pair<std::string, std::string>> edges;
    for (const auto& e : g.edges) edges.insert({nameOf.at(e[0]), nameOf.at(e[1])});
    // docs/garden.md: p4 -> p2, p4 -> p3, p2 -> p1, p3 -> p1.
    CHECK(edges ==
          std::set<std::pair<std::string, std::string>>{{"p4", "p2"}, {"p4", "p3"}, {"p2", "p1"}, {"p3", "p1"}});
}

TEST_CASE("the base test file is valid", "[pdfa]") {
    const Pdfa pdfa = poplar::planner::parsePdfa(joinedBase(), "<base>");
    CHECK(pdfa.numStates() == 3);
    CHECK(pdfa.next(0, 0b01) == 1);
    CHECK(pdfa.next(0, 0b11) == 1);
    CHECK(pdfa.next(0, 0b10) == 2);
    CHECK(pdfa.next(0, 0b00) == 2);
    CHECK(pdfa.better(0, 2));
}

TEST_CASE("PDFA file errors name the file, the line and the problem", "[pdfa]") {
    TempDir dir;
    SECTION("unreadable file") {
        const std::string file = dir.path("missing.pdfa.yaml");
        CHECK_THAT(errorOf([&] { loadPdfa(file); }), Contains(file + ": cannot open the PDFA file"));
    }
    SECTION("empty file") { CHECK_THAT(fileError(dir, "", 0), Contains("the file is empty")); }
    SECTION("YAML syntax error") {
        CHECK_THAT(fileError(dir, edited({{6, "initial: q0: x"}}), 6), Contains("YAML syntax error"));
    }
    SECTION("not a map") { CHECK_THAT(fileError(dir, "- a\n- b\n", 1), Contains("expected a map")); }
    SECTION("unknown key") {
        CHECK_THAT(fileError(dir, edited({}, {"colour: red"}), 19),
                   Contains("colour: unknown key (expected one of: propositions, alphabet, states"));
    }
    SECTION("duplicate key") {
        CHECK_THAT(fileError(dir, edited({}, {"initial: q1"}), 19),
                   Contains("initial: duplicate key (first on line 6)"));
    }
    SECTION("missing key") {
        CHECK_THAT(fileError(dir, edited({{6, ""}}), 1), Contains("initial: missing required key"));
    }
    SECTION("wrong type") {
        CHECK_THAT(fileError(dir, edited({{6, "initial: [q0]"}}), 6),
                   Contains("initial: expected a single value, not a list"));
        CHECK_THAT(fileError(dir, edited({{13, "  best: q1"}}), 13), Contains("classes: expected a list"));
        CHECK_THAT(fileError(dir, edited({{17, "  - [best]"}}), 17), Contains("better: expected a pair"));
    }
    SECTION("unknown state and class names") {
        CHECK_THAT(fileError(dir, edited({{8, "  - {from: q0, guard: \"a\", to: q9}"}}), 8),
                   Contains("to: unknown state 'q9'"));
        CHECK_THAT(fileError(dir, edited({{6, "initial: start"}}), 6), Contains("initial: unknown state 'start'"));
        CHECK_THAT(fileError(dir, edited({{14, "  mid: [q2, qq]"}}), 14), Contains("classes: unknown state 'qq'"));
        CHECK_THAT(fileError(dir, edited({{18, "  - [mid, worse]"}}), 18), Contains("better: unknown class 'worse'"));
    }
    SECTION("duplicate names") {
        CHECK_THAT(fileError(dir, edited({{5, "  - q0"}}), 5),
                   Contains("states: duplicate state 'q0' (first on line 3)"));
        CHECK_THAT(fileError(dir, edited({{14, "  best: [q2]"}}), 14),
                   Contains("classes: duplicate class 'best' (first on line 13)"));
        CHECK_THAT(fileError(dir, edited({{1, "propositions: [a, b, a]"}}), 1), Contains("duplicate proposition 'a'"));
    }
    SECTION("transition keys") {
        CHECK_THAT(fileError(dir, edited({{8, "  - {from: q0, guard: \"a\"}"}}), 8),
                   Contains("transitions[0].to: missing required key"));
        CHECK_THAT(fileError(dir, edited({{8, "  - {from: q0, guard: \"a\", to: q1, weight: 2}"}}), 8),
                   Contains("transitions[0].weight: unknown key (expected one of: from, guard, to)"));
    }
    SECTION("bad guard") {
        CHECK(fileError(dir, edited({{9, "  - {from: q0, guard: \"!a & c\", to: q2}"}}), 9)
                  .find("guard: column 6: unknown proposition 'c'") != std::string::npos);
        CHECK_THAT(fileError(dir, edited({{9, "  - {from: q0,\n     guard: \"(a\", to: q2}"}}), 10),
                   Contains("guard: column 1: unbalanced parenthesis"));
        CHECK_THAT(fileError(dir, edited({{9, "  - {from: q0, guard: !a, to: q2}"}}), 9),
                   Contains("unexpected YAML tag '!a'"));
        CHECK_THAT(fileError(dir, edited({{9, "  - {from: q0, guard: !a | b, to: q2}"}}), 9),
                   Contains("YAML syntax error") && Contains("quote guards"));
    }
    SECTION("overlapping guards") {
        const std::string message = fileError(dir, edited({{9, "  - {from: q0, guard: \"!a | b\", to: q2}"}}), 9);
        CHECK_THAT(message,
                   Contains("state 'q0'") && Contains("on label {a, b}") && Contains("line 8") && Contains("line 9"));
    }
    SECTION("missing guard coverage") {
        CHECK_THAT(fileError(dir, edited({{9, "  - {from: q0, guard: \"!a & !b\", to: q2}"}}), 8),
                   Contains("state 'q0': no transition holds on label {b}"));
    }
    SECTION("classes must partition the states") {
        CHECK_THAT(fileError(dir, edited({{14, "  mid: [q2, q1]"}}), 14),
                   Contains("state 'q1' is in class 'best' and in class 'mid'"));
        CHECK_THAT(fileError(dir, edited({{5, "  - q2\n  - q3"}}), 6), Contains("state 'q3' is in no class"));
        CHECK_THAT(fileError(dir, edited({{15, "  worst: []"}}), 15), Contains("class 'worst' has no states"));
    }
    SECTION("preference cycle") {
        CHECK_THAT(fileError(dir, edited({}, {"  - [worst, best]"}), 19),
                   Contains("preference cycle: best -> mid -> worst -> best") && Contains("lines 17, 18, 19"));
        CHECK_THAT(fileError(dir, edited({{18, "  - [mid, mid]"}}), 18), Contains("preference cycle: mid -> mid"));
    }
    SECTION("at most 20 propositions") {
        std::string props = "propositions: [a, b";
        for (int i = 2; i < 21; ++i) props += ", p" + std::to_string(i);
        CHECK_THAT(fileError(dir, edited({{1, props + "]"}}), 1),
                   Contains("21 propositions; at most 20 are supported"));
    }
}

TEST_CASE("a PDFA with 20 propositions is enumerated completely", "[pdfa]") {
    std::string props = "propositions: [a, b";
    for (int i = 2; i < 20; ++i) props += ", p" + std::to_string(i);
    const Pdfa pdfa = poplar::planner::parsePdfa(edited({{1, props + "]"}}), "<twenty>");
    REQUIRE(pdfa.propositions().size() == 20);
    for (std::uint32_t symbol = 0; symbol < (1u << 20); symbol += 4099) {
        CHECK(pdfa.next(0, symbol) == ((symbol & 1u) ? 1u : 2u));
        CHECK(pdfa.next(1, symbol) == 1u);
    }
}

TEST_CASE("code-built PDFA errors without lines name the transitions", "[pdfa]") {
    PdfaSpec spec = classGraphSpec(2, {{0, 1}});
    spec.transitions.push_back({0, Guard::parse("false | true", {}), 1, 0});
    CHECK_THAT(errorOf([&] { Pdfa{spec}; }),
               Contains("transitions: state 's0': on label {} two transitions hold: transition #1") &&
                   Contains("transition #3"));
}

TEST_CASE("corrupted PDFA text fails only with InputError", "[pdfa]") {
    std::ifstream in(kSourceDir + "/scenarios/garden.pdfa.yaml");
    const std::string garden((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(garden.size() > 100);
    const std::string alphabet = "{}[]:,-&|!()\"' \n#qpx01";
    poplar::base::CounterRng rng(5, 9);
    int rejected = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::string text = garden;
        for (std::uint64_t edits = 1 + rng.below(3); edits > 0; --edits) {
            const std::size_t at = rng.below(text.size());
            const char c = alphabet[rng.below(alphabet.size())];
            switch (rng.below(3)) {
                case 0:
                    text.erase(at, 1);
                    break;
                case 1:
                    text.insert(at, 1, c);
                    break;
                default:
                    text[at] = c;
            }
        }
        try {
            poplar::planner::parsePdfa(text, "<fuzz>");
        } catch (const InputError& e) {
            CHECK(std::string(e.what()).rfind("<fuzz>", 0) == 0);
            ++rejected;
        }
    }
    CHECK(rejected > 100);
}

TEST_CASE("an alphabet: guards are checked on its labels only; other labels keep the state", "[pdfa]") {
    // On {a, b} both "a" and "b" hold: an error over all labels, fine over the singletons {}, {a}, {b}.
    auto spec = [](std::vector<std::uint32_t> alphabet) {
        PdfaSpec s;
        s.source = "ab.pdfa.yaml";
        s.propositions = {"a", "b"};
        s.states = {"s0", "s1"};
        const std::vector<std::string> props = s.propositions;
        s.transitions = {{0, Guard::parse("a", props), 1, 3},
                         {0, Guard::parse("b | !a & !b", props), 0, 4},
                         {1, Guard::parse("true", props), 1, 5}};
        s.classNames = {"seen", "not"};
        s.classStates = {{1}, {0}};
        s.better = {{0, 1}};
        s.alphabet = std::move(alphabet);
        s.alphabetLine = 2;
        return s;
    };
    CHECK_THROWS_WITH(Pdfa(spec({})), Contains("on label {a, b} two transitions hold"));
    const Pdfa pdfa(spec({0, 1, 2}));
    CHECK(pdfa.next(0, 1) == 1);
    CHECK(pdfa.next(0, 2) == 0);
    CHECK(pdfa.next(0, 3) == 0);  // outside: stays
    CHECK(pdfa.inAlphabet(2));
    CHECK_FALSE(pdfa.inAlphabet(3));
    CHECK_THROWS_WITH(Pdfa(spec({0, 1, 1})), "ab.pdfa.yaml:2: alphabet: label {a} is listed twice");
    CHECK_THROWS_WITH(Pdfa(spec({0, 4})), "ab.pdfa.yaml:2: alphabet: label out of range");
}
