#include "sweep_core.h"

#include <algorithm>
#include <memory>
#include <string>

#include "poplar/base/errors.h"

namespace poplar::planner::detail {

namespace {

/// Ranges of one level of the implicit product handed to the threads (fixed, so the core does not depend on
/// the number of threads).
constexpr std::size_t kChunksPerLevel = 64;

/// The bytes of a vector's buffer.
template <class T>
std::uint64_t capacityBytes(const std::vector<T>& v) {
    return std::uint64_t{v.capacity()} * sizeof(T);
}

/// Makes room in `v` for `extra` more elements (capacity max(needed, 2 * capacity), as push_back would), counted
/// in `memory` (when given) before it is allocated: the old and the new buffer are held at once while copying.
template <class T>
void reserveCounted(std::vector<T>& v, std::size_t extra, base::MemoryLedger* memory, const std::string& what) {
    const std::size_t needed = v.size() + extra;
    if (needed <= v.capacity()) return;
    const std::size_t capacity = std::max(needed, 2 * v.capacity());
    const std::uint64_t old = capacityBytes(v);
    if (memory) memory->allocate(what, std::uint64_t{capacity} * sizeof(T));
    v.reserve(capacity);
    if (memory) memory->release(old);
}

/// shrink_to_fit counted in `memory`: the fitted copy is allocated before the old buffer is freed.
template <class T>
void shrinkCounted(std::vector<T>& v, base::MemoryLedger* memory, const std::string& what) {
    const std::uint64_t old = capacityBytes(v);
    if (memory) memory->allocate(what, std::uint64_t{v.size()} * sizeof(T));
    v.shrink_to_fit();
    if (memory) memory->release(old + std::uint64_t{v.size()} * sizeof(T) - capacityBytes(v));
}

/// Upper bounds of what core states among `states` states with `rows` rows and `entries` entries (over `nc`
/// classes) hold: the entries to core states, and the constant masses (at most one per class and row: a mixed
/// fixed successor spreads one entry over several classes).
struct CoreBound {
    std::uint64_t states = 0, rows = 0, entries = 0, masses = 0;

    CoreBound(std::uint64_t states, std::uint64_t rows, std::uint64_t entries, std::uint64_t nc)
        : states(states), rows(rows), entries(entries), masses(rows * nc) {}
    /// The bytes of the arrays at these sizes (the leading 0 of the start arrays aside).
    std::uint64_t bytes() const {
        return states * (sizeof(StateId) + sizeof(std::uint32_t)) + rows * (sizeof(RowId) + 2 * sizeof(std::uint32_t)) +
               entries * (sizeof(std::uint32_t) + sizeof(double)) + masses * (sizeof(std::uint32_t) + sizeof(double));
    }
};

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

    /// The bytes of its buffers.
    std::uint64_t bytes() const {
        return capacityBytes(states) + capacityBytes(groupStart) + capacityBytes(productRow) +
               capacityBytes(entryStart) + capacityBytes(column) + capacityBytes(prob) + capacityBytes(massStart) +
               capacityBytes(massClass) + capacityBytes(mass);
    }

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

    /// Per-state bytes: the choices' base row and slot, the tag.
    static constexpr std::uint64_t kBytesPerState = sizeof(RowId) + sizeof(std::uint32_t) + sizeof(std::uint8_t);

