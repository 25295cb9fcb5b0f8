#include "poplar/io/prism_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/io/prism_names.h"

namespace poplar::planner {

namespace {

// ---------------------------------------------------------------------------------------------- text helpers

struct Line {
    int number;
    std::string_view text;
};

/// The lines of `text` (without '\n' and a trailing '\r'), numbered from 1.
std::vector<Line> splitLines(std::string_view text) {
    std::vector<Line> lines;
    int number = 0;
    while (!text.empty()) {
        const auto end = text.find('\n');
        std::string_view line = text.substr(0, end);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back({++number, line});
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

std::vector<std::string_view> splitCommas(std::string_view s) {
    std::vector<std::string_view> out;
    for (;;) {
        const auto comma = s.find(',');
        out.push_back(trim(s.substr(0, comma)));
        if (comma == std::string_view::npos) return out;
        s.remove_prefix(comma + 1);
    }
}

/// A non-negative decimal integer that is the whole token.
std::optional<std::uint64_t> parseIndex(std::string_view t) {
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
    return v;
}

std::optional<double> parseDouble(std::string_view t) {
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
    return v;
}

std::string inQuotes(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string numberText(double v) {
    std::ostringstream out;
    writeProbability(out, v);
    return out.str();
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& problem) {
    throw base::InputError(base::SourceLocation{file, line, ""}, problem);
}

/// The kinds of file that PRISM (4.9 and later) names in the comment heading each explicit file.
constexpr std::string_view kFileKinds[] = {
    "Transitions", "Labels", "States", "Observations", "Reward structure", "State rewards", "Transition rewards"};

std::string lowerCase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

/// A comment heading a file must not name another kind of PRISM file, nor, for transitions, another model type
/// than `type`; other comments are free text.
void checkHeadingComment(const std::string& file, const Line& line, std::string_view kind, std::string_view type) {
    const std::string_view comment = trim(line.text);
    const std::string_view text = trim(comment.substr(1));
    for (std::string_view named : kFileKinds) {
        if (text.substr(0, named.size()) != named) continue;
        const std::string_view rest = text.substr(named.size());
        if (!rest.empty() && rest.front() != ' ' && rest.front() != '(') continue;  // another word, e.g. "Statesman"
        if (named != kind)
            fail(file, line.number,
                 "the comment " + inQuotes(comment) + " marks PRISM's " + lowerCase(named) + " file, not a " +
                     lowerCase(kind) + " file");
        const std::string_view given = trim(rest);
        if (!type.empty() && !given.empty() && given != "(" + std::string(type) + ")")
            fail(file, line.number,
                 "the comment " + inQuotes(comment) + " marks another model type than " + std::string(type) +
                     ": only an " + std::string(type) + " can be read (have PRISM export an " + std::string(type) +
                     ")");
        return;
    }
}

/// The lines of a PRISM file that are not comments, numbered as in the file: PRISM skips every line whose first
/// non-blank character is '#', and since 4.9 heads each file with one ("# Transitions (MDP)", "# Labels",
/// "# States"). The comments before the first other line are checked by checkHeadingComment, so that a file of the
/// wrong kind is reported as such rather than as a malformed header.
std::vector<Line> contentLines(std::string_view text, const std::string& file, std::string_view kind,
                               std::string_view type = "") {
    std::vector<Line> out;
    for (const Line& line : splitLines(text)) {
        const std::string_view t = trim(line.text);
        if (t.empty() || t.front() != '#') {
            out.push_back(line);
        } else if (out.empty()) {
            checkHeadingComment(file, line, kind, type);
        }
    }
    return out;
}

bool isIdentifier(std::string_view s) {
    auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (s.empty() || !alpha(s.front())) return false;
    return std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || digit(c); });
}

// ---------------------------------------------------------------------------------------------- .tra

struct TraEntry {
    StateId target;
    double probability;
    int line;
};

struct TraRow {
    StateId state;
    std::uint32_t choice;
    std::string action;
    std::size_t begin, end;  // entries [begin, end)
    int line;                // line of the row's first entry
};

/// How many more states than transitions a .tra header may declare (see parseTra).
constexpr std::size_t kMaxStatesWithoutTransitions = std::size_t{1} << 20;

struct Transitions {
    StateId numStates = 0;
    std::vector<TraRow> rows;  // sorted by (state, choice)
    std::vector<TraEntry> entries;
};

/// Checks a finished row (sum, duplicate targets) and sorts its entries by target.
void closeRow(const std::string& file, const TraRow& row, std::vector<TraEntry>& entries) {
    const auto begin = entries.begin() + static_cast<std::ptrdiff_t>(row.begin);
    const auto end = entries.begin() + static_cast<std::ptrdiff_t>(row.end);
    double sum = 0;
    for (auto it = begin; it != end; ++it) sum += it->probability;
    const std::string where = "state " + std::to_string(row.state) + ", choice " + std::to_string(row.choice);
    if (std::abs(sum - 1.0) > 1e-9)
        fail(file, row.line, where + ": probabilities sum to " + numberText(sum) + ", not 1");
    std::stable_sort(begin, end, [](const TraEntry& a, const TraEntry& b) { return a.target < b.target; });
    for (auto it = begin; it + 1 < end; ++it)
        if (it->target == (it + 1)->target)
            fail(file, std::max(it->line, (it + 1)->line),
                 where + ": a second transition to state " + std::to_string(it->target) + " (the other is on line " +
                     std::to_string(std::min(it->line, (it + 1)->line)) + ")");
}

Transitions parseTra(std::string_view text, const std::string& file) {
    const std::vector<Line> lines = contentLines(text, file, "Transitions", "MDP");
    const std::string headerForm = "expected the header 'numStates numChoices numTransitions'";
    if (lines.empty()) fail(file, 1, "empty file: " + headerForm);
    const int headLine = lines[0].number;
    const auto head = tokens(lines[0].text);
    std::optional<std::uint64_t> counts[3];
    if (head.size() == 3)
        for (int i = 0; i < 3; ++i) counts[i] = parseIndex(head[i]);
    if (head.size() != 3 || !counts[0] || !counts[1] || !counts[2])
        fail(file, headLine, "malformed header " + inQuotes(lines[0].text) + ": " + headerForm);
    if (*counts[0] == 0) fail(file, headLine, "the header declares 0 states");
    if (*counts[0] >= UINT32_MAX - 1) fail(file, headLine, "the header declares too many states for 32-bit indices");

    Transitions t;
    t.numStates = static_cast<StateId>(*counts[0]);
    const std::string range = " (the header declares " + std::to_string(t.numStates) + " states)";
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const int ln = lines[i].number;
        const auto tok = tokens(lines[i].text);
        if (tok.empty()) continue;
        if (tok.size() != 4 && tok.size() != 5)
            fail(file, ln,
                 "malformed transition " + inQuotes(lines[i].text) +
                     ": expected 'source choice target probability [action]'");
        const auto src = parseIndex(tok[0]);
        const auto choice = parseIndex(tok[1]);
        const auto dst = parseIndex(tok[2]);
        if (!src) fail(file, ln, "source state " + inQuotes(tok[0]) + " is not a state index");
        if (!choice) fail(file, ln, "choice " + inQuotes(tok[1]) + " is not a choice index");
        if (!dst) fail(file, ln, "target state " + inQuotes(tok[2]) + " is not a state index");
        if (*src >= t.numStates) fail(file, ln, "source state " + std::to_string(*src) + " is out of range" + range);
        if (*dst >= t.numStates) fail(file, ln, "target state " + std::to_string(*dst) + " is out of range" + range);
        const auto p = parseDouble(tok[3]);
        if (!p) fail(file, ln, "probability " + inQuotes(tok[3]) + " is not a number");
        if (std::isnan(*p)) fail(file, ln, "probability " + inQuotes(tok[3]) + " is NaN");
        if (!(*p > 0.0 && *p <= 1.0)) fail(file, ln, "probability " + inQuotes(tok[3]) + " is not in (0, 1]");
        const std::string_view action = tok.size() == 5 ? tok[4] : std::string_view();
        const auto s = static_cast<StateId>(*src);

        bool newRow = true;
        if (!t.rows.empty() && t.rows.back().state == s) {
            const TraRow& cur = t.rows.back();
            if (*choice == cur.choice) {
                newRow = false;
                if (action != cur.action)
                    fail(file, ln,
                         "state " + std::to_string(s) + ", choice " + std::to_string(cur.choice) + ": action " +
                             inQuotes(action) + " differs from " + inQuotes(cur.action) + " on line " +
                             std::to_string(cur.line));
            } else if (*choice != std::uint64_t(cur.choice) + 1) {
                fail(file, ln,
                     "choice " + std::to_string(*choice) + " of state " + std::to_string(s) +
                         ": choices must be contiguous and in order (expected choice " + std::to_string(cur.choice) +
                         " or " + std::to_string(cur.choice + 1) + ")");
            }
        } else {
            if (!t.rows.empty() && s < t.rows.back().state)
                fail(file, ln,
                     "state " + std::to_string(s) + " comes after state " + std::to_string(t.rows.back().state) +
                         ": lines must be sorted by source state");
            if (*choice != 0)
                fail(file, ln,
                     "choice " + std::to_string(*choice) + " of state " + std::to_string(s) +
                         ": choices must be contiguous and start at 0");
        }
        if (newRow) {
            if (!t.rows.empty()) closeRow(file, t.rows.back(), t.entries);
            t.rows.push_back(
                {s, static_cast<std::uint32_t>(*choice), std::string(action), t.entries.size(), t.entries.size(), ln});
        }
        t.entries.push_back({static_cast<StateId>(*dst), *p, ln});
        t.rows.back().end = t.entries.size();
    }
    if (!t.rows.empty()) closeRow(file, t.rows.back(), t.entries);
    // Checked before anything is allocated per state: a header may not declare many more states than the file's
    // transitions could ever touch (each state costs memory, also one that no line mentions).
    if (t.numStates - 1 > t.entries.size() + kMaxStatesWithoutTransitions)
        fail(file, headLine,
             "the header declares " + std::to_string(t.numStates) + " states but the file has only " +
                 std::to_string(t.entries.size()) + " transitions (at most " +
                 std::to_string(kMaxStatesWithoutTransitions) + " states more than transitions are accepted)");
    if (t.rows.size() != *counts[1])
        fail(file, headLine,
             "the header declares " + std::to_string(*counts[1]) + " choices but the file has " +
                 std::to_string(t.rows.size()));
    if (t.entries.size() != *counts[2])
        fail(file, headLine,
             "the header declares " + std::to_string(*counts[2]) + " transitions but the file has " +
                 std::to_string(t.entries.size()));
    return t;
}

// ---------------------------------------------------------------------------------------------- .lab

struct Labels {
    std::vector<std::string> propositions;
    std::vector<Label> labels;  // per state
    StateId initial = 0;
};

/// The state of a .lab or .sta line ("s: ..."): an index below the .tra file's state count, on no earlier line.
/// listedOn[s] (one entry per state) records the line each state is on.
StateId listedState(std::string_view stateText, const std::string& file, int ln, std::vector<int>& listedOn) {
    const auto s = parseIndex(stateText);
    if (!s) fail(file, ln, "state " + inQuotes(stateText) + " is not a state index");
    if (*s >= listedOn.size())
        fail(file, ln,
             "state " + std::to_string(*s) + " is out of range (the .tra file declares " +
                 std::to_string(listedOn.size()) + " states)");
    if (listedOn[*s] != 0)
        fail(file, ln,
             "state " + std::to_string(*s) + " is listed twice (first on line " + std::to_string(listedOn[*s]) + ")");
    listedOn[*s] = ln;
    return static_cast<StateId>(*s);
}

Labels parseLab(std::string_view text, const std::string& file, StateId numStates) {
    const std::vector<Line> lines = contentLines(text, file, "Labels");
    if (lines.empty()) fail(file, 1, "empty file: expected the label declarations 0=\"init\" 1=\"deadlock\" ...");
    const int headLine = lines[0].number;

    // Declarations: index="name" ...
    constexpr int kInit = -1, kDeadlock = -2;
    std::vector<std::pair<std::uint64_t, std::string>> declared;
    std::string_view head = lines[0].text;
    std::size_t pos = 0, start = 0;  // scan position, start of the current declaration
    auto malformed = [&](const std::string& why) {
        return base::InputError(base::SourceLocation{file, headLine, ""}, "malformed label declaration at column " +
                                                                              std::to_string(start + 1) + ": " + why +
                                                                              " (expected index=\"name\" ...)");
    };
    for (;;) {
        while (pos < head.size() && isBlank(head[pos])) ++pos;
        if (pos == head.size()) break;
        start = pos;
        while (pos < head.size() && head[pos] >= '0' && head[pos] <= '9') ++pos;
        const auto index = parseIndex(head.substr(start, pos - start));
        if (!index) throw malformed("no label index");
        if (pos + 1 >= head.size() || head[pos] != '=' || head[pos + 1] != '"')
            throw malformed("expected =\" after the index");
        pos += 2;
        const auto close = head.find('"', pos);
        if (close == std::string_view::npos) throw malformed("the label name has no closing quote");
        std::string name(head.substr(pos, close - pos));
        if (name.empty()) throw malformed("empty label name");
        pos = close + 1;
        for (const auto& [i, n] : declared) {
            if (i == *index) fail(file, headLine, "label index " + std::to_string(i) + " is declared twice");
            if (n == name) fail(file, headLine, "label " + inQuotes(name) + " is declared twice");
        }
        declared.emplace_back(*index, std::move(name));
        if (declared.size() > kMaxPropositions + 2)  // early, so that a huge line is not checked pairwise
            fail(file, headLine,
                 "more than " + std::to_string(kMaxPropositions + 2) +
                     " labels declared: at most 64 propositions besides init and deadlock are supported");
    }
    std::sort(declared.begin(), declared.end());

    Labels out;
    std::unordered_map<std::uint64_t, int> meaning;  // label index -> proposition bit, kInit or kDeadlock
    for (const auto& [index, name] : declared) {
        if (name == "init") {
            meaning[index] = kInit;
        } else if (name == "deadlock") {
            meaning[index] = kDeadlock;
        } else {
            meaning[index] = static_cast<int>(out.propositions.size());
            out.propositions.push_back(name);
        }
    }
    if (out.propositions.size() > kMaxPropositions)
        fail(file, headLine,
             std::to_string(out.propositions.size()) +
                 " labels besides init and deadlock: at most 64 propositions are supported");
    if (std::none_of(declared.begin(), declared.end(), [](const auto& d) { return d.second == "init"; }))
        fail(file, headLine, "the label \"init\" is not declared (it marks the initial state)");

    out.labels.assign(numStates, 0);
    std::vector<int> listedOn(numStates, 0);
    int initLine = 0;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const int ln = lines[i].number;
        const std::string_view text = lines[i].text;
        if (trim(text).empty()) continue;
        const auto colon = text.find(':');
        if (colon == std::string_view::npos)
            fail(file, ln, "malformed line " + inQuotes(text) + ": expected 's: i j ...'");
        const StateId s = listedState(trim(text.substr(0, colon)), file, ln, listedOn);
        for (std::string_view tok : tokens(text.substr(colon + 1))) {
            const auto index = parseIndex(tok);
            if (!index) fail(file, ln, "label index " + inQuotes(tok) + " is not a number");
            const auto it = meaning.find(*index);
            if (it == meaning.end()) fail(file, ln, "unknown label index " + std::to_string(*index));
            if (it->second == kInit) {
                if (initLine != 0)
                    fail(file, ln,
                         "state " + std::to_string(s) + " is a second initial state (state " +
                             std::to_string(out.initial) + " on line " + std::to_string(initLine) +
                             " carries \"init\" too); exactly one state must");
                out.initial = s;
                initLine = ln;
            } else if (it->second >= 0) {
                out.labels[s] |= Label{1} << it->second;
            }
        }
    }
    if (initLine == 0) fail(file, 0, "no state carries the label \"init\"; exactly one state must");
    return out;
}

// ---------------------------------------------------------------------------------------------- .sta

bool isValue(std::string_view v) {
    if (v == "true" || v == "false") return true;
    std::int64_t x = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    return !v.empty() && ec == std::errc() && ptr == v.data() + v.size();
}

std::vector<std::string> parseSta(std::string_view text, const std::string& file, StateId numStates) {
    const std::vector<Line> lines = contentLines(text, file, "States");
    const int headLine = lines.empty() ? 1 : lines[0].number;
    const std::string_view head = lines.empty() ? std::string_view() : trim(lines[0].text);
    if (head.size() < 2 || head.front() != '(' || head.back() != ')')
        fail(file, headLine, "malformed header " + inQuotes(head) + ": expected the variable names as (v1,v2,...)");
    const auto vars = splitCommas(head.substr(1, head.size() - 2));
    for (std::string_view v : vars)
        if (v.empty()) fail(file, headLine, "empty variable name in the header");

    std::vector<std::string> names(numStates);
    std::vector<int> listedOn(numStates, 0);
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const int ln = lines[i].number;
        const std::string_view text = trim(lines[i].text);
        if (text.empty()) continue;
        const auto colon = text.find(':');
        const std::string_view tuple = colon == std::string_view::npos ? "" : trim(text.substr(colon + 1));
        if (colon == std::string_view::npos || tuple.size() < 2 || tuple.front() != '(' || tuple.back() != ')')
            fail(file, ln, "malformed line " + inQuotes(text) + ": expected 's:(v1,v2,...)'");
        const StateId s = listedState(trim(text.substr(0, colon)), file, ln, listedOn);
        const auto values = splitCommas(tuple.substr(1, tuple.size() - 2));
        if (values.size() != vars.size())
            fail(file, ln,
                 "state " + std::to_string(s) + " has " + std::to_string(values.size()) +
                     " values but the header names " + std::to_string(vars.size()) + " variables");
        for (std::string_view v : values)
            if (!isValue(v)) fail(file, ln, "value " + inQuotes(v) + " is neither an integer nor true/false");
        names[s] = std::string(tuple);
    }
    for (StateId s = 0; s < numStates; ++s)
        if (listedOn[s] == 0) fail(file, 0, "state " + std::to_string(s) + " has no line (every state needs one)");
    return names;
}

