#include "sweep_core.h"

#include <algorithm>
#include <memory>

#include "poplar/base/errors.h"

namespace poplar::planner::detail {

namespace {

/// Ranges of one level of the implicit product handed to the threads (fixed, so the core does not depend on
/// the number of threads).
constexpr std::size_t kChunksPerLevel = 64;

/// Core states with their rows, built by one visitor and appended to the core in order. A core state's slot is
/// its index in the chunk until the chunk is appended; entries name their successors' final slots (successors
/// are settled before the states that lead to them).
struct CoreChunk {
    std::vector<StateId> states;
    std::vector<std::uint32_t> groupStart{0};
    std::vector<RowId> productRow;
    std::vector<std::uint32_t> entryStart{0};
    std::vector<std::uint32_t> column;
    std::vector<double> prob;
    std::vector<std::uint32_t> massStart{0};
    std::vector<std::uint32_t> massClass;
    std::vector<double> mass;

    /// Empties the chunk and keeps its buffers.
    void clear() {
        for (auto* v : {&states, &productRow, &column, &massClass}) v->clear();
        for (auto* v : {&groupStart, &entryStart, &massStart}) v->assign(1, 0);
        prob.clear();
        mass.clear();
    }
};

/// What the visitors share, per product state: fixed or not, a fixed state's class distribution, the choices.
struct CoreState {
    /// fixed[x]: x is not fixed; fixed with a distribution over several classes; otherwise the class it ends in.
    static constexpr std::uint8_t kOpen = 255, kMixed = 254;

    CoreState(std::size_t numStates, std::size_t numClasses, const Objectives& objectives, bool reduce, double tol)
        : objectives(objectives), reduce(reduce), tol(tol), nc(numClasses) {
        choices.base.assign(numStates, 0);
        choices.slot.assign(numStates, SharedChoices::kNoSlot);
        fixed.assign(numStates, kOpen);
        dist = std::make_unique_for_overwrite<double[]>(numStates * nc);  // untouched pages cost nothing
    }

    /// Fixes x with all its mass in class c, taking `row` (goal states: none).
    void fixInClass(StateId x, std::uint32_t c, RowId row = 0) {
        fixed[x] = static_cast<std::uint8_t>(c);
        choices.base[x] = row;
    }

    /// Adds probability `pe` of fixed state t's class distribution to `classes`.
    void addFixed(StateId t, double pe, double* classes) const {
        if (fixed[t] != kMixed) {  // pe * 1.0 in one class, pe * 0.0 (adds nothing) in the others
            classes[fixed[t]] += pe;
            return;
        }
        const double* d = &dist[std::size_t(t) * nc];
        for (std::size_t c = 0; c < nc; ++c) classes[c] += pe * d[c];
    }

    const Objectives& objectives;
    const bool reduce;
    const double tol;
    const std::size_t nc;
    SharedChoices choices;            // slot = core index
    std::vector<std::uint8_t> fixed;  // per product state
    std::unique_ptr<double[]> dist;   // nc per product state, written and read for kMixed states only
};

/// Settles product states one at a time (fixed, or a core state of its chunk); one per thread.
class StateVisitor {
  public:
    explicit StateVisitor(CoreState& shared) : s_(shared) { classes_.resize(s_.nc); }

    /// A non-goal state whose successors are settled: fixed when the reduction runs and one row dominates,
    /// otherwise a core state of `out`.
    void visit(StateId x, const StateView& rows, CoreChunk& out) {
        if (!s_.reduce || !tryFix(x, rows)) addCoreState(x, rows, out);
    }

