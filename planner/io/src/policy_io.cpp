#include "poplar/io/policy_io.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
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

/// Builds a policy from the entries of a file, checking each against the model (the checks both formats share).
/// Problems are InputErrors at the location given with each call.
class PolicyAssembler {
  public:
    PolicyAssembler(const SparseModel& model, const StateNameFn& name)
        : model_(model), name_(name), rowProb_(model.numRows(), 0.0), seen_(model.numStates(), 0) {}

    const SparseModel& model() const { return model_; }
    std::string label(StateId s) const { return name_ ? " '" + name_(s) + "'" : ""; }

    /// Starts the entry of state `s`: it exists, has choices and has no other entry.
    StateId startState(std::uint64_t s, const base::SourceLocation& at) {
        if (s >= model_.numStates())
            fail(at, "unknown state " + std::to_string(s) + " (the model has " + std::to_string(model_.numStates()) +
                         " states)");
        const auto state = static_cast<StateId>(s);
        if (model_.numChoices(state) == 0)
            fail(at, "state " + std::to_string(s) + label(state) + " has no choices (a goal state)");
        if (seen_[state]) fail(at, "state " + std::to_string(s) + " has a second entry");
        seen_[state] = 1;
        listed_.clear();
        sum_ = 0;
        return state;
    }

    /// The file's name of state s equals the model's (when names are checked).
    void checkName(StateId s, const std::string& given, const base::SourceLocation& at) const {
        if (name_ && given != name_(s))
            fail(at, "state " + std::to_string(s) + " is named '" + given + "' in the file but '" + name_(s) +
                         "' in the model (a policy for another model?)");
    }

    /// The row an entry names: by `choice` (local index; `action`, when given, must agree) or by a unique `action`.
    RowId row(StateId s, std::optional<std::uint64_t> choice, const std::optional<std::string>& action,
              const base::SourceLocation& choiceAt, const base::SourceLocation& actionAt) const {
        const std::string where = " of state " + std::to_string(s) + label(s);
        if (choice) {
            if (*choice >= model_.numChoices(s))
                fail(choiceAt, "unknown choice " + std::to_string(*choice) + where + " (it has " +
                                   std::to_string(model_.numChoices(s)) + ")");
            const RowId r = model_.rowBegin(s) + static_cast<RowId>(*choice);
            if (action && *action != model_.actionName(r))
                fail(actionAt, "choice " + std::to_string(*choice) + where + " is action '" + model_.actionName(r) +
                                   "', not '" + *action + "'");
            return r;
        }
        POPLAR_ASSERT(action.has_value(), "a choice entry has a choice or an action");
        std::optional<RowId> found;
        for (RowId r = model_.rowBegin(s); r < model_.rowEnd(s); ++r) {
            if (model_.actionName(r) != *action) continue;
            if (found) fail(actionAt, "action '" + *action + "' names several choices" + where + "; give the choice");
            found = r;
        }
        if (!found) fail(actionAt, "unknown action '" + *action + "'" + where);
        return *found;
    }

    /// Row r of state s gets probability `prob` (shown as `text` in messages).
    void add(StateId s, RowId r, double prob, const std::string& text, const base::SourceLocation& at,
             const base::SourceLocation& probabilityAt) {
        if (!(prob >= 0.0 && prob <= 1.0)) fail(probabilityAt, "probability " + text + " is not in [0, 1]");
        if (std::find(listed_.begin(), listed_.end(), r) != listed_.end())
            fail(at, "choice " + std::to_string(r - model_.rowBegin(s)) + " of state " + std::to_string(s) +
                         " is listed twice");
        listed_.push_back(r);
        rowProb_[r] = prob;
        sum_ += prob;
    }

    /// Ends the entry of state s: its probabilities sum to 1.
    void endState(StateId s, const base::SourceLocation& at) const {
        if (std::abs(sum_ - 1.0) > 1e-9)
            fail(at, "the probabilities of state " + std::to_string(s) + label(s) + " sum to " + Json(sum_).dump() +
                         ", not 1");
    }

    /// The policy, once every state with choices has had its entry.
    Policy finish(const base::SourceLocation& at) && {
        for (StateId s = 0; s < model_.numStates(); ++s)
            if (model_.numChoices(s) > 0 && !seen_[s])
                fail(at, "state " + std::to_string(s) + label(s) +
                             " has choices but no entry (a policy for another model?)");
        return Policy::stochastic(model_, std::move(rowProb_));
    }

