#include "poplar/io/prefs_json.h"

#include <string>
#include <vector>

namespace poplar::planner {

namespace {

using Json = nlohmann::ordered_json;

Json labelNames(Symbol label, const std::vector<std::string>& propositions) {
    Json names = Json::array();
    for (std::size_t i = 0; i < propositions.size(); ++i)
        if ((label >> i) & 1u) names.push_back(propositions[i]);
    return names;
}

Json formulasJson(const CompiledPrefs& c) {
    Json out = Json::array();
    for (const CompiledFormula& f : c.formulas)
        out.push_back({{"name", f.name},
                       {"text", f.text},
                       {"line", f.line},
                       {"dfa_states", f.dfa.numStates()},
                       {"same_as", c.formulas[f.sameAs].name},
                       {"completion", f.completion}});
    return out;
}

Json classesJson(const Pdfa& pdfa) {
    const PdfaSpec& s = pdfa.spec();
    Json out = Json::array();
    for (std::uint32_t c = 0; c < pdfa.numClasses(); ++c) {
        Json states = Json::array();
        for (std::uint32_t q : s.classStates[c]) states.push_back(s.states[q]);
        out.push_back({{"name", s.classNames[c]},
                       {"states", states},
                       {"outcomes", c < s.classOutcomes.size() ? Json(s.classOutcomes[c]) : Json::array()}});
    }
    return out;
}

}  // namespace

Json prefsToJson(const PrefSpec& spec, const CompiledPrefs& c) {
    Json alphabet = Json::array();
    for (Symbol l : c.labels) alphabet.push_back(labelNames(l, c.propositions));
    Json preferences = Json::array();
    for (const PrefStatement& p : spec.preferences)
        preferences.push_back({{"left", spec.formulas[p.left].name},
                               {"op", prefOpText(p.op)},
                               {"right", spec.formulas[p.right].name},
                               {"line", p.line}});
    Json better = Json::array();
    for (auto [a, b] : c.pdfa.spec().better) better.push_back({c.pdfa.classNames()[a], c.pdfa.classNames()[b]});
    const PrefsTimings& t = c.timings;
    return {{"source", spec.source},
            {"propositions", c.propositions},
            {"semantics", semanticsName(spec.semantics)},
            {"complete", completenessName(spec.complete)},
            {"alphabet", {{"kind", spec.alphabet.name()}, {"labels", alphabet}}},
            {"formulas", formulasJson(c)},
            {"preferences", preferences},
            {"pdfa",
             {{"states", c.pdfa.numStates()}, {"classes", c.pdfa.numClasses()}, {"product_states", c.productStates}}},
            {"classes", classesJson(c.pdfa)},
            {"better", better},
            {"notes", c.notes},
            {"timings_seconds",
             {{"formulas", t.formulas},
              {"product", t.product},
              {"classes", t.classes},
              {"minimise", t.minimise},
              {"total", t.formulas + t.product + t.classes + t.minimise}}}};
}

Json traceToJson(std::string_view trace, const CompiledPrefs& c, const TraceVerdict& verdict) {
    Json formulas = Json::array();
    for (std::uint32_t f : verdict.formulas) formulas.push_back(c.formulas[f].name);
    return {{"trace", trace}, {"formulas", formulas}, {"class", c.pdfa.classNames()[verdict.pdfaClass]}};
}

}  // namespace poplar::planner