  private:
    /// Fixes x when all its successors are fixed and one row's objective vector dominates the others' within tol
    /// (the lowest such row); returns whether it did.
    bool tryFix(StateId x, const StateView& v) {
        const std::size_t rows = v.numRows(), d = s_.objectives.size(), nc = s_.nc;
        rowClasses_.assign(rows * nc, 0.0);
        rowObjectives_.assign(rows * d, 0.0);
        for (std::size_t k = 0; k < rows; ++k) {
            double* classes = &rowClasses_[k * nc];
            for (auto e = v.begin(k); e < v.end(k); ++e) {
                if (s_.fixed[v.succ[e]] == CoreState::kOpen) return false;
                s_.addFixed(v.succ[e], v.prob[e], classes);
            }
            for (std::size_t i = 0; i < d; ++i)
                for (std::size_t c = 0; c < nc; ++c)
                    if ((s_.objectives.classes[i] >> c) & 1u) rowObjectives_[k * d + i] += classes[c];
        }
        for (std::size_t k = 0; k < rows; ++k) {
            bool dominatesAll = true;
            for (std::size_t other = 0; other < rows && dominatesAll; ++other)
                for (std::size_t i = 0; i < d && dominatesAll; ++i)
                    dominatesAll = rowObjectives_[other * d + i] <= rowObjectives_[k * d + i] + s_.tol;
            if (!dominatesAll) continue;
            s_.fixed[x] = oneClass(&rowClasses_[k * nc]);
            s_.choices.base[x] = v.firstRow + RowId(k);
            if (s_.fixed[x] == CoreState::kMixed) std::copy_n(&rowClasses_[k * nc], nc, &s_.dist[std::size_t(x) * nc]);
            return true;
        }
        return false;
    }

    /// The class that holds all of `classes` (1.0 there, 0.0 elsewhere), or kMixed.
    std::uint8_t oneClass(const double* classes) const {
        std::uint8_t out = CoreState::kMixed;
        for (std::size_t c = 0; c < s_.nc; ++c) {
            if (classes[c] == 0.0) continue;
            if (classes[c] != 1.0 || out != CoreState::kMixed) return CoreState::kMixed;
            out = static_cast<std::uint8_t>(c);
        }
        return out;
    }

    void addCoreState(StateId x, const StateView& v, CoreChunk& out) {
        s_.choices.slot[x] = static_cast<std::uint32_t>(out.states.size());
        out.states.push_back(x);
        for (std::size_t k = 0; k < v.numRows(); ++k) {
            std::fill(classes_.begin(), classes_.end(), 0.0);
            for (auto e = v.begin(k); e < v.end(k); ++e) {
                const StateId t = v.succ[e];
                if (s_.fixed[t] != CoreState::kOpen) {
                    s_.addFixed(t, v.prob[e], classes_.data());
                } else {
                    POPLAR_ASSERT(s_.choices.slot[t] != SharedChoices::kNoSlot, "successor visited first");
                    out.column.push_back(s_.choices.slot[t]);
                    out.prob.push_back(v.prob[e]);
                }
            }
            for (std::size_t c = 0; c < s_.nc; ++c)
                if (classes_[c] != 0.0) {
                    out.massClass.push_back(std::uint32_t(c));
                    out.mass.push_back(classes_[c]);
                }
            out.productRow.push_back(v.firstRow + RowId(k));
            out.entryStart.push_back(static_cast<std::uint32_t>(out.column.size()));
            out.massStart.push_back(static_cast<std::uint32_t>(out.mass.size()));
        }
        out.groupStart.push_back(static_cast<std::uint32_t>(out.productRow.size()));
    }

