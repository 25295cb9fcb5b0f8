#include "poplar/regression/regression_update.h"

#include <algorithm>
#include <cctype>

namespace poplar::eval {

namespace {

std::string textOf(const ExpectedNumber& x) { return x.written.text.empty() ? numberText(x.value) : x.written.text; }
std::string textOf(const ExpectedCount& x) { return x.written.text.empty() ? std::to_string(x.value) : x.written.text; }

std::string listOf(const std::vector<ExpectedNumber>& xs) {
    std::string out = "[";
    for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + textOf(xs[i]);
    return out + "]";
}

/// A name as a key of a flow mapping: plain when it can be, else double-quoted (e.g. "up{p2,p3}").
std::string keyText(const std::string& name) {
    const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '(' || ch == ')' ||
               ch == '.';
    });
    if (plain && name.front() != '-') return name;
    std::string out = "\"";
    for (char ch : name) out += ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
    return out + "\"";
}

std::string mapOf(const ClassVector& v) {
    std::string out = "{";
    for (std::size_t c = 0; c < v.names.size(); ++c)
        out += (c ? ", " : "") + keyText(v.names[c]) + ": " + textOf(v.entries[c]);
    return out + "}";
}

/// The line `order: ...` at `indent` when the entry wrote its order.
std::string orderLine(const ExpectedOrder& order, const std::string& indent) {
    return order.written.text.empty() ? "" : indent + "order: " + order.written.text + "\n";
}

/// Records and applies the changes of one update.
class Updater {
  public:
    Updater(ExpectationsUpdate& update, bool everything) : update_(update), everything_(everything) {}

    void count(ExpectedCount& x, std::uint64_t got, const std::string& key) {
        if (!everything_ && x.value == got) return;
        change(key, x.written, textOf(x), std::to_string(got));
        x = {got, {}};
    }
    void number(ExpectedNumber& x, double got, double tolerance, const std::string& key) {
        if (!everything_ && withinTolerance(x.value, got, tolerance)) return;
        change(key, x.written, textOf(x), numberText(got));
        x = {got, {}};
    }
    void vector(ClassVector& v, const std::vector<double>& got, double tolerance, const std::string& key) {
        for (std::size_t c = 0; c < v.names.size(); ++c)
            number(v.entries[c], got[c], tolerance, key + "." + v.names[c]);
    }
    void verdict(ValidationExpectation& v, Verdict got, const std::string& key) {
        if (v.verdict == got) return;
        change(key, v.verdictWritten, toString(v.verdict), toString(got));
        v.verdict = got;
        v.verdictWritten = {toString(got), 0};
    }

  private:
    void change(const std::string& key, const Written& was, const std::string& before, const std::string& after) {
        update_.changes.push_back({key, was.line, everything_ ? "(none)" : before, after});
    }
    ExpectationsUpdate& update_;
    bool everything_;
};

}  // namespace

ExpectationsUpdate updateExpectations(const RegressionCase& c, const Observed& observed) {
    ExpectationsUpdate update{c.expectations, {}};
    Expectations& e = update.expectations;
    Updater u(update, !c.hasSection);
    for (SizeExpectation& s : e.sizes)
        u.count(s.count, observed.size(s.size), std::string("expect.model.") + keyOf(s.size));
    for (std::size_t k = 0; k < e.policies.size(); ++k) {
        PolicyExpectation& p = e.policies[k];
        const std::string key = "expect.policies[" + std::to_string(k) + "]";
        if (p.value) u.vector(*p.value, observed.policies[k].value, p.tol(), key + ".value");
        if (p.outcomes) u.vector(*p.outcomes, observed.policies[k].outcomes, p.tol(), key + ".outcomes");
    }
    if (e.front) u.count(e.front->vertices, *observed.frontVertices, "expect.front.vertices");
    for (std::size_t i = 0; i < e.validations.size(); ++i)
        u.verdict(e.validations[i], observed.validations[i].verdict,
                  "expect.validation[" + std::to_string(i) + "].verdict");
    return update;
}

std::string renderExpectSection(const Expectations& e) {
    std::string out = "expect:\n";
    if (!e.slow.text.empty()) out += "  slow: " + e.slow.text + "\n";
    if (!e.sizes.empty()) {
        out += "  model:\n";
        for (const SizeExpectation& s : e.sizes)
            out += std::string("    ") + keyOf(s.size) + ": " + textOf(s.count) + "\n";
    }
    if (!e.policies.empty()) {
        out += "  policies:\n";
        for (const PolicyExpectation& p : e.policies) {
            out += "    - weights: " + listOf(p.weights) + "\n";
            out += orderLine(p.order, "      ");
            if (p.tolerance) out += "      tolerance: " + textOf(*p.tolerance) + "\n";
            if (p.value) out += "      value: " + mapOf(*p.value) + "\n";
            if (p.outcomes) out += "      outcomes: " + mapOf(*p.outcomes) + "\n";
        }
    }
    if (e.front)
        out += "  front:\n" + orderLine(e.front->order, "    ") + "    epsilon: " + textOf(e.front->epsilon) +
               "\n    vertices: " + textOf(e.front->vertices) + "\n";
    if (!e.validations.empty()) {
        out += "  validation:\n";
        for (const ValidationExpectation& v : e.validations) {
            out += "    - engine: " + v.engine + "\n";
            out += orderLine(v.order, "      ");
            out += "      seed: " + textOf(v.seed) + "\n";
            out += "      rollouts: " + textOf(v.rollouts) + "\n";
            if (v.alpha) out += "      alpha: " + textOf(*v.alpha) + "\n";
            if (!v.weights.empty()) {
                out += "      weights: [";
                for (std::size_t k = 0; k < v.weights.size(); ++k) out += (k ? ", " : "") + listOf(v.weights[k]);
                out += "]\n";
            }
            out += std::string("      verdict: ") + toString(v.verdict) + "\n";
        }
    }
    return out;
}

std::string withExpectSection(const std::string& text, const std::string& sourceName, const std::string& section) {
    if (const auto found = findExpectSection(text, sourceName))
        return text.substr(0, found->offset) + section + text.substr(found->end);
    const bool needsNewline = !text.empty() && text.back() != '\n';
    return text + (needsNewline ? "\n" : "") + section;
}

}  // namespace poplar::eval
