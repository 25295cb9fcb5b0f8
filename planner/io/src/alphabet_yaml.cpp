#include "alphabet_yaml.h"

namespace poplar::planner {

Alphabet readAlphabet(const base::YamlReader& reader, const YAML::Node& node, const std::string& key) {
    if (node.IsScalar())
        return Alphabet::fromName(reader.scalar(node, key),
                                  base::SourceLocation{reader.source(), reader.lineOf(node), key});
    reader.expectSequence(node, key, "powerset, singletons or a list of labels such as [[tulip], [], [daisy]]");
    std::vector<std::vector<std::string>> labels;
    std::vector<int> lines;
    for (std::size_t k = 0; k < node.size(); ++k) {
        const std::string at = key + "[" + std::to_string(k) + "]";
        reader.expectSequence(node[k], at, "a label: a list of propositions such as [tulip] or []");
        auto& names = labels.emplace_back();
        for (const YAML::Node& name : node[k]) names.push_back(reader.scalar(name, at));
        lines.push_back(reader.lineOf(node[k]));
    }
    return Alphabet::explicitLabels(std::move(labels), std::move(lines));
}

}  // namespace poplar::planner
