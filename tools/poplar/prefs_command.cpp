// poplar prefs: compiles a preference specification (.prefs.yaml or .prefltlf) to a PDFA and writes DIR/pdfa.yaml,
// DIR/pdfa.dot, DIR/preferences.dot and DIR/prefs.json; or runs traces through it (docs/preferences.md, "The prefs
// command").

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "output_dir.h"
#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"
#include "poplar/io/dot.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/preferences.h"
#include "poplar/io/prefs_json.h"
#include "poplar/prefs/trace_run.h"
#include "pref_options.h"

namespace poplar::cli {

namespace {

struct PrefsCommandOptions {
    std::string spec;
    PrefOptionTexts prefs;
    std::string out;
    std::vector<std::string> traces;
    bool json = false;
};

struct RunTrace {
    std::string text;
    planner::TraceVerdict verdict;
};

std::string joined(const std::vector<std::string>& items, const char* separator) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
    return out;
}

std::string outcomesText(const std::vector<std::vector<std::string>>& outcomes) {
    std::vector<std::string> sets;
    for (const auto& o : outcomes) sets.push_back("{" + joined(o, ", ") + "}");
    return joined(sets, " ");
}

void printSummary(const planner::PrefSpec& spec, const planner::CompiledPrefs& c) {
    std::printf("%s: %zu formulas over %s; alphabet %s (%zu labels), semantics %s, complete %s\n", spec.source.c_str(),
                spec.formulas.size(), joined(c.propositions, ", ").c_str(), spec.alphabet.name().c_str(),
                c.labels.size(), planner::semanticsName(spec.semantics), planner::completenessName(spec.complete));
    std::printf("\n%-12s %10s  %s\n", "formula", "DFA states", "text");
    for (const planner::CompiledFormula& f : c.formulas)
        std::printf("%-12s %10u  %s\n", f.name.c_str(), f.dfa.numStates(), f.text.c_str());
    for (const std::string& note : c.notes) std::printf("note: %s\n", note.c_str());
    const planner::PdfaSpec& s = c.pdfa.spec();
    std::printf("\nPDFA: %u states (%zu product states before minimisation), %u classes\n", c.pdfa.numStates(),
                c.productStates, c.pdfa.numClasses());
    std::printf("%-16s %-16s %s\n", "class", "states", "outcomes");
    for (std::uint32_t k = 0; k < c.pdfa.numClasses(); ++k) {
        std::vector<std::string> states;
        for (std::uint32_t q : s.classStates[k]) states.push_back(s.states[q]);
        std::printf("%-16s %-16s %s\n", s.classNames[k].c_str(), joined(states, ",").c_str(),
                    outcomesText(s.classOutcomes[k]).c_str());
    }
    std::vector<std::string> order;
    for (auto [a, b] : s.better) order.push_back(s.classNames[a] + " > " + s.classNames[b]);
    std::printf("order: %s\n", order.empty() ? "(none)" : joined(order, ", ").c_str());
    const planner::PrefsTimings& t = c.timings;
    std::printf("compiled in %.3f ms (formulas %.3f, product %.3f, classes %.3f, minimise %.3f)\n",
                1e3 * (t.formulas + t.product + t.classes + t.minimise), 1e3 * t.formulas, 1e3 * t.product,
                1e3 * t.classes, 1e3 * t.minimise);
}

void writeOutputs(const std::filesystem::path& dir, const planner::PrefSpec& spec, const planner::CompiledPrefs& c) {
    const std::string comment = "Compiled by poplar prefs from " + spec.source + " (semantics " +
                                planner::semanticsName(spec.semantics) + ", complete " +
                                planner::completenessName(spec.complete) + ", alphabet " + spec.alphabet.name() + ").";
    prepareOutputDir(dir);
    base::writeFileAtomically(dir / "pdfa.yaml", planner::pdfaToYaml(c.pdfa, comment));
    base::writeFileAtomically(dir / "pdfa.dot", planner::pdfaToDot(c.pdfa));
    base::writeFileAtomically(dir / "preferences.dot", planner::preferenceGraphToDot(c.pdfa));
    base::writeFileAtomically(dir / "prefs.json", planner::prefsToJson(spec, c).dump(2) + "\n");
}

void run(const PrefsCommandOptions& o) {
    if (o.out.empty() && o.traces.empty())
        throw base::InputError("give --out DIR (where to write the PDFA) or --trace T (traces to classify)");
    if (o.json && o.traces.empty()) throw base::InputError("--json prints the --trace verdicts; give --trace");
    const planner::PrefOptions options = parsePrefOptions(o.prefs);
    if (!o.out.empty()) checkOutputDir(o.out);
    const planner::PrefSpec spec = planner::loadPrefSpec(o.spec, options);
    const planner::CompiledPrefs compiled = planner::compilePrefs(spec);
    std::vector<RunTrace> traces;  // all of them checked before anything is written
    for (const std::string& text : o.traces) {
        const base::SourceLocation where{"", 0, "--trace \"" + text + "\""};
        traces.push_back(
            {text, planner::runTrace(compiled, planner::parseTrace(text, compiled.propositions, where), where)});
    }
    if (!o.out.empty()) writeOutputs(o.out, spec, compiled);
    if (!o.json) {
        printSummary(spec, compiled);
        if (!o.out.empty())
            std::printf("\nwrote pdfa.yaml, pdfa.dot, preferences.dot and prefs.json in %s\n", o.out.c_str());
    }
    if (!o.json && !traces.empty()) std::printf("\n%-24s %-24s %s\n", "trace", "class", "formulas");
    for (const RunTrace& t : traces) {
        if (o.json) {
            std::printf("%s\n", planner::traceToJson(t.text, compiled, t.verdict).dump().c_str());
            continue;
        }
        std::vector<std::string> names;
        for (std::uint32_t f : t.verdict.formulas) names.push_back(compiled.formulas[f].name);
        std::printf("%-24s %-24s %s\n", ("\"" + t.text + "\"").c_str(),
                    compiled.pdfa.classNames()[t.verdict.pdfaClass].c_str(),
                    names.empty() ? "(none)" : joined(names, ", ").c_str());
    }
}

}  // namespace

void registerPrefs(CLI::App& app, const GlobalOptions& /*global*/) {
    auto options = std::make_shared<PrefsCommandOptions>();
    CLI::App* cmd = app.add_subcommand("prefs", "Compile LTLf preferences (.prefs.yaml, .prefltlf) to a PDFA");
    cmd->add_option("spec", options->spec, "Preference specification (.prefs.yaml or .prefltlf)")->required();
    addPrefOptions(*cmd, options->prefs);
    cmd->add_option("--out", options->out,
                    "Output folder for pdfa.yaml, pdfa.dot, preferences.dot and prefs.json (needed without --trace)");
    cmd->add_option("--trace", options->traces,
                    "A trace to classify: labels separated by ';', each its propositions separated by ',' "
                    "(\"tulip;;daisy,orchid\"); repeatable")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_flag("--json", options->json, "Print each --trace verdict as one JSON object per line");
    cmd->callback([options] { run(*options); });
}

}  // namespace poplar::cli
