#include "poplar/io/policy_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"

namespace poplar::planner {

namespace {

using OrderedJson = nlohmann::ordered_json;
using Json = nlohmann::json;

constexpr std::string_view kFormat = "poplar-policy";
constexpr int kVersion = 1;

/// JSON text of a value; invalid UTF-8 in names is replaced rather than fatal.
std::string dump(const OrderedJson& j) { return j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace); }

/// A value for a message: scalars as JSON text (long ones cut short), containers by their kind only (dumping them
/// would recurse as deep as they nest).
std::string shown(const Json& v) {
    if (v.is_array()) return "an array";
    if (v.is_object()) return "an object";
    constexpr std::size_t kMaxShown = 40;
    std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
    return text;
}

/// The rows of state s with positive probability.
std::vector<RowId> chosenRows(const SparseModel& model, const Policy& policy, StateId s) {
    std::vector<RowId> rows;
    for (RowId r = model.rowBegin(s); r < model.rowEnd(s); ++r)
        if (policy.probability(s, r) > 0.0) rows.push_back(r);
    return rows;
}

/// A CSV field, quoted (RFC 4180) when it holds a separator, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + '"';
}

// ---------------------------------------------------------------------------------------------- reading

class PolicyReader {
  public:
    PolicyReader(const SparseModel& model, const std::string& source, const StateNameFn& name)
        : model_(model), source_(source), name_(name) {}

    Policy read(std::string_view text) {
        Json doc;
        try {
            doc = Json::parse(text.begin(), text.end());
        } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number such as 1e400
            fail("", std::string("invalid JSON: ") + e.what());
        }
        if (!doc.is_object()) fail("", "the policy must be a JSON object");
        if (stringField(doc, "format", "") != kFormat)
            fail("format", "expected \"" + std::string(kFormat) + "\" (is this a poplar policy file?)");
        const std::uint64_t version = unsignedInt(doc, "version", "");
        if (version != kVersion)
            fail("version", "version " + std::to_string(version) + " is not supported (expected " +
                                std::to_string(kVersion) + ")");
        const std::uint64_t states = unsignedInt(doc, "num_states", "");
        const std::uint64_t rows = unsignedInt(doc, "num_rows", "");
        if (states != model_.numStates() || rows != model_.numRows())
            fail("num_states", "the policy is for a model with " + std::to_string(states) + " states and " +
                                   std::to_string(rows) + " choices, but this model has " +
                                   std::to_string(model_.numStates()) + " and " + std::to_string(model_.numRows()));
        const auto list = doc.find("states");
        if (list == doc.end() || !list->is_array()) fail("states", "missing, or not an array");

        std::vector<double> rowProb(model_.numRows(), 0.0);
        std::vector<char> seen(model_.numStates(), 0);
        for (std::size_t i = 0; i < list->size(); ++i)
            readState((*list)[i], "states[" + std::to_string(i) + "]", rowProb, seen);
        for (StateId s = 0; s < model_.numStates(); ++s)
            if (model_.numChoices(s) > 0 && !seen[s])
                fail("states", "state " + std::to_string(s) + stateLabel(s) + " has choices but no entry");
        return Policy::stochastic(model_, std::move(rowProb));
    }

  private:
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw base::InputError(base::SourceLocation{source_, 0, key}, problem);
    }

    std::string stateLabel(StateId s) const { return name_ ? " '" + name_(s) + "'" : ""; }

    const Json& member(const Json& obj, const char* field, const std::string& at) const {
        const auto it = obj.find(field);
        if (it == obj.end()) fail(join(at, field), "missing");
        return *it;
    }
    static std::string join(const std::string& at, const char* field) { return at.empty() ? field : at + "." + field; }

    std::uint64_t unsignedInt(const Json& obj, const char* field, const std::string& at) const {
        const Json& v = member(obj, field, at);
        if (!v.is_number_unsigned()) fail(join(at, field), "expected a non-negative integer, got " + shown(v));
        return v.get<std::uint64_t>();
    }
    std::string stringField(const Json& obj, const char* field, const std::string& at) const {
        const Json& v = member(obj, field, at);
        if (!v.is_string()) fail(join(at, field), "expected a string, got " + shown(v));
        return v.get<std::string>();
    }

    void readState(const Json& entry, const std::string& at, std::vector<double>& rowProb,
                   std::vector<char>& seen) const {
        if (!entry.is_object()) fail(at, "expected an object");
        const std::uint64_t s64 = unsignedInt(entry, "state", at);
        if (s64 >= model_.numStates())
            fail(at + ".state", "unknown state " + std::to_string(s64) + " (the model has " +
                                    std::to_string(model_.numStates()) + " states)");
        const auto s = static_cast<StateId>(s64);
        if (model_.numChoices(s) == 0)
            fail(at + ".state", "state " + std::to_string(s) + stateLabel(s) + " has no choices (a goal state)");
        if (seen[s]) fail(at + ".state", "state " + std::to_string(s) + " has a second entry");
        seen[s] = 1;
        if (entry.contains("name") && name_) {
            const std::string given = stringField(entry, "name", at);
            if (given != name_(s))
                fail(at + ".name", "state " + std::to_string(s) + " is named '" + given + "' in the file but '" +
                                       name_(s) + "' in the model (a policy for another model?)");
        }
        const Json& choices = member(entry, "choices", at);
        if (!choices.is_array() || choices.empty()) fail(at + ".choices", "expected a non-empty array");
        double sum = 0;
        std::vector<RowId> listed;
        for (std::size_t k = 0; k < choices.size(); ++k) {
            const std::string here = at + ".choices[" + std::to_string(k) + "]";
            const Json& c = choices[k];
            if (!c.is_object()) fail(here, "expected an object");
            const RowId r = row(c, s, here);
            const Json& p = member(c, "probability", here);
            if (!p.is_number()) fail(here + ".probability", "expected a number, got " + shown(p));
            const double prob = p.get<double>();
            if (!(prob >= 0.0 && prob <= 1.0))
                fail(here + ".probability", "probability " + shown(p) + " is not in [0, 1]");
            if (std::find(listed.begin(), listed.end(), r) != listed.end())
                fail(here, "choice " + std::to_string(r - model_.rowBegin(s)) + " of state " + std::to_string(s) +
                               " is listed twice");
            listed.push_back(r);
            rowProb[r] = prob;
            sum += prob;
        }
        if (std::abs(sum - 1.0) > 1e-9)
            fail(at + ".choices", "the probabilities of state " + std::to_string(s) + stateLabel(s) + " sum to " +
                                      Json(sum).dump() + ", not 1");
    }

    /// The row a choice entry names: by "choice" (local index; "action" must then agree) or by a unique "action".
    RowId row(const Json& c, StateId s, const std::string& here) const {
        std::optional<std::string> action;
        if (c.contains("action")) action = stringField(c, "action", here);
        const std::string where = " of state " + std::to_string(s) + stateLabel(s);
        if (c.contains("choice")) {
            const std::uint64_t k = unsignedInt(c, "choice", here);
            if (k >= model_.numChoices(s))
                fail(here + ".choice", "unknown choice " + std::to_string(k) + where + " (it has " +
                                           std::to_string(model_.numChoices(s)) + ")");
            const RowId r = model_.rowBegin(s) + static_cast<RowId>(k);
            if (action && *action != model_.actionName(r))
                fail(here + ".action", "choice " + std::to_string(k) + where + " is action '" + model_.actionName(r) +
                                           "', not '" + *action + "'");
            return r;
        }
        if (!action) fail(here, "needs \"choice\" or \"action\"");
        std::optional<RowId> found;
        for (RowId r = model_.rowBegin(s); r < model_.rowEnd(s); ++r) {
            if (model_.actionName(r) != *action) continue;
            if (found)
                fail(here + ".action", "action '" + *action + "' names several choices" + where + "; give \"choice\"");
            found = r;
        }
        if (!found) fail(here + ".action", "unknown action '" + *action + "'" + where);
        return *found;
    }

    const SparseModel& model_;
    const std::string& source_;
    const StateNameFn& name_;
};

}  // namespace