    /// The arrays are counted in `memory` (when given) before they are allocated; the class distributions at
    /// their full size (their pages are touched for mixed fixed states only).
    CoreState(std::size_t numStates, std::size_t numClasses, const Objectives& objectives, bool reduce, double tol,
              base::MemoryLedger* memory)
        : objectives(objectives), reduce(reduce), tol(tol), nc(numClasses) {
        if (memory)
            memory->allocate("the solver's per-state records and class distributions of " + std::to_string(numStates) +
                                 " product states",
                             numStates * (kBytesPerState + nc * sizeof(double)));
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

    /// The bytes freed with it (the tags and the class distributions; the choices live on in the core).
    std::uint64_t ownBytes() const { return capacityBytes(fixed) + std::uint64_t{fixed.size()} * nc * sizeof(double); }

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

/// Makes the only chunk the core (moved, not copied).
void takeChunk(CoreChunk&& chunk, SweepCore& core, SharedChoices& choices) {
    choices.states = std::move(chunk.states);
    core.groupStart = std::move(chunk.groupStart);
    core.productRow = std::move(chunk.productRow);
    core.entryStart = std::move(chunk.entryStart);
    core.column = std::move(chunk.column);
    core.prob = std::move(chunk.prob);
    core.massStart = std::move(chunk.massStart);
    core.massClass = std::move(chunk.massClass);
    core.mass = std::move(chunk.mass);
}

/// Makes room in the core for the chunks' states, rows, entries and masses, counted in `memory`.
void reserveFor(const std::vector<CoreChunk>& chunks, SweepCore& core, SharedChoices& choices,
                base::MemoryLedger* memory, const std::string& what) {
    std::size_t states = 0, rows = 0, entries = 0, masses = 0;
    for (const CoreChunk& c : chunks)
        states += c.states.size(), rows += c.productRow.size(), entries += c.column.size(), masses += c.mass.size();
    auto reserveStarts = [&](std::vector<std::uint32_t>& v, std::size_t extra) {  // with their leading 0
        const bool fresh = v.empty();
        reserveCounted(v, extra + fresh, memory, what);
        if (fresh) v.push_back(0);
    };
    reserveCounted(choices.states, states, memory, what);
    reserveStarts(core.groupStart, states);
    reserveCounted(core.productRow, rows, memory, what);
    reserveStarts(core.entryStart, rows);
    reserveStarts(core.massStart, rows);
    reserveCounted(core.column, entries, memory, what);
    reserveCounted(core.prob, entries, memory, what);
    reserveCounted(core.massClass, masses, memory, what);
    reserveCounted(core.mass, masses, memory, what);
}

/// Appends the chunk's core states to the end of the core (which has room for them) and gives them their final
/// slots.
void appendChunk(const CoreChunk& chunk, SweepCore& core, SharedChoices& choices) {
    const auto states = static_cast<std::uint32_t>(choices.states.size());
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

/// The core with its root: x0's slot, or x0's class distribution when x0 is fixed. `memory` then holds the
/// core's bytes: what `state` frees (and `freed` more) is released.
SweepCore finish(CoreState&& state, SweepCore&& core, StateId x0, base::MemoryLedger* memory, std::uint64_t freed = 0) {
    if (memory) memory->release(state.ownBytes() + freed);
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
                         bool reduce, double tol, base::MemoryLedger* memory) {
    const SparseModel& m = product.model;
    POPLAR_ASSERT(order.size() == m.numStates(), "a topological order of every state");
    POPLAR_ASSERT(m.numTransitions() < UINT32_MAX, "entry indices fit 32 bits");
    CoreState state(m.numStates(), product.numClasses, objectives, reduce, tol, memory);
    CoreChunk chunk;
    // Upper bounds: untouched reserved pages cost nothing. The states and the masses are pushed: up to twice their
    // bound once grown, the old buffer beside the new one while it is copied.
    const CoreBound bound(m.numStates(), m.numRows(), m.numTransitions(), product.numClasses);
    const std::uint64_t counted =
        bound.bytes() + 2 * (bound.states * sizeof(StateId) + bound.masses * (sizeof(std::uint32_t) + sizeof(double))) +
        chunk.bytes();
    const std::string what = "the solver's sweep core of the product's " + std::to_string(m.numStates()) + " states, " +
                             std::to_string(m.numRows()) + " choices and " + std::to_string(m.numTransitions()) +
                             " transitions";
    if (memory) memory->allocate(what, counted);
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
    POPLAR_ASSERT(chunk.bytes() <= counted, "the sweep core's bound holds");
    if (memory) memory->release(counted - chunk.bytes());
    SweepCore core;
    takeChunk(std::move(chunk), core, state.choices);
    for (auto* v : {&core.groupStart, &core.entryStart, &core.massStart, &core.column, &core.massClass})
        shrinkCounted(*v, memory, what);
    shrinkCounted(state.choices.states, memory, what);
    shrinkCounted(core.productRow, memory, what);
    shrinkCounted(core.prob, memory, what);
    shrinkCounted(core.mass, memory, what);
    return finish(std::move(state), std::move(core), m.initial(), memory);
}

SweepCore buildSweepCore(const ProductSpace& space, const Objectives& objectives, bool reduce, double tol,
                         std::size_t threads, base::MemoryLedger* memory) {
    CoreState state(space.numStates(), space.numClasses(), objectives, reduce, tol, memory);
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
    // The chunks' buffers grow while a level is visited, to at most twice what the level's product states, rows
    // and transitions need beside what they held before: counted before each level, then set to what they hold.
    std::uint64_t chunkBytes = 0, levelBound = 0;
    auto countLevel = [&](std::size_t level) {
        const StateRange r = space.levelRange(level);
        const CoreBound bound(r.end - r.begin, groupStart[r.end] - groupStart[r.begin], space.levelTransitions(level),
                              space.numClasses());
        levelBound = 2 * bound.bytes() + kChunksPerLevel * 3 * sizeof(std::uint32_t);
        if (memory)
            memory->allocate("the solver's sweep core buffers for level " + std::to_string(level) + " (" +
                                 std::to_string(r.end - r.begin) + " product states, " +
                                 std::to_string(space.levelTransitions(level)) + " transitions)",
                             levelBound);
    };
    for (const CoreChunk& chunk : chunks) chunkBytes += chunk.bytes();
    if (memory) memory->allocate("the solver's sweep core buffers", chunkBytes);
    const std::size_t numLevels = space.levels().numLevels();
    if (numLevels > 0) countLevel(0);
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
        [&](std::size_t level) {
            std::uint64_t held = 0;
            for (const CoreChunk& chunk : chunks) held += chunk.bytes();
            POPLAR_ASSERT(held <= chunkBytes + levelBound, "the sweep core buffers' bound holds");
            if (memory) memory->release(chunkBytes + levelBound - held);
            chunkBytes = held;
            reserveFor(chunks, core, state.choices, memory,
                       "the solver's sweep core, growing at level " + std::to_string(level) + " of " +
                           std::to_string(numLevels));
            for (CoreChunk& chunk : chunks) {
                appendChunk(chunk, core, state.choices);
                chunk.clear();  // its buffers serve the next level
            }
            if (level + 1 < numLevels) countLevel(level + 1);
        });
    POPLAR_ASSERT(core.column.size() < UINT32_MAX, "entry indices fit 32 bits");
    return finish(std::move(state), std::move(core), space.initial(), memory, chunkBytes);
}

std::uint64_t SweepCore::bytes() const {
    std::uint64_t out = capacityBytes(groupStart) + capacityBytes(productRow) + capacityBytes(entryStart) +
                        capacityBytes(column) + capacityBytes(prob) + capacityBytes(massStart) +
                        capacityBytes(massClass) + capacityBytes(mass);
    if (choices) out += capacityBytes(choices->base) + capacityBytes(choices->slot) + capacityBytes(choices->states);
    return out;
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
