#include "poplar/io/pdfa_yaml.h"

#include <yaml-cpp/yaml.h>

#include <string_view>
#include <unordered_map>

#include "alphabet_yaml.h"
#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/base/yaml_reader.h"

namespace poplar::planner {

namespace {

using NameIndex = std::unordered_map<std::string, std::uint32_t>;

// Bounds on the enumeration that validates a PDFA (every state's guards on all 2^|AP| labels), so that a file
// cannot make the loader run for minutes or allocate gigabytes: the transition table has |Q| * 2^|AP| entries,
// and the check evaluates every guard node once per label. At these bounds the check takes about 0.1 s in a
// Release build (and a few seconds under the sanitizers and fuzzing instrumentation).
constexpr std::uint64_t kMaxTableEntries = std::uint64_t{1} << 24;
constexpr std::uint64_t kMaxGuardEvaluations = std::uint64_t{1} << 26;

using base::YamlMap;
using base::YamlReader;

/// Reads one PDFA document into a PdfaSpec, reporting problems with the file's line numbers.
class PdfaReader {
  public:
    explicit PdfaReader(const std::string& source) : reader_(source) { spec_.source = source; }

    Pdfa read(const std::string& text) {
        const YAML::Node root = base::parseYaml(text, spec_.source, [](std::string_view line) {
            return line.find("guard") == std::string_view::npos
                       ? ""
                       : "quote guards: YAML reads '&', '|', '*' and a leading '!' as syntax";
        });
        if (root.IsNull())
            reader_.fail(root, "", std::string("the file is empty; expected a mapping with keys ") + kKeys);
        const YamlMap top(
            reader_, root, "",
            {"propositions", "alphabet", "states", "initial", "transitions", "classes", "better", "outcomes"});
        const YAML::Node propositions = top.required("propositions");
        const YAML::Node states = top.required("states");
        const YAML::Node initial = top.required("initial");
        const YAML::Node transitions = top.required("transitions");
        const YAML::Node classes = top.required("classes");

        spec_.propositions = readNames(propositions, "propositions", spec_.propositionLines);
        spec_.states = readNames(states, "states", spec_.stateLines);
        readClassNames(classes);
        checkNames(spec_);  // before any name is looked up or any guard parsed
        const NameIndex stateIndex = indexOf(spec_.states);
        readClassStates(classes, stateIndex);
        spec_.initial = lookup(stateIndex, initial, "initial", "state");
        readTransitions(transitions, stateIndex);
        if (top.has("better")) readBetter(top.get("better"), indexOf(spec_.classNames));
        if (top.has("alphabet")) readAlphabetKey(top.get("alphabet"));
        if (top.has("outcomes")) readOutcomes(top.get("outcomes"), indexOf(spec_.classNames));
        checkEnumerationSize(propositions);
        return Pdfa(std::move(spec_));
    }

  private:
    static constexpr const char* kKeys =
        "propositions, states, initial, transitions, classes and optionally better, alphabet and outcomes";

    [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem) const {
        reader_.fail(at, key, problem);
    }
    std::string scalar(const YAML::Node& node, const std::string& key) const { return reader_.scalar(node, key); }

    void requireList(const YAML::Node& node, const std::string& key) const {
        if (!node.IsSequence()) fail(node, key, "expected a list, e.g. [a, b]");
    }

    std::vector<std::string> readNames(const YAML::Node& node, const std::string& key, std::vector<int>& lines) const {
        requireList(node, key);
        std::vector<std::string> names;
        for (const YAML::Node& item : node) {
            names.push_back(scalar(item, key));
            lines.push_back(YamlReader::lineOf(item));
        }
        return names;
    }

    static NameIndex indexOf(const std::vector<std::string>& names) {
        NameIndex index;
        for (std::size_t i = 0; i < names.size(); ++i) index.emplace(names[i], static_cast<std::uint32_t>(i));
        return index;
    }

    std::uint32_t lookup(const NameIndex& index, const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
        const std::string name = scalar(node, key);
        auto it = index.find(name);
        if (it == index.end()) fail(node, key, "unknown " + what + " '" + name + "'");
        return it->second;
    }

    void readClassNames(const YAML::Node& node) {
        if (!node.IsMap()) fail(node, "classes", "expected a map from class names to lists of states");
        for (auto it = node.begin(); it != node.end(); ++it) {
            spec_.classNames.push_back(scalar(it->first, "classes"));
            spec_.classLines.push_back(YamlReader::lineOf(it->first));
        }
    }

    void readClassStates(const YAML::Node& node, const NameIndex& states) {
        for (auto it = node.begin(); it != node.end(); ++it) {
            const YAML::Node list = it->second;  // a copy: `it->second` lives in a temporary proxy
            requireList(list, "classes");
            std::vector<std::uint32_t>& members = spec_.classStates.emplace_back();
            for (const YAML::Node& state : list) members.push_back(lookup(states, state, "classes", "state"));
        }
    }