void writePolicyJson(std::ostream& out, const SparseModel& model, const Policy& policy, const StateNameFn& name) {
    POPLAR_ASSERT(policy.numStates() == model.numStates(), "policy and model differ in states");
    out << "{\n  \"format\": \"" << kFormat << "\",\n  \"version\": " << kVersion
        << ",\n  \"deterministic\": " << (policy.isDeterministic() ? "true" : "false")
        << ",\n  \"num_states\": " << model.numStates() << ",\n  \"num_rows\": " << model.numRows()
        << ",\n  \"states\": [";
    bool first = true;
    for (StateId s = 0; s < model.numStates(); ++s) {
        if (model.numChoices(s) == 0) continue;
        OrderedJson entry;
        entry["state"] = s;
        if (name) entry["name"] = name(s);
        OrderedJson choices = OrderedJson::array();
        for (RowId r : chosenRows(model, policy, s))
            choices.push_back({{"choice", r - model.rowBegin(s)},
                               {"action", model.actionName(r)},
                               {"probability", policy.probability(s, r)}});
        entry["choices"] = std::move(choices);
        out << (first ? "\n    " : ",\n    ") << dump(entry);
        first = false;
    }
    out << "\n  ]\n}\n";
}

void writePolicyJson(const std::filesystem::path& path, const SparseModel& model, const Policy& policy,
                     const StateNameFn& name) {
    base::AtomicFile file(path);
    writePolicyJson(file.stream(), model, policy, name);
    file.commit();
}

void writePolicyCsv(std::ostream& out, const SparseModel& model, const Policy& policy, const StateNameFn& name) {
    POPLAR_ASSERT(policy.numStates() == model.numStates(), "policy and model differ in states");
    out << "state,name,actions,choices,probabilities\n";
    for (StateId s = 0; s < model.numStates(); ++s) {
        if (model.numChoices(s) == 0) continue;
        std::string actions, choices, probabilities;
        for (RowId r : chosenRows(model, policy, s)) {
            const char* sep = choices.empty() ? "" : ";";
            actions += sep + model.actionName(r);
            choices += sep + std::to_string(r - model.rowBegin(s));
            probabilities += sep + OrderedJson(policy.probability(s, r)).dump();
        }
        out << s << ',' << csvField(name ? name(s) : std::to_string(s)) << ',' << csvField(actions) << ',' << choices
            << ',' << probabilities << '\n';
    }
}

void writePolicyCsv(const std::filesystem::path& path, const SparseModel& model, const Policy& policy,
                    const StateNameFn& name) {
    base::AtomicFile file(path);
    writePolicyCsv(file.stream(), model, policy, name);
    file.commit();
}

Policy parsePolicyJson(std::string_view text, const SparseModel& model, const std::string& source,
                       const StateNameFn& name) {
    return PolicyReader(model, source, name).read(text);
}

Policy readPolicyJson(const std::filesystem::path& path, const SparseModel& model, const StateNameFn& name) {
    return parsePolicyJson(base::readTextFile(path, "policy file"), model, path.string(), name);
}

}  // namespace poplar::planner
