#include "poplar/prefs/progression.h"

#include <algorithm>
#include <iterator>
#include <unordered_map>

#include "poplar/prefs/limits.h"

namespace poplar::planner {

namespace {

/// What remains of a formula after one label: `end` if the trace ends here, `next` from the next step on.
struct Remainder {
    bool end = false;
    FormulaId next = FormulaStore::kFalse;
};

/// A formula in disjunctive normal form: a set of terms, each a sorted set of atoms (formulas that are neither
/// constants nor conjunctions or disjunctions).
using Dnf = std::vector<std::vector<FormulaId>>;

class Progression {
  public:
    Progression(FormulaStore& store, const base::SourceLocation& where) : store_(store), where_(where) {}

    /// f in disjunctive normal form without contradictory or subsumed terms, rebuilt as a formula. Over the
    /// finitely many atoms of a formula's progression there are finitely many such forms, so the DFA is finite
    /// (the store's flattening alone lets conjunctions and disjunctions nest ever deeper).
    FormulaId normalize(FormulaId f) {
        std::vector<FormulaId> terms;
        for (const auto& term : dnf(f)) terms.push_back(store_.conj(term));
        return store_.disj(terms);
    }

    Remainder step(FormulaId f, Symbol label) {
        const std::uint64_t key = (std::uint64_t{f} << 32) | label;
        if (auto it = memo_.find(key); it != memo_.end()) return it->second;
        const Remainder r = compute(f, label);
        memo_.emplace(key, r);
        return r;
    }

    /// The convention for the empty trace (see progression.h).
    bool emptyValue(FormulaId f) {
        if (auto it = empty_.find(f); it != empty_.end()) return it->second;
        bool value = false;
        switch (store_.op(f)) {
            case LtlfOp::kTrue:
            case LtlfOp::kNotProp:
            case LtlfOp::kWeakNext:
            case LtlfOp::kRelease:
                value = true;
                break;
            case LtlfOp::kFalse:
            case LtlfOp::kProp:
            case LtlfOp::kNext:
            case LtlfOp::kUntil:
                break;
            case LtlfOp::kAnd:
            case LtlfOp::kOr: {
                const bool isAnd = store_.op(f) == LtlfOp::kAnd;
                value = isAnd;
                for (FormulaId a : operandsOf(f)) {
                    if (emptyValue(a) != isAnd) {
                        value = !isAnd;
                        break;
                    }
                }
                break;
            }
        }
        empty_.emplace(f, value);
        return value;
    }

  private:
    const Dnf& dnf(FormulaId f) {
        if (auto it = dnf_.find(f); it != dnf_.end()) return it->second;
        Dnf out;
        switch (store_.op(f)) {
            case LtlfOp::kFalse:
                break;
            case LtlfOp::kTrue:
                out.emplace_back();
                break;
            case LtlfOp::kOr:
                for (FormulaId a : operandsOf(f)) {
                    const Dnf& d = dnf(a);
                    out.insert(out.end(), d.begin(), d.end());
                }
                break;
            case LtlfOp::kAnd:
                out.emplace_back();
                for (FormulaId a : operandsOf(f)) {
                    const Dnf right = dnf(a);  // a copy: dnf() may grow dnf_
                    Dnf product;
                    for (const auto& x : out)
                        for (const auto& y : right) {
                            std::vector<FormulaId> term;
                            std::set_union(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(term));
                            if (!contradictory(term)) product.push_back(std::move(term));
                        }
                    out = reduce(std::move(product));
                }
                break;
            default:
                out.push_back({f});
                break;
        }
        return dnf_.emplace(f, reduce(std::move(out))).first->second;
    }

    // A term holding a proposition and its negation.
    bool contradictory(const std::vector<FormulaId>& term) {
        for (FormulaId a : term)
            if (store_.op(a) == LtlfOp::kProp && std::binary_search(term.begin(), term.end(), store_.negate(a)))
                return true;
        return false;
    }

