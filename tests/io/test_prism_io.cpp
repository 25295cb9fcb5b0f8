// PRISM explicit import/export, Storm DRN export and atomic file writing.

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/io/drn_io.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/prism_io.h"
#include "poplar/io/prism_names.h"
#include "poplar/product/orders.h"
#include "poplar/product/product.h"

namespace fs = std::filesystem;
using namespace poplar::planner;
using poplar::base::CounterRng;
using poplar::base::InputError;
using poplar::base::ModelError;

namespace {

const fs::path kData = fs::path(POPLAR_SOURCE_DIR) / "tests" / "data" / "prism";

/// A fresh empty folder, removed with its content at the end of the test.
class TempDir {
  public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "poplar-prism-XXXXXX").string();
        REQUIRE(::mkdtemp(pattern.data()) != nullptr);
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }
    /// Names of the entries of the folder, sorted.
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }

  private:
    fs::path path_;
};

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Sorted (successor, probability) entries of row r.
std::vector<std::pair<StateId, double>> entriesOf(const SparseModel& m, RowId r) {
    std::vector<std::pair<StateId, double>> out;
    for (std::size_t k = 0; k < m.successors(r).size(); ++k)
        out.emplace_back(m.successors(r)[k], m.probabilities(r)[k]);
    std::sort(out.begin(), out.end());
    return out;
}

using Entries = std::vector<std::pair<StateId, double>>;

/// Pmax(F target) from every state: value iteration from 0 (converges to the least fixed point), on the model
/// directly; target = states whose label has a bit of `mask`. Independent of the planner's solvers.
std::vector<double> maxReach(const LabeledMdp& mdp, Label mask) {
    const SparseModel& m = mdp.model();
    std::vector<double> v(m.numStates(), 0.0);
    for (StateId s = 0; s < m.numStates(); ++s)
        if (mdp.label(s) & mask) v[s] = 1.0;
    for (int iter = 0; iter < 100000; ++iter) {
        double change = 0;
        for (StateId s = 0; s < m.numStates(); ++s) {
            if (mdp.label(s) & mask) continue;
            double best = 0;
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                double x = 0;
                for (std::size_t k = 0; k < m.successors(r).size(); ++k)
                    x += m.probabilities(r)[k] * v[m.successors(r)[k]];
                best = std::max(best, x);
            }
            change = std::max(change, best - v[s]);
            v[s] = best;
        }
        if (change < 1e-15) break;
    }
    return v;
}

Label bitOf(const LabeledMdp& mdp, const std::string& proposition) {
    const auto& p = mdp.propositions();
    const auto it = std::find(p.begin(), p.end(), proposition);
    REQUIRE(it != p.end());
    return Label{1} << (it - p.begin());
}

/// A random terminating MDP with 3 propositions. No state has only probability-1 self-loops (those would be
/// turned into "end" choices on import), the initial state can stop, and the termination state is anywhere.
LabeledMdp randomMdp(CounterRng& rng) {
    const StateId n = StateId(4 + rng.below(8));
    const StateId terminal = StateId(rng.below(n));
    StateId initial = StateId(rng.below(n));
    if (initial == terminal) initial = (initial + 1) % n;
    const char* actions[] = {"a", "b", "c"};
    SparseModelBuilder b;
    std::vector<Label> labels(n, 0);
    for (StateId s = 0; s < n; ++s) {
        b.startState();
        if (s == terminal) continue;
        labels[s] = rng.below(8);
        const std::size_t rows = 1 + rng.below(3);
        for (std::size_t r = 0; r < rows; ++r) {
            b.startRow(b.actionId(actions[r]));
            const std::size_t k = 1 + rng.below(3);
            std::vector<std::pair<StateId, double>> to;
            double sum = 0;
            for (std::size_t j = 0; j < k; ++j) {
                to.emplace_back(StateId(rng.below(n)), 0.05 + rng.uniform());
                sum += to.back().second;
            }
            if (std::all_of(to.begin(), to.end(), [&](const auto& e) { return e.first == s; })) to[0].first = terminal;
            for (auto [t, w] : to) b.addEntry(t, w / sum);
        }
        if (s == initial || rng.below(2) == 0) {
            b.startRow(b.actionId("stop"));
            b.addEntry(terminal, 1.0);
        }
    }
    return LabeledMdp(std::move(b).build(initial), {"p0", "p1", "p2"}, labels, terminal);
}

PrismText textOf(std::string_view tra, std::string_view lab) {
    PrismText t;
    t.tra = tra;
    t.lab = lab;
    t.traName = "bad.tra";
    t.labName = "bad.lab";
    t.staName = "bad.sta";
    return t;
}