// ---------------------------------------------------------------------------------------------- export helpers

void checkLabelNames(const std::vector<std::string>& names, const std::string& source) {
    std::unordered_set<std::string> seen;
    for (const std::string& n : names) {
        if (!isIdentifier(n))
            throw base::InputError(base::SourceLocation{source, 0, ""},
                                   "label " + inQuotes(n) +
                                       " is not an identifier (letters, digits, '_'), so PRISM "
                                       "and Storm properties could not name it");
        if (!seen.insert(n).second)
            throw base::InputError(base::SourceLocation{source, 0, ""}, "label " + inQuotes(n) + " occurs twice");
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------------- import

LabeledMdp parsePrism(const PrismText& text) {
    Transitions t = parseTra(text.tra, text.traName);
    Labels l = parseLab(text.lab, text.labName, t.numStates);
    std::vector<std::string> names;
    if (text.sta) names = parseSta(*text.sta, text.staName, t.numStates);

    const StateId n = t.numStates;
    const StateId bot = n;  // the appended termination state
    SparseModelBuilder builder;
    builder.reserve(n + 1, t.rows.size() + n, t.entries.size() + n);
    std::size_t r = 0;
    for (StateId s = 0; s < n; ++s) {
        const std::size_t first = r;
        while (r < t.rows.size() && t.rows[r].state == s) ++r;
        const bool ends = std::all_of(
            t.rows.begin() + static_cast<std::ptrdiff_t>(first), t.rows.begin() + static_cast<std::ptrdiff_t>(r),
            [&](const TraRow& row) { return row.end - row.begin == 1 && t.entries[row.begin].target == s; });
        builder.startState();
        if (ends) {
            builder.startRow(builder.actionId(kEndAction));
            builder.addEntry(bot, 1.0);
            continue;
        }
        for (std::size_t k = first; k < r; ++k) {
            const std::string& written = t.rows[k].action;
            builder.startRow(builder.actionId(written.empty() ? written : actionFromPrism(written)));
            for (std::size_t e = t.rows[k].begin; e < t.rows[k].end; ++e)
                builder.addEntry(t.entries[e].target, t.entries[e].probability);
        }
    }
    builder.startState();  // s_bot: no choices
    l.labels.push_back(0);
    if (!names.empty()) names.emplace_back("s_bot");
    try {
        return LabeledMdp(std::move(builder).build(l.initial), std::move(l.propositions), std::move(l.labels), bot,
                          std::move(names));
    } catch (const base::ModelError& e) {
        throw base::ModelError(base::InputError::format(base::SourceLocation{text.traName, 0, ""}, e.what()));
    }
}

LabeledMdp importPrism(const std::string& traPath, const std::string& labPath, const std::string& staPath) {
    const std::string tra = base::readTextFile(traPath);
    const std::string lab = base::readTextFile(labPath);
    PrismText text{tra, lab, std::nullopt, traPath, labPath, staPath};
    std::string sta;
    if (!staPath.empty()) {
        sta = base::readTextFile(staPath);
        text.sta = sta;
    }
    return parsePrism(text);
}

// ---------------------------------------------------------------------------------------------- views

std::size_t ExplicitView::numChoices() const {
    std::size_t rowless = 0;
    for (StateId s = 0; s < model->numStates(); ++s) rowless += model->numChoices(s) == 0;
    return model->numRows() + rowless;
}

std::size_t ExplicitView::numTransitions() const { return model->numTransitions() + (numChoices() - model->numRows()); }

void ExplicitView::sortedEntries(RowId r, std::vector<std::pair<StateId, double>>& out) const {
    const auto succ = model->successors(r);
    const auto prob = model->probabilities(r);
    out.clear();
    for (std::size_t k = 0; k < succ.size(); ++k) out.emplace_back(succ[k], prob[k]);
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

ExplicitView explicitView(const LabeledMdp& mdp) {
    for (const std::string& p : mdp.propositions())
        if (p == "init" || p == "deadlock" || p == "terminal")
            throw base::InputError("proposition " + inQuotes(p) + " clashes with a label the exporters reserve");
    ExplicitView v;
    v.model = &mdp.model();
    v.labelNames.push_back("init");
    v.labelNames.insert(v.labelNames.end(), mdp.propositions().begin(), mdp.propositions().end());
    v.labelNames.push_back("terminal");
    checkLabelNames(v.labelNames, "");
    const auto terminalLabel = static_cast<std::uint32_t>(v.labelNames.size() - 1);
    v.labelsOf = [&mdp, terminalLabel](StateId s, std::vector<std::uint32_t>& out) {
        out.clear();
        if (s == mdp.initial()) out.push_back(0);
        for (std::size_t i = 0; i < mdp.propositions().size(); ++i)
            if ((mdp.label(s) >> i) & 1u) out.push_back(static_cast<std::uint32_t>(i + 1));
        if (s == mdp.terminal()) out.push_back(terminalLabel);
    };
    v.variables = {"s"};
    v.valuation = [](StateId s, std::vector<std::int64_t>& out) { out.assign(1, s); };
    v.stateName = [&mdp](StateId s) { return mdp.stateName(s); };
    return v;
}

ExplicitView explicitView(const Product& product, const Objectives& objectives, const Pdfa& pdfa,
                          const LabeledMdp& mdp) {
    POPLAR_ASSERT(product.numClasses == pdfa.numClasses(), "product and PDFA disagree on the classes");
    ExplicitView v;
    v.model = &product.model;
    v.labelNames.push_back("init");
    for (const std::string& name : objectives.names) v.labelNames.push_back("z_" + name);
    for (const std::string& name : pdfa.classNames()) v.labelNames.push_back("class_" + name);
    checkLabelNames(v.labelNames, pdfa.spec().source);
    const auto numObjectives = static_cast<std::uint32_t>(objectives.size());
    v.labelsOf = [&product, &objectives, numObjectives](StateId x, std::vector<std::uint32_t>& out) {
        out.clear();
        if (x == product.model.initial()) out.push_back(0);
        if (!product.isGoal(x)) return;
        const std::uint32_t c = product.goalClass[x];
        for (std::uint32_t i = 0; i < numObjectives; ++i)
            if ((objectives.classes[i] >> c) & 1u) out.push_back(1 + i);
        out.push_back(1 + numObjectives + c);
    };
    v.variables = {"s", "q"};
    v.valuation = [&product](StateId x, std::vector<std::int64_t>& out) {
        out.assign({product.mdpState[x], product.pdfaState[x]});
    };
    v.stateName = [&product, &mdp, &pdfa](StateId x) { return productStateName(product, mdp, pdfa, x); };
    return v;
}

// ---------------------------------------------------------------------------------------------- export

void writeProbability(std::ostream& out, double p) {
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, p);
    POPLAR_ASSERT(ec == std::errc(), "to_chars failed");
    out.write(buffer, ptr - buffer);
}

void exportPrism(const ExplicitView& view, const std::filesystem::path& dir, const std::string& basename) {
    const SparseModel& m = *view.model;
    // All three files are written before any is committed, so a failure while writing replaces none of them.
    base::AtomicFile traFile(dir / (basename + ".tra"));
    base::AtomicFile labFile(dir / (basename + ".lab"));
    base::AtomicFile staFile(dir / (basename + ".sta"));

    std::ostream& tra = traFile.stream();
    tra << m.numStates() << ' ' << view.numChoices() << ' ' << view.numTransitions() << '\n';
    const std::vector<std::string> actions = prismActionNames(m.actionNames());
    std::vector<std::pair<StateId, double>> entries;
    for (StateId s = 0; s < m.numStates(); ++s) {
        if (m.numChoices(s) == 0) {
            tra << s << " 0 " << s << " 1 " << kEndAction << '\n';
            continue;
        }
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
            view.sortedEntries(r, entries);
            for (const auto& [target, p] : entries) {
                tra << s << ' ' << (r - m.rowBegin(s)) << ' ' << target << ' ';
                writeProbability(tra, p);
                if (!m.actionName(r).empty()) tra << ' ' << actions[m.action(r)];
                tra << '\n';
            }
        }
    }

    std::ostream& lab = labFile.stream();
    for (std::size_t i = 0; i < view.labelNames.size(); ++i)
        lab << (i ? " " : "") << i << "=\"" << view.labelNames[i] << '"';
    lab << '\n';
    std::vector<std::uint32_t> labels;
    for (StateId s = 0; s < m.numStates(); ++s) {
        view.labelsOf(s, labels);
        if (labels.empty()) continue;
        lab << s << ':';
        for (std::uint32_t l : labels) lab << ' ' << l;
        lab << '\n';
    }

    std::ostream& sta = staFile.stream();
    sta << '(';
    for (std::size_t i = 0; i < view.variables.size(); ++i) sta << (i ? "," : "") << view.variables[i];
    sta << ")\n";
    std::vector<std::int64_t> values;
    for (StateId s = 0; s < m.numStates(); ++s) {
        view.valuation(s, values);
        sta << s << ":(";
        for (std::size_t i = 0; i < values.size(); ++i) sta << (i ? "," : "") << values[i];
        sta << ")\n";
    }

    traFile.commit();
    labFile.commit();
    staFile.commit();
}

void exportPrism(const LabeledMdp& mdp, const std::filesystem::path& dir, const std::string& basename) {
    exportPrism(explicitView(mdp), dir, basename);
}

void exportPrism(const Product& product, const Objectives& objectives, const Pdfa& pdfa, const LabeledMdp& mdp,
                 const std::filesystem::path& dir, const std::string& basename) {
    exportPrism(explicitView(product, objectives, pdfa, mdp), dir, basename);
}

}  // namespace poplar::planner