    // Sorted, without repeated or subsumed terms (a term that contains another is implied by it).
    Dnf reduce(Dnf terms) {
        std::sort(terms.begin(), terms.end(),
                  [](const auto& x, const auto& y) { return x.size() != y.size() ? x.size() < y.size() : x < y; });
        terms.erase(std::unique(terms.begin(), terms.end()), terms.end());
        Dnf kept;
        for (auto& t : terms) {
            const bool subsumed = std::any_of(kept.begin(), kept.end(), [&](const auto& k) {
                return std::includes(t.begin(), t.end(), k.begin(), k.end());
            });
            if (!subsumed) kept.push_back(std::move(t));
        }
        if (kept.size() > kMaxStateDisjuncts)
            throw base::LimitError(where_, "a state of the formula's progression DFA has more than " +
                                               std::to_string(kMaxStateDisjuncts) + " disjuncts");
        return kept;
    }

    // A copy of f's operands: building formulas may grow the store and move its operand array.
    std::vector<FormulaId> operandsOf(FormulaId f) const {
        const auto ops = store_.operands(f);
        return {ops.begin(), ops.end()};
    }

    Remainder compute(FormulaId f, Symbol label) {
        switch (store_.op(f)) {
            case LtlfOp::kFalse:
                return {false, FormulaStore::kFalse};
            case LtlfOp::kTrue:
                return {true, FormulaStore::kTrue};
            case LtlfOp::kProp:
            case LtlfOp::kNotProp: {
                const bool holds = ((label >> store_.propIndex(f)) & 1u) != (store_.op(f) == LtlfOp::kNotProp);
                return {holds, store_.constant(holds)};
            }
            case LtlfOp::kNext:
                return {false, store_.operands(f)[0]};
            case LtlfOp::kWeakNext:
                return {true, store_.operands(f)[0]};
            case LtlfOp::kAnd:
            case LtlfOp::kOr: {
                const bool isAnd = store_.op(f) == LtlfOp::kAnd;
                bool end = isAnd;
                std::vector<FormulaId> nexts;
                for (FormulaId a : operandsOf(f)) {
                    const Remainder r = step(a, label);
                    end = isAnd ? end && r.end : end || r.end;
                    nexts.push_back(r.next);
                }
                return {end, isAnd ? store_.conj(nexts) : store_.disj(nexts)};
            }
            case LtlfOp::kUntil:
            case LtlfOp::kRelease: {
                const std::vector<FormulaId> ab = operandsOf(f);
                const Remainder a = step(ab[0], label);
                const Remainder b = step(ab[1], label);
                if (store_.op(f) == LtlfOp::kUntil) return {b.end, store_.disj(b.next, store_.conj(a.next, f))};
                return {b.end, store_.conj(b.next, store_.disj(a.next, f))};
            }
        }
        POPLAR_ASSERT(false, "unknown LTLf operator");
        return {};
    }

    FormulaStore& store_;
    const base::SourceLocation& where_;
    std::unordered_map<std::uint64_t, Remainder> memo_;
    std::unordered_map<FormulaId, Dnf> dnf_;
    std::unordered_map<FormulaId, bool> empty_;
};

}  // namespace

Dfa ltlfToDfa(FormulaStore& store, FormulaId f, std::span<const Symbol> labels, const base::SourceLocation& where) {
    Progression progression(store, where);
    Dfa dfa;
    dfa.numLabels = static_cast<std::uint32_t>(labels.size());
    // States are pairs (end, next), keyed as next * 2 + end.
    std::vector<std::uint64_t> states;
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    auto stateOf = [&](bool end, FormulaId next) {
        const std::uint64_t key = (std::uint64_t{next} << 1) | (end ? 1u : 0u);
        auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(states.size()));
        if (inserted) {
            if (states.size() == kMaxFormulaDfaStates)
                throw base::LimitError(
                    where, "the formula's progression DFA exceeds " + std::to_string(kMaxFormulaDfaStates) + " states");
            states.push_back(key);
        }
        return it->second;
    };
    stateOf(progression.emptyValue(f), progression.normalize(f));
    for (std::size_t i = 0; i < states.size(); ++i) {
        const auto formula = static_cast<FormulaId>(states[i] >> 1);
        dfa.output.push_back(static_cast<std::uint32_t>(states[i] & 1u));
        for (Symbol label : labels) {
            const Remainder r = progression.step(formula, label);
            dfa.next.push_back(stateOf(r.end, progression.normalize(r.next)));
        }
    }
    return minimizeDfa(dfa).dfa;
}

}  // namespace poplar::planner
