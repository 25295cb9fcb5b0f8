#include "poplar/io/prefs_spec_yaml.h"

#include <algorithm>

#include "alphabet_yaml.h"
#include "poplar/automata/guard.h"
#include "poplar/base/yaml_reader.h"

namespace poplar::planner {

namespace {

using base::YamlMap;
using base::YamlReader;

bool isNameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9'); }

class PrefSpecReader {
  public:
    explicit PrefSpecReader(const std::string& source) : reader_(source) { spec_.source = source; }

    PrefSpec read(const std::string& text) {
        const YAML::Node root = base::parseYaml(text, spec_.source, [](std::string_view line) {
            return line.find_first_of("&|!") == std::string_view::npos
                       ? ""
                       : "quote formulas: YAML reads '&', '|', '*' and a leading '!' as syntax";
        });
        if (root.IsNull())
            reader_.fail(root, "", "the file is empty; expected a mapping with keys propositions and formulas");
        const YamlMap top(reader_, root, "",
                          {"propositions", "formulas", "preferences", "semantics", "complete", "alphabet"});
        readPropositions(top.required("propositions"));
        readFormulas(top.required("formulas"));
        if (top.has("preferences")) readPreferences(top.get("preferences"));
        if (top.has("semantics")) {
            const YAML::Node n = top.get("semantics");
            spec_.semantics = parseSemantics(reader_.scalar(n, "semantics"), at(n, "semantics"));
            spec_.semanticsLine = YamlReader::lineOf(n);
        }
        if (top.has("complete")) {
            const YAML::Node n = top.get("complete");
            spec_.complete = parseCompleteness(reader_.scalar(n, "complete"), at(n, "complete"));
            spec_.completeLine = YamlReader::lineOf(n);
        }
        if (top.has("alphabet")) {
            const YAML::Node n = top.get("alphabet");
            spec_.alphabet = readAlphabet(reader_, n, "alphabet");
            spec_.alphabetLine = YamlReader::lineOf(n);
        }
        return std::move(spec_);
    }

  private:
    base::SourceLocation at(const YAML::Node& node, const std::string& key) const {
        return {spec_.source, YamlReader::lineOf(node), key};
    }

    void readPropositions(const YAML::Node& node) {
        reader_.expectSequence(node, "propositions", "a list of propositions such as [tulip, daisy]");
        for (const YAML::Node& item : node) {
            spec_.propositions.push_back(reader_.scalar(item, "propositions"));
            spec_.propositionLines.push_back(YamlReader::lineOf(item));
        }
    }

    void readFormulas(const YAML::Node& node) {
        if (!node.IsMap())
            reader_.fail(node, "formulas",
                         "expected a mapping from names to formulas, got " + YamlReader::kindOf(node));
        for (const auto& entry : node) {
            const std::string name = reader_.scalar(entry.first, "formulas");
            const std::string key = "formulas." + name;
            if (!isGuardIdentifier(name))
                reader_.fail(entry.first, key, "a formula name must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
            for (const PrefFormula& f : spec_.formulas)
                if (f.name == name)
                    reader_.fail(entry.first, key, "duplicate formula (first on line " + std::to_string(f.line) + ")");
            const YAML::Node value = entry.second;
            // The text starts one column after the mark of a quoted scalar (tag "!").
            const int column = value.Mark().column + 1 + (value.Tag() == "!" ? 1 : 0);
            spec_.formulas.push_back({name, reader_.scalar(value, key), key, YamlReader::lineOf(value), column});
        }
    }

    void readPreferences(const YAML::Node& node) {
        reader_.expectSequence(node, "preferences", "a list of statements such as [\"p1 > p2\"]");
        for (std::size_t i = 0; i < node.size(); ++i) {
            const std::string key = "preferences[" + std::to_string(i) + "]";
            readStatement(reader_.scalar(node[i], key), node[i], key);
        }
    }

    // "a op b (op c ...)": one statement per neighbouring pair.
    void readStatement(const std::string& text, const YAML::Node& node, const std::string& key) {
        std::size_t pos = 0;
        auto skip = [&] {
            while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
        };
        auto bad = [&](const std::string& problem) {
            reader_.fail(node, key, "'" + text + "': column " + std::to_string(pos + 1) + ": " + problem);
        };
        auto name = [&] {
            skip();
            const std::size_t start = pos;
            while (pos < text.size() && isNameChar(text[pos])) ++pos;
            if (pos == start || !isNameStart(text[start])) bad("expected a formula name");
            const std::string n = text.substr(start, pos - start);
            for (std::uint32_t f = 0; f < spec_.formulas.size(); ++f)
                if (spec_.formulas[f].name == n) return f;
            pos = start;
            bad("unknown formula '" + n + "'");
            return 0u;
        };
        std::uint32_t left = name();
        bool any = false;
        for (skip(); pos < text.size() || !any; skip()) {
            PrefOp op = PrefOp::kStrict;
            if (text.compare(pos, 2, ">=") == 0) {
                op = PrefOp::kWeak;
                pos += 2;
            } else if (text.compare(pos, 2, "<>") == 0) {
                op = PrefOp::kIncomparable;
                pos += 2;
            } else if (pos < text.size() && (text[pos] == '>' || text[pos] == '~')) {
                op = text[pos] == '>' ? PrefOp::kStrict : PrefOp::kIndifferent;
                ++pos;
            } else {
                bad("expected >, >=, ~ or <>");
            }
            const std::uint32_t right = name();
            spec_.preferences.push_back({op, left, right, YamlReader::lineOf(node)});
            left = right;
            any = true;
        }
    }

    YamlReader reader_;
    PrefSpec spec_;
};

}  // namespace

PrefSpec parsePrefSpecYaml(const std::string& text, const std::string& source) {
    return PrefSpecReader(source).read(text);
}

}  // namespace poplar::planner