    [[noreturn]] static void fail(const base::SourceLocation& at, const std::string& problem) {
        throw base::InputError(at, problem);
    }

  private:
    const SparseModel& model_;
    const StateNameFn& name_;
    std::vector<double> rowProb_;
    std::vector<char> seen_;
    std::vector<RowId> listed_;  // the rows of the current state's entry
    double sum_ = 0;             // and their probabilities' sum
};

class JsonPolicyReader {
  public:
    JsonPolicyReader(const SparseModel& model, const std::string& source, const StateNameFn& name)
        : policy_(model, name), source_(source), names_(static_cast<bool>(name)) {}

    Policy read(std::string_view text) && {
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
        const SparseModel& model = policy_.model();
        if (states != model.numStates() || rows != model.numRows())
            fail("num_states", "the policy is for a model with " + std::to_string(states) + " states and " +
                                   std::to_string(rows) + " choices, but this model has " +
                                   std::to_string(model.numStates()) + " and " + std::to_string(model.numRows()) +
                                   " (a policy for another model)");
        const auto list = doc.find("states");
        if (list == doc.end() || !list->is_array()) fail("states", "missing, or not an array");
        for (std::size_t i = 0; i < list->size(); ++i) readState((*list)[i], "states[" + std::to_string(i) + "]");
        return std::move(policy_).finish(at("states"));
    }

  private:
    base::SourceLocation at(const std::string& key) const { return {source_, 0, key}; }
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        PolicyAssembler::fail(at(key), problem);
    }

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

    void readState(const Json& entry, const std::string& here) {
        if (!entry.is_object()) fail(here, "expected an object");
        const StateId s = policy_.startState(unsignedInt(entry, "state", here), at(here + ".state"));
        if (entry.contains("name") && names_)
            policy_.checkName(s, stringField(entry, "name", here), at(here + ".name"));
        const Json& choices = member(entry, "choices", here);
        if (!choices.is_array() || choices.empty()) fail(here + ".choices", "expected a non-empty array");
        for (std::size_t k = 0; k < choices.size(); ++k) {
            const std::string key = here + ".choices[" + std::to_string(k) + "]";
            const Json& c = choices[k];
            if (!c.is_object()) fail(key, "expected an object");
            std::optional<std::string> action;
            std::optional<std::uint64_t> choice;
            if (c.contains("action")) action = stringField(c, "action", key);
            if (c.contains("choice")) choice = unsignedInt(c, "choice", key);
            if (!action && !choice) fail(key, "needs \"choice\" or \"action\"");
            const RowId r = policy_.row(s, choice, action, at(key + ".choice"), at(key + ".action"));
            const Json& p = member(c, "probability", key);
            if (!p.is_number()) fail(key + ".probability", "expected a number, got " + shown(p));
            policy_.add(s, r, p.get<double>(), shown(p), at(key), at(key + ".probability"));
        }
        policy_.endState(s, at(here + ".choices"));
    }

    PolicyAssembler policy_;
    const std::string& source_;
    bool names_;
};

/// Splits CSV text (RFC 4180: quoted fields may hold separators, doubled quotes and line breaks) into records,
/// each with the line it starts on. A final line break is optional; "\r\n" ends a record like "\n".
class CsvRecords {
  public:
    CsvRecords(std::string_view text, const std::string& source) : text_(text), source_(source) {}

    /// The next record's fields; false at the end of the text.
    bool next(std::vector<std::string>& fields, int& line) {
        if (pos_ >= text_.size()) return false;
        fields.assign(1, "");
        line = line_;
        bool quoted = false, wasQuoted = false;
        while (pos_ < text_.size()) {
            const char c = text_[pos_++];
            if (quoted) {
                if (c != '"') {
                    if (c == '\n') ++line_;
                    fields.back() += c;
                } else if (pos_ < text_.size() && text_[pos_] == '"') {
                    fields.back() += '"';
                    ++pos_;
                } else {
                    quoted = false;
                }
            } else if (c == ',') {
                fields.emplace_back();
                wasQuoted = false;
            } else if (c == '\n' || (c == '\r' && pos_ < text_.size() && text_[pos_] == '\n')) {
                if (c == '\r') ++pos_;
                ++line_;
                return true;
            } else if (c == '"' && fields.back().empty() && !wasQuoted) {
                quoted = wasQuoted = true;
            } else if (wasQuoted) {
                fail(line_, "text after the closing quote of a field");
            } else if (c == '"') {
                fail(line_, "a quote inside an unquoted field (quote the field and double the quote)");
            } else {
                fields.back() += c;
            }
        }
        if (quoted) fail(line, "a quoted field is not closed");
        return true;
    }

