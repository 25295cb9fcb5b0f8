#include "poplar/regression/expectations.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string_view>

#include "poplar/base/errors.h"
#include "poplar/base/yaml_reader.h"
#include "poplar/product/orders.h"

namespace poplar::eval {

namespace {

using base::YamlMap;

std::string indexed(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

template <class Names>
std::string joined(const Names& names, const char* separator) {
    std::string out;
    for (const auto& name : names) out += (out.empty() ? "" : separator) + std::string(name);
    return out;
}

std::vector<double> normalised(const std::vector<ExpectedNumber>& weights) {
    double sum = 0;
    for (const ExpectedNumber& w : weights) sum += w.value;
    std::vector<double> out;
    for (const ExpectedNumber& w : weights) out.push_back(w.value / sum);
    return out;
}

/// The names an entry's vector is keyed by, and how messages call them.
struct KeyNames {
    std::vector<std::string> names;
    std::string member;  ///< e.g. "a class of the preferences"
    std::string plural;  ///< e.g. "classes"
    std::string each;    ///< e.g. "class"
};

/// The `expect:` section's values on top of the strict YAML reader: each number keeps the text it was written as.
class Parser : public base::YamlReader {
  public:
    Parser(std::string source, const planner::Pdfa& pdfa, planner::StochasticOrder order)
        : YamlReader(std::move(source)), pdfa_(pdfa), order_(order) {}

    ExpectedNumber expectedNumber(const YAML::Node& n, const std::string& key) const {
        return {number(n, key), written(n)};
    }

    ExpectedNumber expectedNonNegative(const YAML::Node& n, const std::string& key) const {
        return {nonNegative(n, key), written(n)};
    }

    /// A decimal integer in [lo, hi].
    ExpectedCount count(const YAML::Node& n, const std::string& key, std::uint64_t lo = 0,
                        std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) const {
        std::uint64_t value = 0;
        const std::string text = isPlainScalar(n) ? n.Scalar() : "";
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size())
            fail(n, key, "expected a non-negative integer, got " + kindOf(n));
        if (value < lo || value > hi)
            fail(n, key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + text);
        return {value, written(n)};
    }

    /// One of `choices`, spelled exactly.
    Written choice(const YAML::Node& n, const std::string& key, std::initializer_list<std::string_view> choices) const {
        if (!n.IsScalar() || std::find(choices.begin(), choices.end(), n.Scalar()) == choices.end())
            fail(n, key, "expected " + joined(choices, " or ") + ", got " + kindOf(n));
        return written(n);
    }

    /// The entry's `order` when written, else the section's.
    ExpectedOrder order(const YamlMap& f) const {
        const YAML::Node n = f.get("order");
        if (!n) return {order_, {}};
        const Written w = choice(n, f.child("order"), {"weak", "weak-star", "strong"});
        return {planner::parseStochasticOrder(w.text), w};
    }

    /// The objectives of `order` as the names of a value vector.
    KeyNames objectiveNames(planner::StochasticOrder order) const {
        return {planner::makeObjectives(pdfa_, order).names,
                std::string("an objective of the ") + toString(order) + " order", "objectives", "objective"};
    }
    KeyNames classNames() const { return {pdfa_.classNames(), "a class of the preferences", "classes", "class"}; }

    /// One non-negative weight per objective of `order`, with a positive sum.
    std::vector<ExpectedNumber> weights(const YAML::Node& n, const std::string& key,
                                        planner::StochasticOrder order) const {
        const std::size_t count = planner::makeObjectives(pdfa_, order).size();
        if (!n.IsSequence() || n.size() != count)
            fail(n, key,
                 "expected a list of " + std::to_string(count) + " weights (one per objective of the " +
                     toString(order) + " order), got " + kindOf(n) +
                     (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
        std::vector<ExpectedNumber> out;
        double sum = 0;
        for (std::size_t i = 0; i < n.size(); ++i) {
            out.push_back(expectedNonNegative(n[i], indexed(key, i)));
            sum += out.back().value;
        }
        if (!(sum > 0)) fail(n, key, "the weights must have a positive sum");
        return out;
    }

    /// A mapping from every name to a number.
    ClassVector classVector(const YAML::Node& n, const std::string& key, const KeyNames& keys) const {
        const std::vector<std::string>& names = keys.names;
        if (!n.IsMap()) fail(n, key, "expected a mapping from " + keys.each + " name to number, got " + kindOf(n));
        ClassVector out;
        out.names = names;
        out.line = n.Mark().line + 1;
        out.entries.resize(names.size());
        std::vector<bool> seen(names.size(), false);
        for (const auto& entry : n) {
            const YAML::Node k = entry.first;
            const std::string name = k.IsScalar() ? k.Scalar() : "";
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end())
                fail(k, key + "." + name, "not " + keys.member + " (" + keys.plural + ": " + joined(names, ", ") + ")");
            const auto c = static_cast<std::size_t>(it - names.begin());
            if (seen[c]) fail(k, key + "." + name, "duplicate key");
            seen[c] = true;
            out.entries[c] = expectedNumber(entry.second, key + "." + name);
        }
        for (std::size_t c = 0; c < names.size(); ++c)
            if (!seen[c]) fail(n, key + "." + names[c], "missing: every " + keys.each + " needs an entry");
        return out;
    }

    Written written(const YAML::Node& n) const { return {n.Scalar(), n.Mark().line + 1}; }

    void expectNonEmptyList(const YAML::Node& n, const std::string& key, const std::string& what) const {
        if (!n.IsSequence() || n.size() == 0)
            fail(n, key, "expected a non-empty list of " + what + ", got " + kindOf(n));
    }

  private:
    const planner::Pdfa& pdfa_;
    planner::StochasticOrder order_;
};

std::vector<SizeExpectation> readModel(const Parser& p, const YAML::Node& n) {
    const YamlMap f(p, n, "expect.model",
                    {keyOf(kModelSizes[0]), keyOf(kModelSizes[1]), keyOf(kModelSizes[2]), keyOf(kModelSizes[3])});
    std::vector<SizeExpectation> out;
    for (ModelSize s : kModelSizes)
        if (const YAML::Node v = f.get(keyOf(s))) out.push_back({s, p.count(v, f.child(keyOf(s)))});
    if (out.empty()) p.fail(n, "expect.model", "needs at least one size");
    return out;
}

PolicyExpectation readPolicy(const Parser& p, const YAML::Node& n, const std::string& key) {
    const YamlMap f(p, n, key, {"weights", "order", "tolerance", "value", "outcomes"});
    PolicyExpectation out;
    out.line = f.line();
    out.order = p.order(f);
    out.weights = p.weights(f.required("weights"), f.child("weights"), out.order.order);
    if (const YAML::Node t = f.get("tolerance")) out.tolerance = p.expectedNonNegative(t, f.child("tolerance"));
    if (const YAML::Node v = f.get("value"))
        out.value = p.classVector(v, f.child("value"), p.objectiveNames(out.order.order));
    if (const YAML::Node o = f.get("outcomes")) out.outcomes = p.classVector(o, f.child("outcomes"), p.classNames());
    if (!out.value && !out.outcomes) p.fail(n, key, "needs `value` or `outcomes` (or both)");
    return out;
}

FrontExpectation readFront(const Parser& p, const YAML::Node& n) {
    const YamlMap f(p, n, "expect.front", {"order", "epsilon", "vertices"});
    FrontExpectation out;
    out.line = f.line();
    out.order = p.order(f);
    const YAML::Node eps = f.required("epsilon");
    out.epsilon = p.expectedNumber(eps, f.child("epsilon"));
    if (!(out.epsilon.value > 0 && out.epsilon.value <= 1))
        p.fail(eps, f.child("epsilon"), "must be in (0, 1], got " + eps.Scalar());
    out.vertices = p.count(f.required("vertices"), f.child("vertices"), 1);
    return out;
}

ValidationExpectation readValidation(const Parser& p, const YAML::Node& n, const std::string& key) {
    const YamlMap f(p, n, key, {"engine", "order", "seed", "rollouts", "alpha", "weights", "verdict"});
    ValidationExpectation out;
    out.line = f.line();
    out.order = p.order(f);
    out.engineWritten = p.choice(f.required("engine"), f.child("engine"), {"physics", "model"});
    out.engine = out.engineWritten.text;
    out.seed = p.count(f.required("seed"), f.child("seed"));
    out.rollouts = p.count(f.required("rollouts"), f.child("rollouts"), 1, kMaxValidationRollouts);
    if (const YAML::Node a = f.get("alpha")) {
        out.alpha = p.expectedNumber(a, f.child("alpha"));
        if (!(out.alpha->value > 0 && out.alpha->value <= 0.5))
            p.fail(a, f.child("alpha"), "must be in (0, 0.5], got " + a.Scalar());
    }
    if (const YAML::Node w = f.get("weights")) {
        p.expectNonEmptyList(w, f.child("weights"), "weight vectors [[w1, ...], ...]");
        for (std::size_t i = 0; i < w.size(); ++i)
            out.weights.push_back(p.weights(w[i], indexed(f.child("weights"), i), out.order.order));
    }
    out.verdictWritten = p.choice(f.required("verdict"), f.child("verdict"), {"PASS", "FAIL"});
    out.verdict = out.verdictWritten.text == "PASS" ? Verdict::Pass : Verdict::Fail;
    return out;
}

/// The top-level `expect` key and its value, checked to start its line, and the line of the top-level key after it
/// (0 when it is the last).
struct Located {
    YAML::Node key, value;
    int nextKeyLine = 0;
};

std::optional<Located> locate(const YAML::Node& root, const std::string& source) {
    if (!root.IsMap()) return std::nullopt;
    std::optional<Located> found;
    for (const auto& entry : root) {
        if (found) {
            found->nextKeyLine = entry.first.Mark().line + 1;
            break;
        }
        if (entry.first.IsScalar() && entry.first.Scalar() == "expect") found = Located{entry.first, entry.second};
    }
    if (found && found->key.Mark().column != 0)
        throw base::InputError(base::SourceLocation{source, found->key.Mark().line + 1, "expect"},
                               "must start its line (a block-style top-level section)");
    return found;
}

/// The section's mapping with its keys checked; it needs a check besides `slow`.
YamlMap sectionMap(const base::YamlReader& r, const Located& found) {
    const char* const problem = "expected a mapping with at least one of model, policies, front, validation";
    if (!found.value.IsMap()) r.fail(found.key, "expect", problem);
    const YamlMap f(r, found.value, "expect", {"slow", "model", "policies", "front", "validation"});
    if (!f.has("model") && !f.has("policies") && !f.has("front") && !f.has("validation"))
        r.fail(found.key, "expect", problem);
    return f;
}

/// The section's `slow` key when written: an unquoted true or false.
std::optional<Written> readSlow(const base::YamlReader& r, const YamlMap& f) {
    const YAML::Node n = f.get("slow");
    if (!n) return std::nullopt;
    if (!base::YamlReader::isPlainScalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
        r.fail(n, f.child("slow"), "expected true or false, got " + base::YamlReader::kindOf(n));
    return Written{n.Scalar(), base::YamlReader::lineOf(n)};
}

/// A blank line, or a comment starting in column 0: such lines after a section belong to what follows it.
bool isTopLevelFiller(std::string_view line) {
    const std::size_t first = line.find_first_not_of(" \t\r\n");
    return first == std::string_view::npos || (first == 0 && line[0] == '#');
}

}  // namespace

std::string numberText(double x) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    POPLAR_ASSERT(ec == std::errc(), "to_chars of a double cannot overflow 32 characters");
    return std::string(buf, end);
}

const char* keyOf(ModelSize size) {
    switch (size) {
        case ModelSize::MdpStates:
            return "mdp_states";
        case ModelSize::MdpTransitions:
            return "mdp_transitions";
        case ModelSize::ProductStates:
            return "product_states";
        case ModelSize::ProductTransitions:
            return "product_transitions";
    }
    POPLAR_ASSERT(false, "unknown model size");
    return "";
}

std::vector<double> ClassVector::values() const {
    std::vector<double> out;
    for (const ExpectedNumber& e : entries) out.push_back(e.value);
    return out;
}

double PolicyExpectation::tol() const { return tolerance ? tolerance->value : kDefaultTolerance; }

std::vector<double> PolicyExpectation::normalisedWeights() const { return normalised(weights); }

std::vector<std::vector<double>> ValidationExpectation::policies(std::size_t objectives) const {
    if (weights.empty()) return {std::vector<double>(objectives, 1.0 / static_cast<double>(objectives))};
    std::vector<std::vector<double>> out;
    for (const auto& w : weights) out.push_back(normalised(w));
    return out;
}

double ValidationExpectation::alphaValue() const { return alpha ? alpha->value : ValidationOptions{}.alpha; }

std::optional<ExpectSection> findExpectSection(const std::string& yamlText, const std::string& sourceName) {
    const auto found = locate(base::parseYaml(yamlText, sourceName), sourceName);
    if (!found) return std::nullopt;
    std::vector<std::size_t> lineStart{0};  // lineStart[i]: offset of line i + 1; the last entry is the text's end
    for (std::size_t at = yamlText.find('\n'); at != std::string::npos; at = yamlText.find('\n', at + 1))
        if (at + 1 < yamlText.size()) lineStart.push_back(at + 1);
    lineStart.push_back(yamlText.size());
    const int lines = static_cast<int>(lineStart.size()) - 1;
    ExpectSection section;
    section.line = found->key.Mark().line + 1;
    section.offset = lineStart[section.line - 1];
    // The section ends before the next top-level key, or at the end of the text, less the blank lines and
    // column-0 comments just before that point (they head the next section, or end the file).
    int end = found->nextKeyLine != 0 ? found->nextKeyLine : lines + 1;
    const auto lineText = [&](int line) {
        return std::string_view(yamlText).substr(lineStart[line - 1], lineStart[line] - lineStart[line - 1]);
    };
    while (end - 1 > section.line && isTopLevelFiller(lineText(end - 1))) --end;
    section.end = lineStart[end - 1];
    return section;
}

bool markedSlow(const std::string& yamlText, const std::string& sourceName) {
    const auto found = locate(base::parseYaml(yamlText, sourceName), sourceName);
    if (!found) return false;
    const base::YamlReader r(sourceName);
    const std::optional<Written> slow = readSlow(r, sectionMap(r, *found));
    return slow && slow->text == "true";
}

std::optional<Expectations> parseExpectations(const std::string& yamlText, const std::string& sourceName,
                                              const planner::Pdfa& pdfa, planner::StochasticOrder order) {
    const auto found = locate(base::parseYaml(yamlText, sourceName), sourceName);
    if (!found) return std::nullopt;
    const Parser p(sourceName, pdfa, order);
    const YamlMap f = sectionMap(p, *found);
    Expectations e;
    e.file = sourceName;
    e.line = found->key.Mark().line + 1;
    e.order = order;
    if (const std::optional<Written> slow = readSlow(p, f)) e.slow = *slow;
    if (const YAML::Node m = f.get("model")) e.sizes = readModel(p, m);
    if (const YAML::Node ps = f.get("policies")) {
        p.expectNonEmptyList(ps, "expect.policies", "policies");
        for (std::size_t i = 0; i < ps.size(); ++i)
            e.policies.push_back(readPolicy(p, ps[i], indexed("expect.policies", i)));
    }
    if (const YAML::Node fr = f.get("front")) e.front = readFront(p, fr);
    if (const YAML::Node vs = f.get("validation")) {
        p.expectNonEmptyList(vs, "expect.validation", "validations");
        for (std::size_t i = 0; i < vs.size(); ++i)
            e.validations.push_back(readValidation(p, vs[i], indexed("expect.validation", i)));
    }
    return e;
}

}  // namespace poplar::eval