/// The message of the InputError parsing throws ("" when none is thrown).
std::string parseError(const PrismText& text) {
    try {
        parsePrism(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A valid pair of files that the error cases below break one line at a time.
const std::string kTra = "3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n";
const std::string kLab = "0=\"init\" 1=\"deadlock\" 2=\"p\"\n0: 0\n2: 1 2\n";

}  // namespace

TEST_CASE("PRISM import of hand-written files gives the expected states, labels and rows", "[prism]") {
    const LabeledMdp mdp =
        importPrism((kData / "small.tra").string(), (kData / "small.lab").string(), (kData / "small.sta").string());
    const SparseModel& m = mdp.model();
    // 6 states in the file plus s_bot.
    REQUIRE(mdp.numStates() == 7);
    CHECK(mdp.terminal() == 6);
    CHECK(mdp.initial() == 0);
    // Labels in label-index order (2=goal, 3=red, 4=blue), whatever the declaration order; init/deadlock dropped.
    CHECK(mdp.propositions() == std::vector<std::string>{"goal", "red", "blue"});
    CHECK(mdp.labels() == std::vector<Label>{0b010, 0, 0b001, 0b101, 0, 0b010, 0});

    auto row = [&](StateId s, std::uint32_t c) { return m.rowBegin(s) + c; };
    REQUIRE(m.numChoices(0) == 2);
    CHECK(m.actionName(row(0, 0)) == "go");
    CHECK(entriesOf(m, row(0, 0)) == Entries{{1, 0.5}, {2, 0.5}});
    CHECK(m.actionName(row(0, 1)) == "jump");
    CHECK(entriesOf(m, row(0, 1)) == Entries{{3, 1.0}});
    REQUIRE(m.numChoices(1) == 2);
    CHECK(entriesOf(m, row(1, 0)) == Entries{{3, 0.25}, {4, 0.75}});
    CHECK(m.actionName(row(1, 1)) == "back");
    // State 2 (one self-loop), 3 (two self-loops) and 5 (no choice) end the run: one choice "end" to s_bot.
    for (StateId s : {2u, 3u, 5u}) {
        REQUIRE(m.numChoices(s) == 1);
        CHECK(m.actionName(row(s, 0)) == "end");
        CHECK(entriesOf(m, row(s, 0)) == Entries{{6, 1.0}});
    }
    // State 4's choice has no action name in the file.
    REQUIRE(m.numChoices(4) == 1);
    CHECK(m.actionName(row(4, 0)).empty());
    CHECK(entriesOf(m, row(4, 0)) == Entries{{1, 0.6}, {5, 0.4}});
    CHECK(m.numChoices(6) == 0);
    CHECK(m.numTransitions() == 2 + 1 + 2 + 1 + 1 + 1 + 2 + 1);
    // Names from the .sta file.
    CHECK(mdp.stateName(0) == "(0,false)");
    CHECK(mdp.stateName(5) == "(-1,false)");
    CHECK(mdp.stateName(6) == "s_bot");

    // Without a .sta file the names are the indices.
    const LabeledMdp bare = importPrism((kData / "small.tra").string(), (kData / "small.lab").string());
    CHECK(bare.stateNames().empty());
    CHECK(bare.stateName(3) == "3");
}

TEST_CASE("PRISM import reports every malformed input with file and line", "[prism]") {
    REQUIRE(parseError(textOf(kTra, kLab)).empty());  // the base case is valid

    struct Case {
        std::string tra, lab, expected;
    };
    const std::vector<Case> cases = {
        // header
        {"", kLab, "bad.tra:1: empty file"},
        {"3 3\n", kLab, "bad.tra:1: malformed header"},
        {"3 4 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:1: the header declares 4 choices"},
        {"3 3 5\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:1: the header declares 5 transitions"},
        // indices
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n3 0 2 1\n", kLab, "bad.tra:5: source state 3 is out of range"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 7 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:3: target state 7 is out of range"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 2 2 1 b\n1 0 2 1\n", kLab,
         "bad.tra:4: choice 2 of state 0: choices must be contiguous"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 1 2 1\n", kLab,
         "bad.tra:5: choice 1 of state 1: choices must be contiguous and start at 0"},
        {"3 3 4\n1 0 2 1\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n", kLab, "bad.tra:3: state 0 comes after state 1"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 x 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:3: target state 'x' is not"},
        // probabilities
        {"3 3 4\n0 0 1 -0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:2: probability '-0.5' is not in"},
        {"3 3 4\n0 0 1 nan a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:2: probability 'nan' is NaN"},
        {"3 3 4\n0 0 1 0 a\n0 0 2 1 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:2: probability '0' is not in (0, 1]"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1.5 b\n1 0 2 1\n", kLab, "bad.tra:4: probability '1.5' is not in"},
        {"3 3 4\n0 0 1 half a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:2: probability 'half' is not a"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.4 a\n0 1 2 1 b\n1 0 2 1\n", kLab,
         "bad.tra:2: state 0, choice 0: probabilities sum to 0.9, not 1"},
        {"3 3 4\n0 0 2 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab,
         "bad.tra:3: state 0, choice 0: a second transition to state 2"},
        // malformed lines
        {"3 3 4\n0 0 1 0.5 a\n0 0 2\n0 1 2 1 b\n1 0 2 1\n", kLab, "bad.tra:3: malformed transition"},
        {"3 3 4\n0 0 1 0.5 a\n0 0 2 0.5 b\n0 1 2 1 b\n1 0 2 1\n", kLab,
         "bad.tra:3: state 0, choice 0: action 'b' differs from 'a' on line 2"},
        // labels
        {kTra, "0=\"init\" 1=\"p\"\n0: 0\n2: 5\n", "bad.lab:3: unknown label index 5"},
        {kTra, "0=\"init\" 1=\"p\"\n0: 0\n4: 1\n", "bad.lab:3: state 4 is out of range"},
        {kTra, "0=\"init\" 1=\"p\"\n0: 0\n0: 1\n", "bad.lab:3: state 0 is listed twice (first on line 2)"},
        {kTra, "0=\"init\" 1=\"p\"\n0: 0\n1: 0 1\n", "bad.lab:3: state 1 is a second initial state"},
        {kTra, "0=\"init\" 1=\"p\"\n1: 1\n", "bad.lab: no state carries the label \"init\""},
        {kTra, "0=\"p\"\n0: 0\n", "bad.lab:1: the label \"init\" is not declared"},
        {kTra, "0=\"init\" 1=p\n0: 0\n", "bad.lab:1: malformed label declaration at column 10"},
        {kTra, "0=\"init\" 0=\"p\"\n0: 0\n", "bad.lab:1: label index 0 is declared twice"},
        {kTra, "0=\"init\" 1=\"p\"\n0 0\n", "bad.lab:2: malformed line"},
        {kTra, "", "bad.lab:1: empty file"},
    };
    for (const Case& c : cases) {
        INFO("tra:\n" << c.tra << "lab:\n" << c.lab);
        CHECK_THAT(parseError(textOf(c.tra, c.lab)), Catch::Contains(c.expected));
    }

    // More than 64 propositions.
    std::string many = "0=\"init\"";
    for (int i = 1; i <= 65; ++i) many += " " + std::to_string(i) + "=\"p" + std::to_string(i) + "\"";
    CHECK_THAT(parseError(textOf(kTra, many + "\n0: 0\n")), Catch::Contains("bad.lab:1: 65 labels"));

    // .sta problems.
    auto withSta = [&](std::string_view sta) {
        PrismText t = textOf(kTra, kLab);
        t.sta = sta;
        return parseError(t);
    };
    CHECK(withSta("(x)\n0:(0)\n1:(1)\n2:(2)\n").empty());
    CHECK_THAT(withSta("x\n0:(0)\n1:(1)\n2:(2)\n"), Catch::Contains("bad.sta:1: malformed header"));
    CHECK_THAT(withSta("(x)\n0:(0)\n1:(1,2)\n2:(2)\n"), Catch::Contains("bad.sta:3: state 1 has 2 values"));
    CHECK_THAT(withSta("(x)\n0:(0)\n1:(one)\n2:(2)\n"), Catch::Contains("bad.sta:3: value 'one' is neither"));
    CHECK_THAT(withSta("(x)\n0:(0)\n2:(2)\n"), Catch::Contains("bad.sta: state 1 has no line"));
    CHECK_THAT(withSta("(x)\n0:(0)\n1 (1)\n2:(2)\n"), Catch::Contains("bad.sta:3: malformed line"));

    // A model whose termination state cannot be reached is a ModelError naming the file.
    try {
        parsePrism(textOf("2 2 2\n0 0 1 1\n1 0 0 1\n", "0=\"init\"\n0: 0\n"));
        FAIL("no error");
    } catch (const ModelError& e) {
        CHECK_THAT(e.what(), Catch::Contains("bad.tra: the termination state") && Catch::Contains("not reachable"));
    }

    // Unreadable files are named.
    CHECK_THROWS_WITH(importPrism("/nonexistent/x.tra", "/nonexistent/x.lab"),
                      Catch::Contains("/nonexistent/x.tra") && Catch::Contains("cannot open"));
}

TEST_CASE("PRISM import skips comment lines, as PRISM 4.9 and later write them", "[prism][comments]") {
    // The same model with comments: PRISM's heading comments, free text, indented comments, comments in the body.
    const std::string tra =
        "# Transitions (MDP)\n# written by hand\n3 3 4\n0 0 1 0.5 a\n  # between lines\n"
        "0 0 2 0.5 a\n0 1 2 1 b\n#1 0 0 1\n1 0 2 1\n";
    const std::string lab = "# Labels\n0=\"init\" 1=\"deadlock\" 2=\"p\"\n# 1: 2\n0: 0\n2: 1 2\n";
    const std::string sta = "# States\n(x)\n0:(0)\n# 1:(7)\n1:(1)\n2:(2)\n";
    PrismText commented = textOf(tra, lab);
    commented.sta = sta;
    PrismText plain = textOf(kTra, kLab);
    const std::string plainSta = "(x)\n0:(0)\n1:(1)\n2:(2)\n";
    plain.sta = plainSta;
    const LabeledMdp a = parsePrism(commented);
    const LabeledMdp b = parsePrism(plain);
    CHECK(a.numStates() == b.numStates());
    CHECK(a.initial() == b.initial());
    CHECK(a.propositions() == b.propositions());
    CHECK(a.labels() == b.labels());
    CHECK(a.stateNames() == b.stateNames());
    REQUIRE(a.model().numRows() == b.model().numRows());
    for (RowId r = 0; r < a.model().numRows(); ++r) {
        CHECK(a.model().actionName(r) == b.model().actionName(r));
        CHECK(entriesOf(a.model(), r) == entriesOf(b.model(), r));
    }

    // Errors give the line in the file, comments counted.
    CHECK_THAT(parseError(textOf("# Transitions (MDP)\n3 3 5\n0 0 1 0.5 a\n0 0 2 0.5 a\n0 1 2 1 b\n1 0 2 1\n", kLab)),
               Catch::Contains("bad.tra:2: the header declares 5 transitions"));
    CHECK_THAT(parseError(textOf(kTra, "# Labels\n0=\"init\" 1=\"p\"\n#\n0: 0\n2: 5\n")),
               Catch::Contains("bad.lab:5: unknown label index 5"));
    CHECK_THAT(parseError(textOf("# Transitions (MDP)\n", kLab)), Catch::Contains("bad.tra:1: empty file"));

    // A heading comment of another kind of PRISM file, or of another model type, says so.
    CHECK_THAT(parseError(textOf("# Labels\n" + kTra, kLab)),
               Catch::Contains("bad.tra:1: the comment '# Labels' marks PRISM's labels file, not a transitions file"));
    CHECK_THAT(parseError(textOf("# Transitions (DTMC)\n3 4\n", kLab)),
               Catch::Contains("bad.tra:1: the comment '# Transitions (DTMC)' marks another model type than MDP"));
    CHECK_THAT(parseError(textOf(kTra, "# note\n# Transitions (MDP)\n" + kLab)),
               Catch::Contains("bad.lab:2: the comment '# Transitions (MDP)' marks PRISM's transitions file, not a "
                               "labels file"));
    PrismText swapped = textOf(kTra, kLab);
    swapped.sta = "# Reward structure \"r\"\n(x)\n0:(0)\n1:(1)\n2:(2)\n";
    CHECK_THAT(parseError(swapped), Catch::Contains("bad.sta:1: the comment '# Reward structure \"r\"' marks "
                                                    "PRISM's reward structure file, not a states file"));
    // Other text after '#' is a free comment.
    CHECK(parseError(textOf("# Transitions\n# Statesman\n" + kTra, kLab)).empty());
}

TEST_CASE("PRISM import reads the files PRISM 4.10 wrote for coin2 (K = 2)", "[prism][comments]") {
    // tests/data/prism-coin2/README.md: written by PRISM 4.10.2-dev from its example consensus/coin2.nm.
    const fs::path dir = fs::path(POPLAR_SOURCE_DIR) / "tests" / "data" / "prism-coin2";
    const LabeledMdp mdp =
        importPrism((dir / "coin2_K2.tra").string(), (dir / "coin2_K2.lab").string(), (dir / "coin2_K2.sta").string());
    const SparseModel& m = mdp.model();
    // 272 states and s_bot; the initial state is the one labelled init (counter 6, all zeros), not state 0.
    REQUIRE(mdp.numStates() == 273);
    CHECK(mdp.terminal() == 272);
    CHECK(mdp.initial() == 120);
    CHECK(mdp.stateName(120) == "(6,0,0,0,0)");
    CHECK(mdp.propositions() ==
          std::vector<std::string>{"finished", "all_coins_equal_0", "all_coins_equal_1", "agree"});
    // 400 choices, 492 transitions, as in the header. The 8 lines with the action "done" are the self-loops of the
    // 8 finished states (3, 20, 21, 23, 261, 266, 267, 271), which now end the run; every other choice is unnamed.
    CHECK(m.numRows() == 400);
    CHECK(m.numTransitions() == 492);
    std::vector<StateId> ending;
    for (StateId s = 0; s < 272; ++s)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            if (m.actionName(r) == "end") {
                ending.push_back(s);
                CHECK(entriesOf(m, r) == Entries{{272, 1.0}});
            } else {
                CHECK(m.actionName(r).empty());
            }
        }
    CHECK(ending == std::vector<StateId>{3, 20, 21, 23, 261, 266, 267, 271});
    // Line 3 of the .lab file: "0: 3 5", state 0 has all_coins_equal_0 and agree.
    CHECK(mdp.label(0) == (bitOf(mdp, "all_coins_equal_0") | bitOf(mdp, "agree")));
    for (StateId s : ending) CHECK((mdp.label(s) & bitOf(mdp, "finished")) != 0);
}

TEST_CASE("PRISM export then import keeps transitions, labels and optimal reachability", "[prism]") {
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
        CounterRng rng(seed, 7);
        const LabeledMdp mdp = randomMdp(rng);
        TempDir dir;
        exportPrism(mdp, dir.path(), "m");
        CHECK(dir.entries() == std::vector<std::string>{"m.lab", "m.sta", "m.tra"});
        const LabeledMdp back = importPrism((dir.path() / "m.tra").string(), (dir.path() / "m.lab").string(),
                                            (dir.path() / "m.sta").string());
        INFO("seed " << seed << ", " << mdp.numStates() << " states, terminal " << mdp.terminal());

        // One more state: the old s_bot was written with a self-loop, so it now ends the run into a new s_bot.
        const StateId n = mdp.numStates();
        REQUIRE(back.numStates() == n + 1);
        CHECK(back.terminal() == n);
        CHECK(back.initial() == mdp.initial());
        CHECK(back.propositions() == std::vector<std::string>{"p0", "p1", "p2", "terminal"});
        const SparseModel& a = mdp.model();
        const SparseModel& b = back.model();
        for (StateId s = 0; s < n; ++s) {
            CHECK(back.stateName(s) == "(" + std::to_string(s) + ")");
            if (s == mdp.terminal()) {
                CHECK(back.label(s) == Label{0b1000});
                REQUIRE(b.numChoices(s) == 1);
                CHECK(b.actionName(b.rowBegin(s)) == "end");
                CHECK(entriesOf(b, b.rowBegin(s)) == Entries{{n, 1.0}});
                continue;
            }
            CHECK(back.label(s) == mdp.label(s));
            REQUIRE(b.numChoices(s) == a.numChoices(s));
            for (std::uint32_t c = 0; c < a.numChoices(s); ++c) {
                CHECK(b.actionName(b.rowBegin(s) + c) == a.actionName(a.rowBegin(s) + c));
                CHECK(entriesOf(b, b.rowBegin(s) + c) == entriesOf(a, a.rowBegin(s) + c));  // exact doubles
            }
        }
        for (const std::string p : {"p0", "p1", "p2"}) {
            const double before = maxReach(mdp, bitOf(mdp, p))[mdp.initial()];
            const double after = maxReach(back, bitOf(back, p))[back.initial()];
            CHECK(after == Approx(before).margin(1e-12));
        }
    }
}

TEST_CASE("PRISM export of the hand-written model has the documented text", "[prism]") {
    const LabeledMdp mdp = importPrism((kData / "small.tra").string(), (kData / "small.lab").string());
    TempDir dir;
    exportPrism(mdp, dir.path(), "small");
    // 7 states; choices 2+2+1+1+1+1 plus the self-loop of s_bot; transitions 11 + 1.
    const std::string tra = readAll(dir.path() / "small.tra");
    CHECK(tra.substr(0, tra.find('\n')) == "7 9 12");
    CHECK_THAT(tra, Catch::Contains("\n0 0 1 0.5 go\n0 0 2 0.5 go\n0 1 3 1 jump\n"));
    CHECK_THAT(tra, Catch::Contains("\n4 0 1 0.6\n4 0 5 0.4\n"));  // no action name: no fifth column
    CHECK_THAT(tra, Catch::EndsWith("\n5 0 6 1 end\n6 0 6 1 end\n"));
    CHECK(readAll(dir.path() / "small.lab") ==
          "0=\"init\" 1=\"goal\" 2=\"red\" 3=\"blue\" 4=\"terminal\"\n0: 0 2\n2: 1\n3: 1 3\n5: 2\n6: 4\n");
    CHECK(readAll(dir.path() / "small.sta") == "(s)\n0:(0)\n1:(1)\n2:(2)\n3:(3)\n4:(4)\n5:(5)\n6:(6)\n");
}

TEST_CASE("PRISM export rejects names the formats cannot carry", "[prism]") {
    TempDir dir;
    auto withProposition = [](const std::string& name) {
        SparseModelBuilder m;
        m.startState();
        m.startRow(m.actionId("a"));
        m.addEntry(1, 1.0);
        m.startState();
        return LabeledMdp(std::move(m).build(0), {name}, {0, 0}, 1);
    };
    CHECK_THROWS_WITH(exportPrism(withProposition("init"), dir.path(), "x"), Catch::Contains("'init' clashes"));
    CHECK_THROWS_WITH(exportPrism(withProposition("two words"), dir.path(), "x"),
                      Catch::Contains("'two words' is not an identifier"));
    CHECK(dir.entries().empty());  // nothing written
}

namespace {

/// A DRN file read back by the rules of Storm's DirectEncodingParser (header sections, consecutive state ids,
/// "//" comment lines, "\taction name", "\t\ttarget : value" with ascending targets).
struct DrnFile {
    std::size_t numStates = 0, numChoices = 0;
    std::vector<std::vector<std::string>> labels;
    std::vector<std::string> comment;  // the comment line after each state line
    std::vector<std::vector<std::pair<std::string, Entries>>> actions;
};

DrnFile readDrn(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    DrnFile d;
    std::map<std::string, std::string> header;  // section -> its next line
    while (std::getline(in, line) && line != "@model") {
        if (line.rfind("//", 0) == 0) continue;
        if (line.rfind("@type: ", 0) == 0) {
            header["@type"] = line.substr(7);
            continue;
        }
        REQUIRE((line == "@parameters" || line == "@reward_models" || line == "@nr_states" || line == "@nr_choices"));
        std::string next;
        REQUIRE(std::getline(in, next));
        header[line] = next;
    }
    REQUIRE(line == "@model");
    CHECK(header["@type"] == "MDP");
    CHECK(header["@parameters"].empty());
    CHECK(header["@reward_models"].empty());
    d.numStates = std::stoul(header["@nr_states"]);
    d.numChoices = std::stoul(header["@nr_choices"]);
    const std::regex stateLine(R"(state (\d+)((?: [A-Za-z_][A-Za-z0-9_]*)*))");
    const std::regex transition(R"(\t\t(\d+) : (\S+))");
    std::size_t choices = 0;
    bool afterState = false;
    while (std::getline(in, line)) {
        std::smatch m;
        if (line.rfind("//", 0) == 0) {
            REQUIRE(afterState);
            d.comment.back() = line.substr(2);
        } else if (std::regex_match(line, m, stateLine)) {
            REQUIRE(std::stoul(m[1]) == d.labels.size());
            std::istringstream labels(m[2].str());
            d.labels.emplace_back(std::istream_iterator<std::string>(labels), std::istream_iterator<std::string>());
            d.comment.emplace_back();
            d.actions.emplace_back();
        } else if (line.rfind("\taction ", 0) == 0) {
            REQUIRE(!d.actions.empty());
            REQUIRE(line.find(' ', 8) == std::string::npos);
            d.actions.back().emplace_back(line.substr(8), Entries{});
            ++choices;
        } else {
            REQUIRE(std::regex_match(line, m, transition));
            REQUIRE((!d.actions.empty() && !d.actions.back().empty()));
            Entries& e = d.actions.back().back().second;
            const StateId t = StateId(std::stoul(m[1]));
            REQUIRE(t < d.numStates);
            if (!e.empty()) REQUIRE(e.back().first < t);  // ascending targets
            e.emplace_back(t, std::stod(m[2]));
        }
        afterState = std::regex_match(line, m, stateLine);
    }
    CHECK(d.labels.size() == d.numStates);
    CHECK(choices == d.numChoices);
    for (const auto& a : d.actions) CHECK(!a.empty());  // no deadlocks
    return d;
}

}  // namespace

TEST_CASE("DRN export writes Storm's format with the model's transitions and labels", "[prism][drn]") {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        CounterRng rng(seed, 11);
        const LabeledMdp mdp = randomMdp(rng);
        TempDir dir;
        exportDrn(mdp, dir.path() / "m.drn");
        CHECK(dir.entries() == std::vector<std::string>{"m.drn"});
        const DrnFile d = readDrn(readAll(dir.path() / "m.drn"));
        const SparseModel& m = mdp.model();
        REQUIRE(d.numStates == m.numStates());
        CHECK(d.numChoices == m.numRows() + 1);  // + the self-loop of s_bot
        for (StateId s = 0; s < m.numStates(); ++s) {
            std::vector<std::string> expected;
            if (s == mdp.initial()) expected.push_back("init");
            for (int i = 0; i < 3; ++i)
                if ((mdp.label(s) >> i) & 1u) expected.push_back("p" + std::to_string(i));
            if (s == mdp.terminal()) expected.push_back("terminal");
            CHECK(d.labels[s] == expected);
            CHECK(d.comment[s] == std::to_string(s));
            if (s == mdp.terminal()) {
                CHECK(d.actions[s] == std::vector<std::pair<std::string, Entries>>{{"end", {{s, 1.0}}}});
                continue;
            }
            REQUIRE(d.actions[s].size() == m.numChoices(s));
            for (std::uint32_t c = 0; c < m.numChoices(s); ++c) {
                CHECK(d.actions[s][c].first == m.actionName(m.rowBegin(s) + c));
                CHECK(d.actions[s][c].second == entriesOf(m, m.rowBegin(s) + c));
            }
        }
    }
}

