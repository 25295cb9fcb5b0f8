// The strict YAML reader shared by the file formats: parse errors, checked mappings, typed scalars.

#include <catch2/catch.hpp>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/base/yaml_reader.h"

using Catch::Contains;
using poplar::base::InputError;
using poplar::base::parseYaml;
using poplar::base::YamlMap;
using poplar::base::YamlReader;

namespace {

/// The message of the InputError that `f` throws ("" when it throws none).
template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("parseYaml names the line and column of a syntax error, with an optional hint", "[yaml]") {
    CHECK(errorOf([] { parseYaml("a: 1\nb: [1, 2\n", "f.yaml"); }).rfind("f.yaml:3: YAML syntax error at column", 0) ==
          0);
    const std::string hinted = errorOf([] {
        parseYaml("a: 1\nb: [1, 2\n", "f.yaml",
                  [](std::string_view line) { return "line '" + std::string(line) + "'"; });
    });
    CHECK_THAT(hinted, Contains("(line '')"));  // the error is at the end of the text: an empty line
    CHECK(errorOf([] {
              parseYaml(std::string(600, '[') + std::string(600, ']'), "deep.yaml");
          }).rfind("deep.yaml:1: YAML nested too deeply (", 0) == 0);
    CHECK(parseYaml("x: 2\n", "f.yaml")["x"].Scalar() == "2");
}

TEST_CASE("YamlMap refuses unknown, repeated and missing keys at their lines", "[yaml]") {
    const YamlReader r("f.yaml");
    const YAML::Node root = parseYaml("top:\n  a: 1\n  b: 2\n", "f.yaml");
    const YamlMap top(r, root, "", {"top"});
    const YamlMap m(r, top.required("top"), top.child("top"), {"a", "b", "c"});
    CHECK(m.child("a") == "top.a");
    CHECK(m.has("a"));
    CHECK(!m.has("c"));
    CHECK(!m.get("c"));
    CHECK(m.line() == 2);
    CHECK(errorOf([&] { m.required("c"); }) == "f.yaml:2: top.c: missing required key");
    CHECK(errorOf([&] {
              YamlMap(r, parseYaml("a: 1\nz: 2\n", "f.yaml"), "", {"a", "b"});
          }) == "f.yaml:2: z: unknown key (expected one of: a, b)");
    CHECK(errorOf([&] {
              YamlMap(r, parseYaml("a: 1\nb: 2\na: 3\n", "f.yaml"), "", {"a", "b"});
          }) == "f.yaml:3: a: duplicate key (first on line 1)");
    CHECK(errorOf([&] { YamlMap(r, parseYaml("- 1\n", "f.yaml"), "list", {"a"}); }) ==
          "f.yaml:1: list: expected a mapping, got a sequence");
    CHECK(errorOf([&] { YamlMap(r, parseYaml("[1]: 2\n", "f.yaml"), "", {"a"}); }) ==
          "f.yaml:1: keys must be names, got a sequence");
}

TEST_CASE("YamlReader's scalars: unquoted numbers in range, plain or quoted names", "[yaml]") {
    const YamlReader r("f.yaml");
    const YAML::Node n =
        parseYaml("i: 7\nq: \"7\"\nx: 0.25\nneg: -1\nbig: 2.5\ninf: .inf\nl: [a]\nt: !a b\ns: 'c'\n", "f.yaml");
    CHECK(r.integer(n["i"], "i", 0, 10) == 7);
    CHECK(errorOf([&] { r.integer(n["i"], "i", 0, 5); }) == "f.yaml:1: i: must be between 0 and 5, got 7");
    CHECK(errorOf([&] { r.integer(n["q"], "q", 0, 10); }) == "f.yaml:2: q: expected an integer, got '7'");
    CHECK(errorOf([&] { r.number(n["q"], "q"); }) == "f.yaml:2: q: expected a finite number, got '7'");
    CHECK(errorOf([&] { r.number(n["inf"], "inf"); }) == "f.yaml:6: inf: expected a finite number, got '.inf'");
    CHECK(r.probability(n["x"], "x") == 0.25);
    CHECK(errorOf([&] { r.probability(n["big"], "big"); }) ==
          "f.yaml:5: big: must be a probability in [0, 1], got 2.5");
    CHECK(r.positive(n["big"], "big") == 2.5);
    CHECK(errorOf([&] { r.positive(n["neg"], "neg"); }) == "f.yaml:4: neg: must be positive, got -1");
    CHECK(errorOf([&] { r.nonNegative(n["neg"], "neg"); }) == "f.yaml:4: neg: must not be negative, got -1");
    CHECK(r.scalar(n["s"], "s") == "c");
    CHECK(errorOf([&] { r.scalar(n["l"], "l"); }) == "f.yaml:7: l: expected a single value, not a list");
    CHECK_THAT(errorOf([&] { r.scalar(n["t"], "t"); }), Contains("t: unexpected YAML tag '!a'"));
    CHECK(errorOf([&] { r.expectSequence(n["x"], "x", "a list"); }) == "f.yaml:3: x: expected a list, got '0.25'");
    CHECK(YamlReader::kindOf(n["missing"]) == "nothing");
    CHECK(YamlReader::kindOf(n["l"]) == "a sequence");
    CHECK(YamlReader::kindOf(n) == "a mapping");
}