    void readTransitions(const YAML::Node& node, const NameIndex& states) {
        requireList(node, "transitions");
        for (std::size_t i = 0; i < node.size(); ++i) {
            const YAML::Node item = node[i];
            const std::string key = "transitions[" + std::to_string(i) + "]";
            if (!item.IsMap()) fail(item, key, "expected a mapping {from: state, guard: \"...\", to: state}");
            const YamlMap f(reader_, item, key, {"from", "guard", "to"});
            PdfaTransition& t = spec_.transitions.emplace_back();
            t.line = YamlReader::lineOf(item);
            t.from = lookup(states, f.required("from"), f.child("from"), "state");
            t.to = lookup(states, f.required("to"), f.child("to"), "state");
            const YAML::Node guard = f.required("guard");
            t.guard =
                Guard::parse(scalar(guard, f.child("guard")), spec_.propositions,
                             base::InputError::format(base::SourceLocation{spec_.source, YamlReader::lineOf(guard), ""},
                                                      f.child("guard")));
        }
    }

    void readBetter(const YAML::Node& node, const NameIndex& classes) {
        requireList(node, "better");
        for (const YAML::Node& pair : node) {
            if (!pair.IsSequence() || pair.size() != 2)
                fail(pair, "better", "expected a pair [preferred class, less preferred class]");
            spec_.better.emplace_back(lookup(classes, pair[0], "better", "class"),
                                      lookup(classes, pair[1], "better", "class"));
            spec_.betterLines.push_back(YamlReader::lineOf(pair));
        }
    }

    /// The labels traces are made of: the guards need to be deterministic and total on these only.
    void readAlphabetKey(const YAML::Node& node) {
        const Alphabet alphabet = readAlphabet(reader_, node, "alphabet");
        spec_.alphabetLine = YamlReader::lineOf(node);
        if (alphabet.kind() == Alphabet::Kind::kPowerset) return;  // every label: no list needed
        spec_.alphabet = alphabet.labels(spec_.propositions, {spec_.source, spec_.alphabetLine, "alphabet"});
    }

    /// For each class named, the sets of formulas its traces satisfy (as `poplar prefs` writes them).
    void readOutcomes(const YAML::Node& node, const NameIndex& classes) {
        if (!node.IsMap()) fail(node, "outcomes", "expected a map from class names to lists of outcomes");
        spec_.classOutcomes.assign(spec_.classNames.size(), {});
        std::vector<int> seen(spec_.classNames.size(), 0);
        for (auto it = node.begin(); it != node.end(); ++it) {
            const std::uint32_t c = lookup(classes, it->first, "outcomes", "class");
            const std::string key = "outcomes." + spec_.classNames[c];
            if (seen[c] > 0) fail(it->first, key, "duplicate key (first on line " + std::to_string(seen[c]) + ")");
            seen[c] = YamlReader::lineOf(it->first);
            const YAML::Node list = it->second;
            reader_.expectSequence(list, key, "a list of outcomes, each a list of formulas such as [[p1], [p1, p3]]");
            for (const YAML::Node& outcome : list) {
                reader_.expectSequence(outcome, key, "an outcome: a list of formulas such as [p1, p3]");
                auto& names = spec_.classOutcomes[c].emplace_back();
                for (const YAML::Node& name : outcome) names.push_back(scalar(name, key));
            }
        }
    }

    /// The validation's cost stays within kMaxTableEntries and kMaxGuardEvaluations (a LimitError otherwise).
    void checkEnumerationSize(const YAML::Node& propositions) const {
        const unsigned bits = static_cast<unsigned>(spec_.propositions.size());  // at most 20: checkNames
        const std::uint64_t labels = std::uint64_t{1} << bits;
        const std::uint64_t entries = spec_.states.size() * labels;
        std::uint64_t nodes = 0;
        for (const PdfaTransition& t : spec_.transitions) nodes += t.guard.size();
        const base::SourceLocation at{spec_.source, YamlReader::lineOf(propositions), "propositions"};
        const std::string what = std::to_string(bits) + " propositions (" + std::to_string(labels) + " labels)";
        if (entries > kMaxTableEntries)
            throw base::LimitError(at, what + " and " + std::to_string(spec_.states.size()) +
                                           " states make a table of " + std::to_string(entries) + " entries; at most " +
                                           std::to_string(kMaxTableEntries) +
                                           " are supported (use fewer propositions)");
        if (nodes * labels > kMaxGuardEvaluations)
            throw base::LimitError(at, what + " and guards of " + std::to_string(nodes) +
                                           " operators and operands in all take " + std::to_string(nodes * labels) +
                                           " evaluations to check; at most " + std::to_string(kMaxGuardEvaluations) +
                                           " are supported (use fewer propositions or shorter guards)");
    }

    YamlReader reader_;
    PdfaSpec spec_;
};

}  // namespace

Pdfa parsePdfa(const std::string& yamlText, const std::string& sourceName) {
    return PdfaReader(sourceName).read(yamlText);
}

Pdfa loadPdfa(const std::string& path) { return parsePdfa(base::readTextFile(path, "PDFA file"), path); }

}  // namespace poplar::planner
