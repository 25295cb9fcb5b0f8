#pragma once
/// \file
/// The one strict YAML reader of poplar's file formats (scenarios, PDFA files, `expect:` sections): parsing with
/// line numbers, typed scalars, and mappings whose keys are checked (unknown, repeated, missing). Every failure is
/// an InputError "file:line: dotted.key: problem".

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

namespace poplar::base {

/// Advice appended to a YAML syntax error, given the text of the line it is on ("" for none).
using YamlSyntaxHint = std::function<std::string(std::string_view line)>;

/// Parses one YAML document. A syntax error, or nesting deeper than yaml-cpp allows, is an InputError at its line.
YAML::Node parseYaml(const std::string& text, const std::string& source, const YamlSyntaxHint& hint = {});

/// Reads typed values out of one parsed document; every failure names the source, the line and the dotted key.
class YamlReader {
  public:
    explicit YamlReader(std::string source) : source_(std::move(source)) {}

    const std::string& source() const { return source_; }
    [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem) const;

    /// The 1-based line of a node.
    static int lineOf(const YAML::Node& node) { return node.Mark().line + 1; }
    /// "nothing", "a sequence", "a mapping" or the quoted scalar, for messages.
    static std::string kindOf(const YAML::Node& node);

    /// A plain or quoted scalar; a map, a list, a null value or a custom tag (an unquoted leading '!') is an error.
    std::string scalar(const YAML::Node& node, const std::string& key) const;
    /// An unquoted integer in [lo, hi].
    int integer(const YAML::Node& node, const std::string& key, int lo, int hi) const;
    /// An unquoted finite number.
    double number(const YAML::Node& node, const std::string& key) const;
    double probability(const YAML::Node& node, const std::string& key) const;  ///< a number in [0, 1]
    double positive(const YAML::Node& node, const std::string& key) const;     ///< a number > 0
    double nonNegative(const YAML::Node& node, const std::string& key) const;  ///< a number >= 0
    /// Fails with "expected <what>, got ..." unless the node is a sequence.
    void expectSequence(const YAML::Node& node, const std::string& key, const std::string& what) const;

    /// Numbers must be written unquoted: a quoted "12" is a string.
    static bool isPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

  private:
    std::string source_;
};

/// A mapping whose keys are names among `allowed`, each at most once; the entries are looked up by name.
class YamlMap {
  public:
    /// `path` is the mapping's dotted key ("" for the document's top level).
    YamlMap(const YamlReader& reader, const YAML::Node& node, std::string path,
            std::initializer_list<std::string_view> allowed);

    /// The dotted key of entry `name`.
    std::string child(const std::string& name) const { return path_.empty() ? name : path_ + "." + name; }
    bool has(const std::string& name) const { return static_cast<bool>(node_[name]); }
    /// The entry (an invalid node when absent).
    YAML::Node get(const std::string& name) const { return node_[name]; }
    /// The entry; "missing required key" at the mapping's line when absent.
    YAML::Node required(const std::string& name) const;
    int line() const { return YamlReader::lineOf(node_); }

  private:
    const YamlReader& reader_;
    const YAML::Node node_;  // const: looking up a missing key must not add it
    std::string path_;
};

}  // namespace poplar::base
