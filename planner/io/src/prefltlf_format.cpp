#include "poplar/io/prefltlf_format.h"

#include <algorithm>
#include <charconv>

#include "poplar/prefs/limits.h"

namespace poplar::planner {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// A line's text between `begin` and `end` without surrounding spaces, with the 1-based column of its start.
struct Field {
    std::string_view text;
    int column = 0;
};

Field trimmed(std::string_view line, std::size_t begin, std::size_t end) {
    while (begin < end && isSpace(line[begin])) ++begin;
    while (end > begin && isSpace(line[end - 1])) --end;
    return {line.substr(begin, end - begin), static_cast<int>(begin) + 1};
}

struct Line {
    std::string_view text;
    int number = 0;
};

/// The lines that are neither blank nor comments.
std::vector<Line> contentLines(std::string_view text) {
    std::vector<Line> lines;
    int number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++number;
        const std::string_view line = text.substr(start, end - start);
        const Field content = trimmed(line, 0, line.size());
        if (!content.text.empty() && content.text[0] != '#') lines.push_back({line, number});
        start = end + 1;
    }
    return lines;
}

/// The line's fields separated by ','.
std::vector<Field> fields(std::string_view line) {
    std::vector<Field> out;
    for (std::size_t start = 0;;) {
        const std::size_t comma = line.find(',', start);
        const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
        out.push_back(trimmed(line, start, end));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}

std::string withoutSpaces(std::string_view text) {
    std::string out;
    for (char c : text)
        if (!isSpace(c)) out += c;
    return out;
}

bool parseCount(std::string_view text, std::size_t& value) {
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size();
}

class PrefltlfReader {
  public:
    PrefltlfReader(std::string_view text, const std::string& source) : lines_(contentLines(text)) {
        spec_.source = source;
        spec_.propositionsFromFormulas = true;
    }

    PrefSpec run() {
        if (lines_.empty()) fail(0, "empty file; expected the header 'prefltlf' or 'prefltlf N'");
        const Line& header = lines_[0];
        std::vector<std::string_view> words;
        for (std::size_t i = 0; i < header.text.size();) {
            while (i < header.text.size() && isSpace(header.text[i])) ++i;
            const std::size_t start = i;
            while (i < header.text.size() && !isSpace(header.text[i])) ++i;
            if (i > start) words.push_back(header.text.substr(start, i - start));
        }
        std::string first(words[0]);
        std::transform(first.begin(), first.end(), first.begin(),
                       [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; });
        std::size_t count = 0;
        if (first != "prefltlf" || words.size() > 2 ||
            (words.size() == 2 && (!parseCount(words[1], count) || count == 0)))
            fail(header.number, "expected the header 'prefltlf' or 'prefltlf N' (N formulas follow), got '" +
                                    std::string(trimmed(header.text, 0, header.text.size()).text) + "'");
        if (words.size() == 2)
            readIndexed(count);
        else
            readInline();
        return std::move(spec_);
    }

  private:
    [[noreturn]] void fail(int line, const std::string& problem) const {
        throw base::InputError(base::SourceLocation{spec_.source, line, ""}, problem);
    }

    void addFormula(const Field& text, int line) {
        if (spec_.formulas.size() == kMaxPrefFormulas)
            throw base::LimitError(base::SourceLocation{spec_.source, line, ""},
                                   "more than " + std::to_string(kMaxPrefFormulas) + " formulas; at most " +
                                       std::to_string(kMaxPrefFormulas) + " are supported");
        spec_.formulas.push_back(
            {"f" + std::to_string(spec_.formulas.size()), std::string(text.text), "", line, text.column});
    }

    PrefOp op(const Field& f, int line) const {
        if (f.text == ">") return PrefOp::kStrict;
        if (f.text == ">=") return PrefOp::kWeak;
        if (f.text == "~") return PrefOp::kIndifferent;
        if (f.text == "<>") return PrefOp::kIncomparable;
        fail(line, "column " + std::to_string(f.column) + ": unknown preference '" + std::string(f.text) +
                       "'; expected >, >=, ~ or <>");
    }

    void readIndexed(std::size_t count) {
        if (count > kMaxPrefFormulas)
            throw base::LimitError(base::SourceLocation{spec_.source, lines_[0].number, ""},
                                   "the header announces " + std::to_string(count) + " formulas; at most " +
                                       std::to_string(kMaxPrefFormulas) + " are supported");
        if (lines_.size() < count + 1)
            fail(lines_.back().number, "the header announces " + std::to_string(count) + " formulas, but only " +
                                           std::to_string(lines_.size() - 1) + " lines follow");
        for (std::size_t i = 1; i <= count; ++i) {
            const Line& l = lines_[i];
            if (l.text.find(',') != std::string_view::npos)
                fail(l.number, "expected formula f" + std::to_string(i - 1) + " (the header announces " +
                                   std::to_string(count) + " formulas), got a line with ','");
            addFormula(trimmed(l.text, 0, l.text.size()), l.number);
        }
        for (std::size_t i = count + 1; i < lines_.size(); ++i) {
            const Line& l = lines_[i];
            const std::vector<Field> f = fields(l.text);
            if (f.size() != 3)
                fail(l.number, "expected 'op, i, j' (e.g. '>, 0, 1'), got " + std::to_string(f.size()) + " fields");
            spec_.preferences.push_back(
                {op(f[0], l.number), index(f[1], count, l.number), index(f[2], count, l.number), l.number});
        }
    }

    // A formula by index, or (as in the authors' older files) by its text up to spaces.
    std::uint32_t index(const Field& f, std::size_t count, int line) const {
        std::size_t i = 0;
        if (parseCount(f.text, i) && i < count) return static_cast<std::uint32_t>(i);
        for (std::size_t k = 0; k < spec_.formulas.size(); ++k)
            if (withoutSpaces(spec_.formulas[k].text) == withoutSpaces(f.text)) return static_cast<std::uint32_t>(k);
        fail(line, "column " + std::to_string(f.column) + ": '" + std::string(f.text) +
                       "' is neither a formula index (0 to " + std::to_string(count - 1) + ") nor one of the " +
                       std::to_string(count) + " formulas");
    }

    void readInline() {
        std::vector<std::string> keys;  // formula texts without spaces
        auto formulaIndex = [&](const Field& f, int line) {
            if (f.text.empty()) fail(line, "column " + std::to_string(f.column) + ": empty formula");
            std::string key = withoutSpaces(f.text);
            const auto it = std::find(keys.begin(), keys.end(), key);
            if (it != keys.end()) return static_cast<std::uint32_t>(it - keys.begin());
            addFormula(f, line);
            keys.push_back(std::move(key));
            return static_cast<std::uint32_t>(keys.size() - 1);
        };
        if (lines_.size() == 1) fail(lines_[0].number, "no preferences follow the header");
        for (std::size_t i = 1; i < lines_.size(); ++i) {
            const Line& l = lines_[i];
            const std::vector<Field> f = fields(l.text);
            if (f.size() != 3)
                fail(l.number, "expected 'op, formula, formula' (e.g. '>, F a, G b'), got " + std::to_string(f.size()) +
                                   " fields (formulas contain no ',')");
            const PrefOp o = op(f[0], l.number);
            const std::uint32_t left = formulaIndex(f[1], l.number);
            spec_.preferences.push_back({o, left, formulaIndex(f[2], l.number), l.number});
        }
    }

    std::vector<Line> lines_;
    PrefSpec spec_;
};

}  // namespace

PrefSpec parsePrefltlf(std::string_view text, const std::string& source) { return PrefltlfReader(text, source).run(); }

}  // namespace poplar::planner
