#include "poplar/prefs/pref_spec.h"

namespace poplar::planner {

const char* completenessName(Completeness c) {
    switch (c) {
        case Completeness::kNone:
            return "none";
        case Completeness::kIncomparable:
            return "incomparable";
        case Completeness::kMinimal:
            break;
    }
    return "minimal";
}

Completeness parseCompleteness(std::string_view name, const base::SourceLocation& where) {
    for (Completeness c : {Completeness::kNone, Completeness::kIncomparable, Completeness::kMinimal})
        if (name == completenessName(c)) return c;
    throw base::InputError(where,
                           "unknown completeness '" + std::string(name) + "'; expected none, incomparable or minimal");
}

void applyOptions(PrefSpec& spec, const PrefOptions& options) {
    if (options.semantics) {
        spec.semantics = *options.semantics;
        spec.semanticsLine = 0;
    }
    if (options.complete) {
        spec.complete = *options.complete;
        spec.completeLine = 0;
    }
    if (options.alphabet) {
        spec.alphabet = *options.alphabet;
        spec.alphabetLine = 0;
    }
}

}  // namespace poplar::planner