namespace {

// Two propositions; "a" first is the best outcome, "b" first the second best, neither the worst.
const char* kPdfaYaml = R"(propositions: [a, b]
states: [q0, qa, qb]
initial: q0
transitions:
  - {from: q0, guard: "a", to: qa}
  - {from: q0, guard: "!a & b", to: qb}
  - {from: q0, guard: "!a & !b", to: q0}
  - {from: qa, guard: "true", to: qa}
  - {from: qb, guard: "true", to: qb}
classes: {A: [qa], B: [qb], N: [q0]}
better:
  - [A, B]
  - [B, N]
  - [A, N]
)";

/// s0 --left--> s1 {a} (0.7) | s2 {b} (0.3); s0 --stop--> s_bot; s1, s2 --stop--> s_bot.
LabeledMdp productTestMdp() {
    SparseModelBuilder b;
    b.startState();
    b.startRow(b.actionId("left"));
    b.addEntry(1, 0.7);
    b.addEntry(2, 0.3);
    b.startRow(b.actionId("stop"));
    b.addEntry(3, 1.0);
    for (int s = 1; s <= 2; ++s) {
        b.startState();
        b.startRow(b.actionId("stop"));
        b.addEntry(3, 1.0);
    }
    b.startState();
    return LabeledMdp(std::move(b).build(0), {"a", "b"}, {0, 0b01, 0b10, 0}, 3);
}

}  // namespace