    CoreState& s_;
    std::vector<double> classes_;                     // addCoreState's scratch
    std::vector<double> rowClasses_, rowObjectives_;  // tryFix's scratch
};

/// Appends `from` to `to` with every index shifted by the offsets of what `to` already has.
template <class T>
void appendShifted(std::vector<T>& to, const std::vector<T>& from, std::size_t skip, T shift) {
    for (std::size_t i = skip; i < from.size(); ++i) to.push_back(from[i] + shift);
}

/// Moves the chunk's core states to the end of the core and gives them their final slots.
void appendChunk(CoreChunk&& chunk, SweepCore& core, SharedChoices& choices) {
    const auto states = static_cast<std::uint32_t>(choices.states.size());
    if (states == 0 && core.productRow.empty()) {  // the first chunk: moved, not copied
        choices.states = std::move(chunk.states);
        core.groupStart = std::move(chunk.groupStart);
        core.productRow = std::move(chunk.productRow);
        core.entryStart = std::move(chunk.entryStart);
        core.column = std::move(chunk.column);
        core.prob = std::move(chunk.prob);
        core.massStart = std::move(chunk.massStart);
        core.massClass = std::move(chunk.massClass);
        core.mass = std::move(chunk.mass);
        return;
    }
    for (const StateId x : chunk.states) choices.slot[x] += states;
    choices.states.insert(choices.states.end(), chunk.states.begin(), chunk.states.end());
    appendShifted(core.groupStart, chunk.groupStart, 1, static_cast<std::uint32_t>(core.productRow.size()));
    core.productRow.insert(core.productRow.end(), chunk.productRow.begin(), chunk.productRow.end());
    appendShifted(core.entryStart, chunk.entryStart, 1, static_cast<std::uint32_t>(core.column.size()));
    core.column.insert(core.column.end(), chunk.column.begin(), chunk.column.end());
    core.prob.insert(core.prob.end(), chunk.prob.begin(), chunk.prob.end());
    appendShifted(core.massStart, chunk.massStart, 1, static_cast<std::uint32_t>(core.mass.size()));
    core.massClass.insert(core.massClass.end(), chunk.massClass.begin(), chunk.massClass.end());
    core.mass.insert(core.mass.end(), chunk.mass.begin(), chunk.mass.end());
}

/// The core with its root: x0's slot, or x0's class distribution when x0 is fixed.
SweepCore finish(CoreState&& state, SweepCore&& core, StateId x0) {
    core.numClasses = state.nc;
    if (state.fixed[x0] != CoreState::kOpen) {
        core.rootOutcomes.assign(state.nc, 0.0);
        state.addFixed(x0, 1.0, core.rootOutcomes.data());
    } else {
        core.root = state.choices.slot[x0];
    }
    core.choices = std::make_shared<const SharedChoices>(std::move(state.choices));
    return std::move(core);
}

}  // namespace

SweepCore buildSweepCore(const Product& product, const Objectives& objectives, const std::vector<StateId>& order,
                         bool reduce, double tol) {
    const SparseModel& m = product.model;
    POPLAR_ASSERT(order.size() == m.numStates(), "a topological order of every state");
    POPLAR_ASSERT(m.numTransitions() < UINT32_MAX, "entry indices fit 32 bits");
    CoreState state(m.numStates(), product.numClasses, objectives, reduce, tol);
    CoreChunk chunk;
    // Upper bounds: untouched reserved pages cost nothing.
    chunk.groupStart.reserve(m.numStates() + 1);
    chunk.productRow.reserve(m.numRows());
    chunk.entryStart.reserve(std::size_t(m.numRows()) + 1);
    chunk.massStart.reserve(std::size_t(m.numRows()) + 1);
    chunk.column.reserve(m.numTransitions());
    chunk.prob.reserve(m.numTransitions());
    StateVisitor visitor(state);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const StateId s = *it;
        if (product.isGoal(s)) {
            state.fixInClass(s, product.goalClass[s]);
            continue;
        }
        visitor.visit(s, viewOf(m, s), chunk);
    }
    SweepCore core;
    appendChunk(std::move(chunk), core, state.choices);
    for (auto* v : {&core.groupStart, &core.entryStart, &core.massStart, &core.column, &core.massClass})
        v->shrink_to_fit();
    core.productRow.shrink_to_fit();
    core.prob.shrink_to_fit();
    core.mass.shrink_to_fit();
    return finish(std::move(state), std::move(core), m.initial());
}

