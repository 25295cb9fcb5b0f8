#include <algorithm>
#include <sstream>

#include "poplar/io/pdfa_yaml.h"

namespace poplar::planner {

namespace {

/// A YAML scalar: plain when it is an identifier, double-quoted otherwise (names such as "fa&fb" or "{}").
std::string scalar(const std::string& text) {
    const bool plain = !text.empty() && isGuardIdentifier(text) && text != "null" && text != "yes" && text != "no";
    if (plain) return text;
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string list(const std::vector<std::string>& items) {
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i > 0 ? ", " : "") + scalar(items[i]);
    return out + "]";
}

/// The names of the propositions in `label`.
std::vector<std::string> labelNames(std::uint32_t label, const std::vector<std::string>& propositions) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < propositions.size(); ++i)
        if ((label >> i) & 1u) names.push_back(propositions[i]);
    return names;
}

/// "singletons" when the alphabet is the empty label and the one-proposition labels, else the list of labels.
std::string alphabetText(const PdfaSpec& spec) {
    std::vector<std::uint32_t> singletons{0};
    for (std::size_t i = 0; i < spec.propositions.size(); ++i) singletons.push_back(std::uint32_t{1} << i);
    std::vector<std::uint32_t> sorted = spec.alphabet;
    std::sort(sorted.begin(), sorted.end());
    if (sorted == singletons) return "singletons";
    std::string out = "[";
    for (std::size_t k = 0; k < spec.alphabet.size(); ++k)
        out += (k > 0 ? ", " : "") + list(labelNames(spec.alphabet[k], spec.propositions));
    return out + "]";
}

}  // namespace

std::string pdfaToYaml(const Pdfa& pdfa, const std::string& comment) {
    const PdfaSpec& s = pdfa.spec();
    std::ostringstream out;
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << (line.empty() ? "#" : "# " + line) << '\n';
    out << "propositions: " << list(s.propositions) << '\n';
    if (!s.alphabet.empty()) out << "alphabet: " << alphabetText(s) << '\n';
    out << "states: " << list(s.states) << '\n';
    out << "initial: " << scalar(s.states[s.initial]) << '\n';
    out << "transitions:\n";
    for (const PdfaTransition& t : s.transitions)
        out << "  - {from: " << scalar(s.states[t.from]) << ", guard: \"" << t.guard.text()
            << "\", to: " << scalar(s.states[t.to]) << "}\n";
    out << "classes:\n";
    for (std::size_t c = 0; c < s.classNames.size(); ++c) {
        std::vector<std::string> states;
        for (std::uint32_t q : s.classStates[c]) states.push_back(s.states[q]);
        out << "  " << scalar(s.classNames[c]) << ": " << list(states) << '\n';
    }
    if (!s.better.empty()) {
        out << "better:  # [preferred, less preferred]\n";
        for (auto [a, b] : s.better)
            out << "  - [" << scalar(s.classNames[a]) << ", " << scalar(s.classNames[b]) << "]\n";
    }
    if (!s.classOutcomes.empty()) {
        out << "outcomes:  # the sets of formulas each class's traces satisfy\n";
        for (std::size_t c = 0; c < s.classNames.size(); ++c) {
            out << "  " << scalar(s.classNames[c]) << ": [";
            for (std::size_t o = 0; o < s.classOutcomes[c].size(); ++o)
                out << (o > 0 ? ", " : "") << list(s.classOutcomes[c][o]);
            out << "]\n";
        }
    }
    return out.str();
}

}  // namespace poplar::planner