TEST_CASE("PRISM and DRN export of a product label the objectives and classes", "[prism][drn]") {
    const LabeledMdp mdp = productTestMdp();
    const Pdfa pdfa = parsePdfa(kPdfaYaml, "<pdfa>");
    const Product product = buildProduct(mdp, pdfa);
    const Objectives objectives = makeObjectives(pdfa);
    REQUIRE(product.model.numStates() == 6);  // (0,q0) (1,qa) (2,qb) (3,q0) (3,qa) (3,qb)

    TempDir dir;
    exportPrism(product, objectives, pdfa, mdp, dir.path(), "prod");
    exportDrn(product, objectives, pdfa, mdp, dir.path() / "prod.drn");
    CHECK(dir.entries() == std::vector<std::string>{"prod.drn", "prod.lab", "prod.sta", "prod.tra"});

    // Re-import: the goal self-loops end the run, the labels become propositions. Hand-solved optima:
    // Pmax(F z_A) = 0.7 (go left, s1 gives a), Pmax(F z_B) = 1 (A and B both count), Pmax(F class_B) = 0.3.
    const LabeledMdp back = importPrism((dir.path() / "prod.tra").string(), (dir.path() / "prod.lab").string(),
                                        (dir.path() / "prod.sta").string());
    CHECK(back.propositions() == std::vector<std::string>{"z_A", "z_B", "z_N", "class_A", "class_B", "class_N"});
    CHECK(maxReach(back, bitOf(back, "z_A"))[back.initial()] == Approx(0.7).margin(1e-12));
    CHECK(maxReach(back, bitOf(back, "z_B"))[back.initial()] == Approx(1.0).margin(1e-12));
    CHECK(maxReach(back, bitOf(back, "z_N"))[back.initial()] == Approx(1.0).margin(1e-12));
    CHECK(maxReach(back, bitOf(back, "class_B"))[back.initial()] == Approx(0.3).margin(1e-12));
    CHECK(maxReach(back, bitOf(back, "class_N"))[back.initial()] == Approx(1.0).margin(1e-12));

    // Labels by (s, q): z_B on (s_bot, qa) and (s_bot, qb); class_N only on (s_bot, q0).
    const auto qIndex = [&](const std::string& q) {
        return std::uint32_t(std::find(pdfa.states().begin(), pdfa.states().end(), q) - pdfa.states().begin());
    };
    for (StateId x = 0; x < product.model.numStates(); ++x) {
        const bool goal = product.mdpState[x] == 3;
        const std::uint32_t q = product.pdfaState[x];
        INFO("x = " << x);
        CHECK(back.stateName(x) == "(" + std::to_string(product.mdpState[x]) + "," + std::to_string(q) + ")");
        CHECK(bool(back.label(x) & bitOf(back, "z_B")) == (goal && (q == qIndex("qa") || q == qIndex("qb"))));
        CHECK(bool(back.label(x) & bitOf(back, "class_N")) == (goal && q == qIndex("q0")));
    }

    const DrnFile d = readDrn(readAll(dir.path() / "prod.drn"));
    REQUIRE(d.numStates == 6);
    const StateId x0 = product.model.initial();
    CHECK(d.labels[x0] == std::vector<std::string>{"init"});
    CHECK(d.comment[x0] == "(0, q0)");
    for (StateId x = 0; x < 6; ++x) {
        if (product.mdpState[x] != 3 || product.pdfaState[x] != qIndex("qa")) continue;
        CHECK(d.labels[x] == std::vector<std::string>{"z_A", "z_B", "z_N", "class_A"});
        CHECK(d.comment[x] == "(3, qa)");
        CHECK(d.actions[x] == std::vector<std::pair<std::string, Entries>>{{"end", {{x, 1.0}}}});
    }
}