SweepCore buildSweepCore(const ProductSpace& space, const Objectives& objectives, bool reduce, double tol,
                         std::size_t threads) {
    CoreState state(space.numStates(), space.numClasses(), objectives, reduce, tol);
    // With the reduction, a state whose PDFA state can reach one class only is fixed in it without reading its
    // rows (its first row, as the reduction would pick when every row ends in that class).
    std::vector<std::uint32_t> constantClass(space.pdfa().numStates(), UINT32_MAX);
    if (reduce) {
        const std::vector<ClassMask> reachable = reachableClasses(space.pdfa());
        for (std::uint32_t q = 0; q < constantClass.size(); ++q)
            if (__builtin_popcountll(reachable[q]) == 1) constantClass[q] = __builtin_ctzll(reachable[q]);
    }
    const StateId terminal = space.mdp().terminal();
    const auto& groupStart = space.groupStart();
    std::vector<CoreChunk> chunks(kChunksPerLevel);
    std::vector<std::unique_ptr<StateVisitor>> visitors(kChunksPerLevel);
    std::vector<std::vector<StateId>> successors(kChunksPerLevel);
    SweepCore core;
    space.forEachLevelUp(
        threads, kChunksPerLevel,
        [&](std::size_t chunk, StateId s, const StateRows& rows) {
            if (!visitors[chunk]) visitors[chunk] = std::make_unique<StateVisitor>(state);
            for (std::uint64_t m = space.pdfaMask(s); m != 0; m &= m - 1) {
                const auto q = static_cast<std::uint32_t>(__builtin_ctzll(m));
                const StateId x = space.index(s, q);
                if (s == terminal) {
                    state.fixInClass(x, space.pdfa().classOf(q));
                } else if (constantClass[q] != UINT32_MAX) {
                    state.fixInClass(x, constantClass[q], groupStart[x]);
                } else {
                    visitors[chunk]->visit(x, viewOf(space, x, rows, successors[chunk]), chunks[chunk]);
                }
            }
        },
        [&](std::size_t) {
            for (CoreChunk& chunk : chunks) {
                appendChunk(std::move(chunk), core, state.choices);
                chunk.clear();  // its buffers serve the next level
            }
        });
    POPLAR_ASSERT(core.column.size() < UINT32_MAX, "entry indices fit 32 bits");
    return finish(std::move(state), std::move(core), space.initial());
}

Policy productPolicy(std::span<const RowId> groupStart, const SweepCore& core,
                     const std::vector<std::uint32_t>& coreChoice) {
    std::vector<RowId> own(core.size());
    for (std::size_t i = 0; i < own.size(); ++i) own[i] = core.productRow[coreChoice[i]];
    return Policy::deterministic(groupStart, core.choices, std::move(own));
}

std::vector<double> forwardOutcomes(const SweepCore& core, const std::vector<std::uint32_t>& coreChoice) {
    if (core.root == SharedChoices::kNoSlot) return core.rootOutcomes;
    std::vector<double> outcomes(core.numClasses, 0.0);
    std::vector<double> mass(core.root + 1, 0.0);
    mass[core.root] = 1.0;
    // The chosen rows lie anywhere in the core's arrays: their offsets are fetched kAhead states early and their
    // entries kAhead / 2 states early, so that the loads overlap.
    constexpr std::size_t kAhead = 16;
    for (std::size_t i = core.root + 1; i-- > 0;) {  // successors have smaller indices
        if (i >= kAhead) {
            const std::uint32_t ahead = coreChoice[i - kAhead], half = coreChoice[i - kAhead / 2];
            __builtin_prefetch(&core.entryStart[ahead]);
            __builtin_prefetch(&core.massStart[ahead]);
            __builtin_prefetch(&core.column[core.entryStart[half]]);
            __builtin_prefetch(&core.prob[core.entryStart[half]]);
            __builtin_prefetch(&core.mass[core.massStart[half]]);
        }
        const double mi = mass[i];
        if (mi == 0.0) continue;
        const std::uint32_t r = coreChoice[i];
        for (auto j = core.massStart[r]; j < core.massStart[r + 1]; ++j)
            outcomes[core.massClass[j]] += mi * core.mass[j];
        for (auto e = core.entryStart[r]; e < core.entryStart[r + 1]; ++e) mass[core.column[e]] += mi * core.prob[e];
    }
    return outcomes;
}

}  // namespace poplar::planner::detail
