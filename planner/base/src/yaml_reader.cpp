#include "poplar/base/yaml_reader.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "poplar/base/errors.h"

namespace poplar::base {

namespace {

/// Line `index` (from 0) of `text`, or "" when there is no such line.
std::string_view lineText(std::string_view text, int index) {
    std::size_t begin = 0;
    for (int i = 0; i < index && begin != std::string_view::npos; ++i) {
        begin = text.find('\n', begin);
        if (begin != std::string_view::npos) ++begin;
    }
    if (index < 0 || begin == std::string_view::npos) return "";
    return text.substr(begin, text.find('\n', begin) - begin);
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& source, const YamlSyntaxHint& hint) {
    try {
        return YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own message is just "bad file"
        throw InputError(SourceLocation{source, e.mark.line + 1, ""},
                         "YAML nested too deeply (" + std::to_string(e.depth()) + " levels)");
    } catch (const YAML::Exception& e) {
        const std::string advice = hint ? hint(lineText(text, e.mark.line)) : "";
        throw InputError(SourceLocation{source, e.mark.line + 1, ""},
                         "YAML syntax error at column " + std::to_string(e.mark.column + 1) + ": " + e.msg +
                             (advice.empty() ? "" : " (" + advice + ")"));
    }
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& problem) const {
    throw InputError(SourceLocation{source_, lineOf(at), key}, problem);
}

std::string YamlReader::kindOf(const YAML::Node& node) {
    if (!node || node.IsNull()) return "nothing";
    if (node.IsSequence()) return "a sequence";
    if (node.IsMap()) return "a mapping";
    return "'" + node.Scalar() + "'";
}

std::string YamlReader::scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar())
        fail(node, key,
             "expected a single value, not a " + std::string(node.IsMap()        ? "map"
                                                             : node.IsSequence() ? "list"
                                                                                 : "null value"));
    const std::string& tag = node.Tag();
    if (tag != "?" && tag != "!" && tag != "tag:yaml.org,2002:str")
        fail(node, key, "unexpected YAML tag '" + tag + "' (quote a value that starts with '!')");
    return node.Scalar();
}

int YamlReader::integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
    int value = 0;
    if (!isPlainScalar(node) || !YAML::convert<int>::decode(node, value))
        fail(node, key, "expected an integer, got " + kindOf(node));
    if (value < lo || value > hi)
        fail(node, key,
             "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(value));
    return value;
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
    double value = 0;
    if (!isPlainScalar(node) || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
        fail(node, key, "expected a finite number, got " + kindOf(node));
    return value;
}

double YamlReader::probability(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value < 0 || value > 1) fail(node, key, "must be a probability in [0, 1], got " + node.Scalar());
    return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value <= 0) fail(node, key, "must be positive, got " + node.Scalar());
    return value;
}

double YamlReader::nonNegative(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value < 0) fail(node, key, "must not be negative, got " + node.Scalar());
    return value;
}

void YamlReader::expectSequence(const YAML::Node& node, const std::string& key, const std::string& what) const {
    if (!node.IsSequence()) fail(node, key, "expected " + what + ", got " + kindOf(node));
}

YamlMap::YamlMap(const YamlReader& reader, const YAML::Node& node, std::string path,
                 std::initializer_list<std::string_view> allowed)
    : reader_(reader), node_(node), path_(std::move(path)) {
    if (!node.IsMap()) reader.fail(node, path_, "expected a mapping, got " + YamlReader::kindOf(node));
    std::vector<std::pair<std::string, int>> seen;  // name, line
    for (const auto& entry : node) {
        const YAML::Node key = entry.first;
        if (!key.IsScalar()) reader.fail(key, path_, "keys must be names, got " + YamlReader::kindOf(key));
        const std::string& name = key.Scalar();
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            std::string expected;
            for (std::string_view a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
            reader.fail(key, child(name), "unknown key (expected one of: " + expected + ")");
        }
        const auto first = std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == name; });
        if (first != seen.end())
            reader.fail(key, child(name), "duplicate key (first on line " + std::to_string(first->second) + ")");
        seen.emplace_back(name, YamlReader::lineOf(key));
    }
}

YAML::Node YamlMap::required(const std::string& name) const {
    const YAML::Node entry = get(name);
    if (!entry) reader_.fail(node_, child(name), "missing required key");
    return entry;
}

}  // namespace poplar::base
