#include "poplar/prefs/alphabet.h"

#include <algorithm>

namespace poplar::planner {

Alphabet Alphabet::singletons() {
    Alphabet a;
    a.kind_ = Kind::kSingletons;
    return a;
}

Alphabet Alphabet::explicitLabels(std::vector<std::vector<std::string>> labels, std::vector<int> lines) {
    Alphabet a;
    a.kind_ = Kind::kExplicit;
    a.explicit_ = std::move(labels);
    a.lines_ = std::move(lines);
    return a;
}

Alphabet Alphabet::fromName(std::string_view name, const base::SourceLocation& where) {
    if (name == "powerset") return Alphabet();
    if (name == "singletons") return singletons();
    throw base::InputError(where, "unknown alphabet '" + std::string(name) +
                                      "'; expected powerset, singletons or an explicit list of labels");
}

std::string Alphabet::name() const {
    switch (kind_) {
        case Kind::kPowerset:
            return "powerset";
        case Kind::kSingletons:
            return "singletons";
        case Kind::kExplicit:
            break;
    }
    return "explicit";
}

std::vector<Symbol> Alphabet::labels(const std::vector<std::string>& propositions,
                                     const base::SourceLocation& where) const {
    POPLAR_ASSERT(propositions.size() < 32, "labels are 32-bit sets");
    std::vector<Symbol> out;
    if (kind_ == Kind::kPowerset) {
        for (Symbol l = 0; l < (Symbol{1} << propositions.size()); ++l) out.push_back(l);
        return out;
    }
    if (kind_ == Kind::kSingletons) {
        out.push_back(0);
        for (std::size_t i = 0; i < propositions.size(); ++i) out.push_back(Symbol{1} << i);
        return out;
    }
    if (explicit_.empty()) throw base::InputError(where, "the explicit alphabet has no labels");
    for (std::size_t k = 0; k < explicit_.size(); ++k) {
        base::SourceLocation at = where;
        if (k < lines_.size() && lines_[k] > 0) at.line = lines_[k];
        Symbol label = 0;
        for (const std::string& name : explicit_[k]) {
            const auto it = std::find(propositions.begin(), propositions.end(), name);
            if (it == propositions.end())
                throw base::InputError(at, "label " + std::to_string(k + 1) + ": unknown proposition '" + name + "'");
            label |= Symbol{1} << (it - propositions.begin());
        }
        if (std::find(out.begin(), out.end(), label) != out.end())
            throw base::InputError(
                at, "label " + std::to_string(k + 1) + " " + formatLabel(label, propositions) + " is listed twice");
        out.push_back(label);
    }
    return out;
}

std::string formatLabel(Symbol label, const std::vector<std::string>& propositions) {
    std::string out;
    for (std::size_t i = 0; i < propositions.size(); ++i) {
        if (((label >> i) & 1u) == 0) continue;
        out += out.empty() ? "" : ", ";
        out += propositions[i];
    }
    return "{" + out + "}";
}

std::string formatTrace(std::span<const Symbol> trace, const std::vector<std::string>& propositions) {
    std::string out;
    for (std::size_t k = 0; k < trace.size(); ++k) {
        if (k > 0) out += ';';
        bool first = true;
        for (std::size_t i = 0; i < propositions.size(); ++i) {
            if (((trace[k] >> i) & 1u) == 0) continue;
            out += first ? "" : ",";
            out += propositions[i];
            first = false;
        }
    }
    return out;
}

std::vector<std::vector<std::string>> splitTrace(std::string_view text, const base::SourceLocation& where) {
    auto trimmed = [](std::string_view s) {
        const auto first = s.find_first_not_of(" \t");
        return first == std::string_view::npos ? std::string_view{}
                                               : s.substr(first, s.find_last_not_of(" \t") - first + 1);
    };
    std::vector<std::vector<std::string>> labels;
    for (std::size_t start = 0;;) {
        const std::size_t end = std::min(text.find(';', start), text.size());
        const std::string_view label = trimmed(text.substr(start, end - start));
        auto& names = labels.emplace_back();
        for (std::size_t from = 0; !label.empty();) {
            const std::size_t comma = std::min(label.find(',', from), label.size());
            const std::string_view name = trimmed(label.substr(from, comma - from));
            if (name.empty())
                throw base::InputError(where, "label " + std::to_string(labels.size()) + " '" + std::string(label) +
                                                  "': an empty proposition name next to ','");
            names.emplace_back(name);
            if (comma == label.size()) break;
            from = comma + 1;
        }
        if (end == text.size()) return labels;
        start = end + 1;
    }
}

std::vector<Symbol> parseTrace(std::string_view text, const std::vector<std::string>& propositions,
                               const base::SourceLocation& where) {
    std::vector<Symbol> trace;
    for (const auto& names : splitTrace(text, where)) {
        Symbol label = 0;
        for (const std::string& name : names) {
            const auto it = std::find(propositions.begin(), propositions.end(), name);
            const std::string at = "label " + std::to_string(trace.size() + 1) + ": ";
            if (it == propositions.end()) {
                std::string known;
                for (const std::string& p : propositions) known += (known.empty() ? "" : ", ") + p;
                throw base::InputError(where,
                                       at + "unknown proposition '" + name + "' (the propositions are " + known + ")");
            }
            const Symbol bit = Symbol{1} << (it - propositions.begin());
            if (label & bit) throw base::InputError(where, at + "proposition '" + name + "' is named twice");
            label |= bit;
        }
        trace.push_back(label);
    }
    return trace;
}

}  // namespace poplar::planner
