#include "poplar/prefs/trace_run.h"

#include <algorithm>

namespace poplar::planner {

TraceVerdict runTrace(const CompiledPrefs& compiled, std::span<const Symbol> trace, const base::SourceLocation& where) {
    POPLAR_ASSERT(!trace.empty(), "traces are non-empty");
    std::vector<std::uint32_t> word;  // label indices into the alphabet
    for (std::size_t k = 0; k < trace.size(); ++k) {
        const auto it = std::find(compiled.labels.begin(), compiled.labels.end(), trace[k]);
        if (it == compiled.labels.end())
            throw base::InputError(where, "label " + std::to_string(k + 1) + " " +
                                              formatLabel(trace[k], compiled.propositions) + " is not in the alphabet");
        word.push_back(static_cast<std::uint32_t>(it - compiled.labels.begin()));
    }
    TraceVerdict verdict;
    for (std::uint32_t f = 0; f < compiled.formulas.size(); ++f) {
        const Dfa& dfa = compiled.formulas[f].dfa;
        if (dfa.output[dfa.run(word)] != 0) verdict.formulas.push_back(f);
    }
    std::uint32_t q = compiled.pdfa.initial();
    for (Symbol l : trace) q = compiled.pdfa.next(q, l);
    verdict.pdfaClass = compiled.pdfa.classOf(q);
    return verdict;
}

}  // namespace poplar::planner
