#include "pref_options.h"

#include "poplar/base/errors.h"

namespace poplar::cli {

void addPrefOptions(CLI::App& cmd, PrefOptionTexts& options) {
    cmd.add_option(
        "--semantics", options.semantics,
        "For a preference specification: AE, EA, AA, MaxAE, MaxEA or MaxAA (default: the file's, else MaxAE)");
    cmd.add_option("--complete", options.complete,
                   "For a preference specification: none, incomparable or minimal (default: the file's, else minimal)");
    cmd.add_option("--alphabet", options.alphabet,
                   "For a preference specification: powerset, singletons or labels as in a trace, e.g. "
                   "\";tulip;daisy\" (default: the file's, else powerset)");
}

planner::PrefOptions parsePrefOptions(const PrefOptionTexts& o) {
    planner::PrefOptions out;
    if (!o.semantics.empty()) out.semantics = planner::parseSemantics(o.semantics, {"", 0, "--semantics"});
    if (!o.complete.empty()) out.complete = planner::parseCompleteness(o.complete, {"", 0, "--complete"});
    if (!o.alphabet.empty()) {
        const base::SourceLocation where{"", 0, "--alphabet"};
        if (o.alphabet.find_first_of(";,") == std::string::npos)
            out.alphabet = planner::Alphabet::fromName(o.alphabet, where);
        else
            out.alphabet = planner::Alphabet::explicitLabels(planner::splitTrace(o.alphabet, where));
    }
    return out;
}

}  // namespace poplar::cli
