#pragma once
/// \file
/// LTLf formula -> minimal DFA by progression (docs/preferences.md, "Construction").
///
/// After reading a label, what remains of a formula is a pair (e, g): the trace satisfies it when it ends here and
/// e holds, or goes on and g holds from the next step. Progression computes that pair from the formula and the
/// label: p gives (p holds, true or false), X a gives (false, a), WX a gives (true, a), a U b gives
/// (e_b, g_b | (g_a & a U b)), a R b gives (e_b, g_b & (g_a | a R b)), and & and | combine both parts. The DFA's
/// states are the pairs met breadth-first from (empty(f), f), with output e; `empty` is the convention for the
/// empty trace (propositions false, their negations true, X and U false, WX and R true), which matters for nothing
/// but the initial state before the first label. The g of a pair is kept in disjunctive normal form over its
/// temporal atoms, without contradictory or subsumed terms; over the finitely many atoms of one formula there are
/// finitely many such forms, so the pairs are finitely many. The DFA is then minimised.

#include <span>

#include "poplar/base/errors.h"
#include "poplar/prefs/alphabet.h"
#include "poplar/prefs/dfa.h"
#include "poplar/prefs/ltlf.h"

namespace poplar::planner {

/// The minimal DFA of `f` over `labels` (output 1 = the trace read so far satisfies f). More than
/// kMaxFormulaDfaStates progression states, or a state of more than kMaxStateDisjuncts disjuncts, is a LimitError
/// at `where`.
Dfa ltlfToDfa(FormulaStore& store, FormulaId f, std::span<const Symbol> labels, const base::SourceLocation& where);

}  // namespace poplar::planner
