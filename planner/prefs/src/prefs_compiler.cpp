#include "poplar/prefs/prefs_compiler.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <numeric>
#include <tuple>

#include "poplar/prefs/dfa_product.h"
#include "poplar/prefs/limits.h"
#include "poplar/prefs/ltlf_parser.h"
#include "poplar/prefs/outcome_classes.h"
#include "poplar/prefs/pdfa_assembly.h"
#include "poplar/prefs/progression.h"

namespace poplar::planner {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point& start) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - start).count();
    start = now;
    return s;
}

int lineAt(const std::vector<int>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; }

/// The declared propositions must be distinct identifiers of formulas, and at most kMaxPrefPropositions.
void checkPropositions(const PrefSpec& spec) {
    const auto& props = spec.propositions;
    auto at = [&](std::size_t i) {
        return base::SourceLocation{spec.source, lineAt(spec.propositionLines, i), "propositions"};
    };
    if (props.size() > kMaxPrefPropositions)
        throw base::LimitError(at(kMaxPrefPropositions),
                               std::to_string(props.size()) + " propositions; at most " +
                                   std::to_string(kMaxPrefPropositions) +
                                   " are supported (every formula DFA reads all 2^|AP| labels)");
    for (std::size_t i = 0; i < props.size(); ++i) {
        if (!isLtlfProposition(props[i]))
            throw base::InputError(at(i),
                                   "'" + props[i] +
                                       "' is not a proposition name ([a-z_][A-Za-z0-9_]*, other than true, false "
                                       "and last)");
        for (std::size_t j = 0; j < i; ++j)
            if (props[j] == props[i]) throw base::InputError(at(i), "proposition '" + props[i] + "' is listed twice");
    }
}

void checkFormulas(const PrefSpec& spec) {
    const auto& fs = spec.formulas;
    if (fs.empty())
        throw base::InputError(base::SourceLocation{spec.source, 0, "formulas"}, "the specification has no formulas");
    if (fs.size() > kMaxPrefFormulas)
        throw base::LimitError(
            base::SourceLocation{spec.source, fs[kMaxPrefFormulas].line, "formulas"},
            std::to_string(fs.size()) + " formulas; at most " + std::to_string(kMaxPrefFormulas) + " are supported");
    for (std::size_t i = 0; i < fs.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (fs[j].name == fs[i].name)
                throw base::InputError(base::SourceLocation{spec.source, fs[i].line, "formulas"},
                                       "formula name '" + fs[i].name + "' is used twice");
}

/// "completion", or "completion_2", ... when a formula has that name.
std::string completionName(const std::vector<CompiledFormula>& formulas) {
    for (int k = 1;; ++k) {
        const std::string name = k == 1 ? "completion" : "completion_" + std::to_string(k);
        if (std::none_of(formulas.begin(), formulas.end(), [&](const auto& f) { return f.name == name; })) return name;
    }
}

std::string lineSuffix(int line) { return line > 0 ? " (line " + std::to_string(line) + ")" : ""; }

/// A class's first outcome as its formulas' indices, the smallest in lexicographic order: ties of rank follow the
/// specification's formula order (the garden's p2 before p3).
std::vector<std::uint32_t> firstOutcome(const std::vector<std::uint64_t>& outcomes) {
    std::vector<std::uint32_t> best;
    for (std::size_t k = 0; k < outcomes.size(); ++k) {
        std::vector<std::uint32_t> formulas;
        for (std::uint32_t f = 0; f < 64; ++f)
            if ((outcomes[k] >> f) & 1u) formulas.push_back(f);
        if (k == 0 || formulas < best) best = std::move(formulas);
    }
    return best;
}

/// The classes ordered best first: by the length of the longest chain of better classes above them, then by
/// their first outcome (firstOutcome), then by their first state in the minimised DFA. Returns new index per class.
std::vector<std::uint32_t> rankClasses(const OutcomeClasses& classes, const GoalOrder& order, Semantics semantics,
                                       const Dfa& dfa) {
    const std::uint32_t m = classes.numClasses();
    std::vector<std::uint32_t> depth(m, UINT32_MAX), first(m, UINT32_MAX);
    std::function<std::uint32_t(std::uint32_t)> depthOf = [&](std::uint32_t c) {
        if (depth[c] != UINT32_MAX) return depth[c];
        std::uint32_t d = 0;
        for (std::uint32_t a = 0; a < m; ++a)
            if (classBetter(classes, order, semantics, a, c)) d = std::max(d, depthOf(a) + 1);
        return depth[c] = d;
    };
    for (std::uint32_t q = dfa.numStates(); q-- > 0;) first[dfa.output[q]] = q;
    std::vector<std::vector<std::uint32_t>> outcome;
    for (std::uint32_t c = 0; c < m; ++c) depthOf(c);
    for (std::uint32_t c = 0; c < m; ++c) outcome.push_back(firstOutcome(classes.outcomes[c]));
    std::vector<std::uint32_t> byRank(m);
    std::iota(byRank.begin(), byRank.end(), 0);
    std::sort(byRank.begin(), byRank.end(), [&](std::uint32_t a, std::uint32_t b) {
        return std::tie(depth[a], outcome[a], first[a]) < std::tie(depth[b], outcome[b], first[b]);
    });
    std::vector<std::uint32_t> newIndex(m);
    for (std::uint32_t r = 0; r < m; ++r) newIndex[byRank[r]] = r;
    return newIndex;
}

}  // namespace