TEST_CASE("Atomic writes replace the target completely or not at all", "[prism][atomic]") {
    TempDir dir;
    const fs::path target = dir.path() / "out.txt";

    poplar::base::writeFileAtomically(target, "first\n");
    CHECK(readAll(target) == "first\n");
    poplar::base::writeFileAtomically(target, "second\n");
    CHECK(readAll(target) == "second\n");
    CHECK(dir.entries() == std::vector<std::string>{"out.txt"});  // no temporary file left

    // An AtomicFile that is never committed leaves the target as it was and removes its temporary file.
    fs::path temporary;
    {
        poplar::base::AtomicFile f(target);
        temporary = f.temporary();
        CHECK(temporary.parent_path() == dir.path());
        f.stream() << "partial";
        CHECK(fs::exists(temporary));
    }
    CHECK(!fs::exists(temporary));
    CHECK(readAll(target) == "second\n");
    CHECK(dir.entries() == std::vector<std::string>{"out.txt"});

    // A missing folder: InputError naming the path, nothing created.
    const fs::path missing = dir.path() / "no" / "such" / "dir" / "x.tra";
    CHECK_THROWS_AS(poplar::base::writeFileAtomically(missing, "x"), InputError);
    CHECK_THROWS_WITH(poplar::base::writeFileAtomically(missing, "x"), Catch::Contains(missing.string()));
    CHECK(!fs::exists(dir.path() / "no"));

    // A target that cannot be replaced (a non-empty folder): the rename fails, the folder survives intact and
    // the temporary file is removed.
    fs::create_directory(dir.path() / "busy");
    poplar::base::writeFileAtomically(dir.path() / "busy" / "keep", "kept");
    CHECK_THROWS_WITH(poplar::base::writeFileAtomically(dir.path() / "busy", "x"),
                      Catch::Contains((dir.path() / "busy").string()) && Catch::Contains("cannot replace"));
    CHECK(readAll(dir.path() / "busy" / "keep") == "kept");
    CHECK(dir.entries() == std::vector<std::string>{"busy", "out.txt"});

    // The exporters fail the same way and leave nothing behind.
    SparseModelBuilder b;
    b.startState();
    b.startRow(b.actionId("a"));
    b.addEntry(1, 1.0);
    b.startState();
    const LabeledMdp mdp(std::move(b).build(0), {}, {0, 0}, 1);
    CHECK_THROWS_WITH(exportPrism(mdp, dir.path() / "missing", "m"), Catch::Contains("missing"));
    CHECK_THROWS_AS(exportDrn(mdp, dir.path() / "missing" / "m.drn"), InputError);
    CHECK(dir.entries() == std::vector<std::string>{"busy", "out.txt"});

    // A temporary that keeps the extension (for writers that choose their format by it), replaced by hand.
    const fs::path video = dir.path() / "clip.mp4";
    const fs::path part = poplar::base::createTemporaryNextTo(video, true);
    CHECK(part.parent_path() == dir.path());
    CHECK(part.extension() == ".mp4");
    CHECK(part.filename().string().rfind(".clip.tmp.", 0) == 0);
    { std::ofstream(part) << "frames"; }
    poplar::base::replaceWithTemporary(part, video);
    CHECK(readAll(video) == "frames");
    CHECK((fs::status(video).permissions() & fs::perms::others_read) != fs::perms::none);  // 0644, not 0600
    CHECK(dir.entries() == std::vector<std::string>{"busy", "clip.mp4", "out.txt"});
    const fs::path stray = poplar::base::createTemporaryNextTo(dir.path() / "busy", true);
    CHECK_THROWS_WITH(poplar::base::replaceWithTemporary(stray, dir.path() / "busy"),
                      Catch::Contains("cannot replace"));
    CHECK(!fs::exists(stray));
}