  private:
    [[noreturn]] void fail(int line, const std::string& problem) const {
        PolicyAssembler::fail({source_, line, ""}, problem);
    }
    std::string_view text_;
    const std::string& source_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

class CsvPolicyReader {
  public:
    CsvPolicyReader(const SparseModel& model, const std::string& source, const StateNameFn& name)
        : policy_(model, name), source_(source) {}

    Policy read(std::string_view text) && {
        CsvRecords records(text, source_);
        std::vector<std::string> fields;
        int line = 1;
        if (!records.next(fields, line) || fields != std::vector<std::string>(kColumns.begin(), kColumns.end()))
            PolicyAssembler::fail({source_, 1, ""},
                                  "expected the header " + header() + " (is this a policy CSV written by poplar?)");
        while (records.next(fields, line)) readRow(fields, line);
        return std::move(policy_).finish({source_, 0, ""});
    }

  private:
    static constexpr std::array<const char*, 5> kColumns = {"state", "name", "actions", "choices", "probabilities"};
    static std::string header() {
        std::string out;
        for (const char* c : kColumns) out += (out.empty() ? "" : ",") + std::string(c);
        return out;
    }

    void readRow(const std::vector<std::string>& fields, int line) {
        const auto at = [&](std::size_t column) { return base::SourceLocation{source_, line, kColumns[column]}; };
        if (fields.size() != kColumns.size())
            PolicyAssembler::fail({source_, line, ""}, "expected " + std::to_string(kColumns.size()) + " fields, got " +
                                                           std::to_string(fields.size()));
        const StateId s = policy_.startState(number(fields[0], at(0)), at(0));
        // Without names the writer puts the state number in the name column.
        if (fields[1] != std::to_string(s)) policy_.checkName(s, fields[1], at(1));
        const std::vector<std::string> actions = split(fields[2]), choices = split(fields[3]),
                                       probabilities = split(fields[4]);
        if (choices.size() != actions.size() || probabilities.size() != actions.size())
            PolicyAssembler::fail(at(4), std::to_string(actions.size()) + " actions, " +
                                             std::to_string(choices.size()) + " choices and " +
                                             std::to_string(probabilities.size()) +
                                             " probabilities: expected as many of each, separated by ';'");
        for (std::size_t k = 0; k < actions.size(); ++k) {
            const RowId r = policy_.row(s, number(choices[k], at(3)), actions[k], at(3), at(2));
            policy_.add(s, r, probability(probabilities[k], at(4)), probabilities[k], at(4), at(4));
        }
        policy_.endState(s, at(4));
    }

    static std::vector<std::string> split(const std::string& field) {
        std::vector<std::string> out(1);
        for (char c : field) {
            if (c == ';')
                out.emplace_back();
            else
                out.back() += c;
        }
        return out;
    }

    static std::uint64_t number(const std::string& text, const base::SourceLocation& at) {
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size())
            PolicyAssembler::fail(at, "'" + text + "' is not a non-negative integer");
        return value;
    }

    static double probability(const std::string& text, const base::SourceLocation& at) {
        double value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size())
            PolicyAssembler::fail(at, "'" + text + "' is not a number");
        return value;
    }

    PolicyAssembler policy_;
    const std::string& source_;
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
    return JsonPolicyReader(model, source, name).read(text);
}

Policy readPolicyJson(const std::filesystem::path& path, const SparseModel& model, const StateNameFn& name) {
    return parsePolicyJson(base::readTextFile(path, "policy file"), model, path.string(), name);
}

Policy parsePolicyCsv(std::string_view text, const SparseModel& model, const std::string& source,
                      const StateNameFn& name) {
    return CsvPolicyReader(model, source, name).read(text);
}

Policy readPolicyCsv(const std::filesystem::path& path, const SparseModel& model, const StateNameFn& name) {
    return parsePolicyCsv(base::readTextFile(path, "policy file"), model, path.string(), name);
}

}  // namespace poplar::planner