CompiledPrefs compilePrefs(const PrefSpec& spec) {
    auto clock = Clock::now();
    PrefsTimings timings;
    checkFormulas(spec);
    std::vector<std::string> propositions = spec.propositions;
    if (!spec.propositionsFromFormulas) checkPropositions(spec);

    // Parse every formula first (a .prefltlf file's propositions are those that occur), then build the DFAs.
    FormulaStore store;
    std::vector<FormulaId> roots;
    for (const PrefFormula& f : spec.formulas)
        roots.push_back(
            parseLtlf(f.text, store, propositions,
                      spec.propositionsFromFormulas ? UnknownPropositions::kAdd : UnknownPropositions::kReject,
                      FormulaSource{base::SourceLocation{spec.source, f.line, f.key}, f.column}));
    const std::vector<Symbol> labels =
        spec.alphabet.labels(propositions, base::SourceLocation{spec.source, spec.alphabetLine, "alphabet"});
    std::vector<CompiledFormula> formulas;
    std::vector<std::string> notes;
    for (std::size_t i = 0; i < spec.formulas.size(); ++i) {
        const PrefFormula& f = spec.formulas[i];
        CompiledFormula c{f.name,
                          f.text,
                          f.line,
                          ltlfToDfa(store, roots[i], labels, base::SourceLocation{spec.source, f.line, f.key}),
                          static_cast<std::uint32_t>(i),
                          false};
        for (std::uint32_t j = 0; j < i && c.sameAs == i; ++j)
            if (formulas[j].sameAs == j && sameOnNonEmptyWords(formulas[j].dfa, c.dfa)) {
                c.sameAs = j;
                notes.push_back(f.name + lineSuffix(f.line) + " has the same language as " + formulas[j].name +
                                lineSuffix(formulas[j].line) + "; merged into " + formulas[j].name);
            }
        formulas.push_back(std::move(c));
    }
    auto namesAndRepresentatives = [&](std::vector<std::string>& names, std::vector<std::uint32_t>& sameAs) {
        names.clear();
        sameAs.clear();
        for (const CompiledFormula& f : formulas) {
            names.push_back(f.name);
            sameAs.push_back(f.sameAs);
        }
    };
    std::vector<std::string> names;
    std::vector<std::uint32_t> sameAs;
    namesAndRepresentatives(names, sameAs);
    std::vector<PrefStatement> statements = spec.preferences;
    GoalOrder order = buildGoalOrder(names, sameAs, statements, spec.source);
    timings.formulas = secondsSince(clock);

    // The product of the distinct formulas' DFAs; outcomes as sets over all formulas (merged ones left out).
    std::vector<const Dfa*> distinct;
    std::vector<std::uint32_t> formulaOf;  // product bit -> formula
    for (std::uint32_t i = 0; i < formulas.size(); ++i)
        if (formulas[i].sameAs == i) {
            distinct.push_back(&formulas[i].dfa);
            formulaOf.push_back(i);
        }
    DfaProduct product = productOf(distinct, base::SourceLocation{spec.source, 0, ""});
    for (std::uint64_t& set : product.satisfied) {
        std::uint64_t out = 0;
        for (std::size_t b = 0; b < formulaOf.size(); ++b)
            if ((set >> b) & 1u) out |= std::uint64_t{1} << formulaOf[b];
        set = out;
    }
    timings.product = secondsSince(clock);

    // Completeness: a non-empty word whose state satisfies no formula.
    const std::vector<std::uint32_t> uncovered = product.wordSatisfyingNone();
    if (!uncovered.empty()) {
        std::vector<Symbol> trace;
        for (std::uint32_t k : uncovered) trace.push_back(labels[k]);
        std::string shown;
        for (Symbol l : trace) shown += (shown.empty() ? "" : " ") + formatLabel(l, propositions);
        std::string disjunction;
        for (std::uint32_t i : formulaOf) disjunction += (disjunction.empty() ? "" : " | ") + formulas[i].name;
        const std::string completion = "!(" + disjunction + ")";
        if (spec.complete == Completeness::kNone)
            throw base::InputError(base::SourceLocation{spec.source, spec.completeLine, "complete"},
                                   "the formulas do not cover every trace: the trace " + shown + " (--trace \"" +
                                       formatTrace(trace, propositions) +
                                       "\") satisfies none of them; add a formula, or use complete: minimal or "
                                       "incomparable to add the completion formula " +
                                       completion);
        const auto c = static_cast<std::uint32_t>(formulas.size());
        Dfa none{product.numLabels, product.next, {}};
        for (std::uint64_t set : product.satisfied) none.output.push_back(set == 0 ? 1 : 0);
        formulas.push_back({completionName(formulas), completion, 0, minimizeDfa(none).dfa, c, true});
        for (std::uint64_t& set : product.satisfied)
            if (set == 0) set = std::uint64_t{1} << c;
        if (spec.complete == Completeness::kMinimal)
            for (std::uint32_t i : formulaOf) statements.push_back({PrefOp::kStrict, i, c, 0});
        notes.push_back(
            "the formulas do not cover every trace (e.g. " + shown + "): added " + formulas[c].name + " = " +
            completion +
            (spec.complete == Completeness::kMinimal ? ", below every formula" : ", incomparable with every formula"));
        namesAndRepresentatives(names, sameAs);
        order = buildGoalOrder(names, sameAs, statements, spec.source);
    }

    OutcomeClasses classes =
        classifyOutcomes(product.satisfied, product.initialEntered, product.step(0, 0), order, spec.semantics);
    if (classes.numClasses() > kMaxClasses)
        throw base::LimitError(base::SourceLocation{spec.source, spec.semanticsLine, "semantics"},
                               std::to_string(classes.numClasses()) + " outcome classes under " +
                                   semanticsName(spec.semantics) + "; a PDFA holds at most " +
                                   std::to_string(kMaxClasses));
    timings.classes = secondsSince(clock);

    MinimizedDfa minimal = minimizeDfa(Dfa{product.numLabels, product.next, classes.classOf});
    const std::vector<std::uint32_t> newIndex = rankClasses(classes, order, spec.semantics, minimal.dfa);
    renumberClasses(classes, newIndex);
    for (std::uint32_t& c : minimal.dfa.output) c = newIndex[c];
    std::vector<std::string> classNames;
    for (std::uint32_t c = 0; c < classes.numClasses(); ++c) classNames.push_back(className(classes, c, order, names));
    PdfaSpec pdfa = assemblePdfa(minimal.dfa, labels, propositions, std::move(classNames),
                                 coveringPairs(classes, order, spec.semantics), spec.source);
    for (const auto& outcomes : classes.outcomes) {
        auto& named = pdfa.classOutcomes.emplace_back();
        for (std::uint64_t set : outcomes) {
            auto& outcome = named.emplace_back();
            for (std::size_t f = 0; f < formulas.size(); ++f)
                if ((set >> f) & 1u) outcome.push_back(formulas[f].name);
        }
    }
    CompiledPrefs out{Pdfa(std::move(pdfa)), std::move(propositions), labels, std::move(formulas),
                      std::move(notes),      product.numStates(),     timings};
    out.timings.minimise = secondsSince(clock);
    return out;
}

}  // namespace poplar::planner