namespace {

/// PRISM's keywords, typed in from PRISM 4.10.2-dev (prismmodelchecker/prism, commit 9486c77): the tokens of the
/// "Keywords" section of prism/src/parser/PrismParser.jj, in the order PrismParser.getListOfKeywords() prints them.
const char* const kPrismKeywords =
    "A bool clock const ctmc C double dtmc E endinit endinvariant endmodule endobservables endrewards "
    "endsystem false formula filter func F global G init invariant I int label maxmax maxmin max mdp "
    "minmax minmin min module X nondeterministic observable observables Pmaxmax Pmaxmin Pmax Pminmax "
    "Pminmin Pmin P pomdp popta probabilistic prob pta rate rewards Rmaxmax Rmaxmin Rmax Rminmax Rminmin "
    "Rmin R S stochastic system true U W";

/// PRISM's rule for action names (same version): PrismExplicitImporter.checkAction rejects a name unless
/// Prism.isValidIdentifier holds, i.e. it matches Prism.IDENTIFIER_PATTERN "[_a-zA-Z][_a-zA-Z0-9]*" and
/// PrismParser.isKeyword (membership in the keywords above) is false.
bool prismAccepts(const std::string& name) {
    static const std::regex identifier("[_a-zA-Z][_a-zA-Z0-9]*");
    static const std::set<std::string> keywords = [] {
        std::istringstream in(kPrismKeywords);
        return std::set<std::string>(std::istream_iterator<std::string>(in), std::istream_iterator<std::string>());
    }();
    REQUIRE(keywords.size() == 66);
    return std::regex_match(name, identifier) && keywords.count(name) == 0;
}

/// Action names that test the mapping: the garden's, every PRISM keyword, names that look like escapes, names
/// with bytes PRISM does not allow, Storm's no-label mark, and names PRISM itself writes.
std::vector<std::string> trickyActionNames() {
    std::istringstream words(
        "N S E W T stop end done s _ __ ___ _S ___S _____S _x _2d __2d _41 _go_2dleft go-left a.b 1a 0 \xc3\xa9 x_y "
        "x__y __NOLABEL__ _____NOLABEL____");
    std::vector<std::string> names(std::istream_iterator<std::string>(words), {});
    names.insert(names.end(), {"go left", "tab\tx", std::string("nul\0x", 5)});
    std::istringstream keywords(kPrismKeywords);
    for (std::string k; keywords >> k;) names.push_back(k);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

/// s0 has one choice per name (each to s_bot); state 1 is s_bot.
LabeledMdp mdpWithActions(const std::vector<std::string>& names) {
    SparseModelBuilder b;
    b.startState();
    for (const std::string& n : names) {
        b.startRow(b.actionId(n));
        b.addEntry(1, 1.0);
    }
    b.startState();
    return LabeledMdp(std::move(b).build(0), {"a", "b"}, {0, 0}, 1);
}

/// The action column (the fifth field) of every line of a .tra file that has one.
std::vector<std::string> traActions(const std::string& tra) {
    std::vector<std::string> out;
    std::istringstream in(tra);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::vector<std::string> f(std::istream_iterator<std::string>(fields), {});
        REQUIRE((f.size() == 4 || f.size() == 5));
        if (f.size() == 5) out.push_back(f[4]);
    }
    return out;
}

}  // namespace

TEST_CASE("Action names are written as PRISM identifiers, distinct, and read back unchanged", "[prism][names]") {
    // Hand-derived examples of the documented rule.
    const std::vector<std::pair<std::string, std::string>> examples = {
        {"N", "N"},
        {"S", "_S"},
        {"E", "_E"},
        {"W", "_W"},
        {"T", "T"},
        {"stop", "stop"},
        {"done", "done"},
        {"_x", "_x"},
        {"_", "_"},
        {"_S", "___S"},
        {"go-left", "_go_2dleft"},
        {"go left", "_go_20left"},
        {"1a", "_1a"},
        {"__NOLABEL__", "_____NOLABEL____"},
    };
    for (const auto& [name, written] : examples) {
        INFO(name);
        CHECK(prismActionName(name) == written);
        CHECK(actionFromPrism(written) == name);
    }

    // Every name: accepted by PRISM's rule, read back as itself, and no two names written alike.
    std::vector<std::string> names = trickyActionNames();
    CounterRng rng(3, 19);
    const std::string alphabet = std::string("_aSE0f2d x-.") + '\xff';
    for (int i = 0; i < 20000; ++i) {
        std::string n(1 + rng.below(7), ' ');
        for (char& c : n) c = alphabet[rng.below(alphabet.size())];
        names.push_back(n);
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::map<std::string, std::string> byWritten;
    for (const std::string& n : names) {
        const std::string w = prismActionName(n);
        INFO("'" << n << "' -> '" << w << "'");
        CHECK(prismAccepts(w));
        CHECK(actionFromPrism(w) == n);
        const auto [it, fresh] = byWritten.emplace(w, n);
        CHECK(fresh);  // a second name written the same would be a collision
    }

    // The other way: every name PRISM accepts comes back as it was written (coin2.nm's "done", and names that
    // happen to look like escapes such as "_41"), so a PRISM-written model is exported with its own names.
    for (int i = 0; i < 20000; ++i) {
        std::string w(1 + rng.below(7), ' ');
        for (char& c : w) c = "_aS0f2d"[rng.below(7)];
        if (!prismAccepts(w)) continue;
        INFO(w);
        CHECK(prismActionName(actionFromPrism(w)) == w);
    }
}

TEST_CASE("PRISM and DRN exports write only action names PRISM accepts, and import reads them back",
          "[prism][drn][names]") {
    const std::vector<std::string> names = trickyActionNames();
    const LabeledMdp mdp = mdpWithActions(names);
    const Pdfa pdfa = parsePdfa(kPdfaYaml, "<pdfa>");
    const Product product = buildProduct(mdp, pdfa);
    const Objectives objectives = makeObjectives(pdfa);
    TempDir dir;
    exportPrism(mdp, dir.path(), "mdp");
    exportPrism(product, objectives, pdfa, mdp, dir.path(), "product");
    exportDrn(mdp, dir.path() / "mdp.drn");
    exportDrn(product, objectives, pdfa, mdp, dir.path() / "product.drn");

    for (const std::string base : {"mdp", "product"}) {
        const std::vector<std::string> written = traActions(readAll(dir.path() / (base + ".tra")));
        CHECK(written.size() == names.size() + 1);  // + the "end" self-loop of the goal state(s)
        for (const std::string& w : written) {
            INFO(base << ".tra: " << w);
            CHECK(prismAccepts(w));
        }
        const DrnFile d = readDrn(readAll(dir.path() / (base + ".drn")));
        for (const auto& state : d.actions)
            for (const auto& [w, entries] : state) {
                INFO(base << ".drn: " << w);
                CHECK(prismAccepts(w));
            }
        // Import gives the original names, in order.
        const LabeledMdp back =
            importPrism((dir.path() / (base + ".tra")).string(), (dir.path() / (base + ".lab")).string());
        const SparseModel& m = back.model();
        REQUIRE(m.numChoices(back.initial()) == names.size());
        for (std::uint32_t c = 0; c < names.size(); ++c)
            CHECK(m.actionName(m.rowBegin(back.initial()) + c) == names[c]);
    }
}
