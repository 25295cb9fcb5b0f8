#include "poplar/solve/solver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "lane_sweep.h"
#include "poplar/base/errors.h"
#include "poplar/base/parallel.h"
#include "poplar/model/structure.h"
#include "sweep_core.h"

namespace poplar::planner {

namespace {

/// Ranges of one level of an implicit product handed to the threads.
constexpr std::size_t kChunks = 64;

/// Reward of ending in each class: sum of the weights of the objectives whose Z contains the class.
std::vector<double> classRewards(const Objectives& objectives, std::size_t numClasses, const std::vector<double>& w) {
    std::vector<double> r(numClasses, 0.0);
    for (std::size_t i = 0; i < objectives.size(); ++i)
        for (std::size_t c = 0; c < numClasses; ++c)
            if ((objectives.classes[i] >> c) & 1u) r[c] += w[i];
    return r;
}

double rowValue(const SparseModel& m, RowId r, const std::vector<double>& v) {
    const auto* col = m.column().data();
    const auto* prob = m.prob().data();
    double q = 0.0;
    for (auto k = m.rowStart()[r]; k < m.rowStart()[r + 1]; ++k) q += prob[k] * v[col[k]];
    return q;
}

/// Marks the rows within tol of the best under `value`.
std::vector<char> optimalRows(const Product& p, const std::vector<double>& value, double tol) {
    const SparseModel& m = p.model;
    std::vector<char> optimal(m.numRows(), 0);
    for (StateId s = 0; s < m.numStates(); ++s) {
        double best = -std::numeric_limits<double>::infinity();
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) best = std::max(best, rowValue(m, r, value));
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) optimal[r] = rowValue(m, r, value) >= best - tol;
    }
    return optimal;
}

/// Per state, the classes of the goal states reachable from it (a backward search from each class's goals).
std::vector<ClassMask> reachableClasses(const Product& p) {
    const SparseModel& m = p.model;
    const StateId n = m.numStates();
    // The reversed graph in CSR form: the predecessors of t are from[start[t] .. start[t + 1]).
    std::vector<std::uint32_t> start(std::size_t(n) + 1, 0);
    for (StateId t : m.column()) ++start[t + 1];
    for (StateId t = 0; t < n; ++t) start[t + 1] += start[t];
    std::vector<StateId> from(m.column().size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (StateId s = 0; s < n; ++s)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            for (StateId t : m.successors(r)) from[fill[t]++] = s;
    std::vector<ClassMask> mask(n, 0);
    std::vector<StateId> queue;
    for (std::uint32_t c = 0; c < p.numClasses; ++c) {
        const ClassMask bit = ClassMask{1} << c;
        queue.clear();
        for (StateId s = 0; s < n; ++s)
            if (p.goalClass[s] == c) mask[s] |= bit, queue.push_back(s);
        for (std::size_t head = 0; head < queue.size(); ++head)
            for (std::uint32_t k = start[queue[head]]; k < start[queue[head] + 1]; ++k)
                if (!(mask[from[k]] & bit)) mask[from[k]] |= bit, queue.push_back(from[k]);
    }
    return mask;
}

/// Interval iteration (Gauss-Seidel) until upper - lower <= precision everywhere; sound under Assumption 1. A
/// state's bounds start at the least and the greatest reward of the goal classes it can reach (every policy's
/// value there is a mixture of those), so a state that can reach only one class is exact from the start; exact
/// states (lower = upper) are skipped. Returns the final gap and iteration count.
struct IntervalResult {
    double gap = 0;
    std::size_t iterations = 0;
    double lower = 0, upper = 0;  // at x0
};

IntervalResult intervalIteration(const Product& p, const std::vector<ClassMask>& reachable,
                                 const std::vector<double>& reward, const std::vector<char>* allowed,
                                 const SolverOptions& opt, std::vector<double>& value) {
    const SparseModel& m = p.model;
    std::vector<double> lower(m.numStates()), upper(m.numStates());
    double gap = 0.0;
    for (StateId s = 0; s < m.numStates(); ++s) {
        lower[s] = std::numeric_limits<double>::infinity();
        upper[s] = -lower[s];
        for (std::uint32_t c = 0; c < p.numClasses; ++c)
            if ((reachable[s] >> c) & 1u)
                lower[s] = std::min(lower[s], reward[c]), upper[s] = std::max(upper[s], reward[c]);
        POPLAR_ASSERT(lower[s] <= upper[s], "a state that reaches no goal (Assumption 1 was checked)");
        gap = std::max(gap, upper[s] - lower[s]);
    }
    std::size_t it = 0;
    while (gap > opt.precision && it < opt.maxIterations) {
        ++it;
        gap = 0.0;
        for (StateId s = m.numStates(); s-- > 0;) {
            if (p.isGoal(s) || lower[s] == upper[s]) continue;
            double bl = -std::numeric_limits<double>::infinity(), bu = bl;
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) {
                if (allowed && !(*allowed)[r]) continue;
                bl = std::max(bl, rowValue(m, r, lower));
                bu = std::max(bu, rowValue(m, r, upper));
            }
            lower[s] = bl;
            upper[s] = std::min(upper[s], bu);
            gap = std::max(gap, upper[s] - lower[s]);
        }
    }
    if (gap > opt.precision)
        throw base::ModelError("interval iteration did not converge within " + std::to_string(opt.maxIterations) +
                               " iterations (gap " + std::to_string(gap) + ")");
    value.resize(m.numStates());
    for (StateId s = 0; s < m.numStates(); ++s) value[s] = 0.5 * (lower[s] + upper[s]);
    return {gap, it, lower[m.initial()], upper[m.initial()]};
}

/// Greedy choice w.r.t. `value`: the lowest allowed row within tol of the best allowed row.
std::vector<RowId> greedy(const Product& p, const std::vector<double>& value, const std::vector<char>* allowed,
                          double tol) {
    const SparseModel& m = p.model;
    std::vector<RowId> choice(m.numStates(), 0);
    auto ok = [&](RowId r) { return !allowed || (*allowed)[r]; };
    for (StateId s = 0; s < m.numStates(); ++s) {
        if (p.isGoal(s)) continue;
        double best = -std::numeric_limits<double>::infinity();
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            if (ok(r)) best = std::max(best, rowValue(m, r, value));
        RowId pick = m.rowBegin(s);
        while (!ok(pick) || rowValue(m, pick, value) < best - tol) ++pick;
        choice[s] = pick;
    }
    return choice;
}

/// The Assumption 1 error: a few states of an end component, how many states can avoid the goal, the hint.
base::ModelError improperError(const SparseModel& m, const SolverOptions& options) {
    constexpr std::size_t kNamed = 4;
    const std::vector<StateId> component = endComponent(m);
    const std::size_t improper = improperStates(m).size();
    std::string names;
    for (std::size_t i = 0; i < component.size() && i < kNamed; ++i)
        names += (i ? "; " : "") + (options.stateName ? options.stateName(component[i]) : std::to_string(component[i]));
    if (component.size() > kNamed) names += "; ... (" + std::to_string(component.size()) + " states)";
    std::string message =
        "Assumption 1 violated: some policy never reaches a goal state (the run never ends); an end component "
        "that avoids the goal states holds the product states " +
        names + "; " + std::to_string(improper) + " product states can avoid the goal forever";
    if (!options.assumptionHint.empty()) message += ". " + options.assumptionHint;
    return base::ModelError(message);
}

/// The topological order of a stored product, counted in `memory` (when given) before it is computed: the order
/// and the in-degrees beside it, which are freed after.
std::optional<std::vector<StateId>> countedOrder(const SparseModel& m, base::MemoryLedger* memory) {
    const std::uint64_t order = std::uint64_t{m.numStates()} * sizeof(StateId), work = m.numStates() * 4ull;
    if (memory) memory->allocate("the topological order of " + std::to_string(m.numStates()) + " states", order + work);
    std::optional<std::vector<StateId>> out = topologicalOrder(m);
    if (memory) memory->release(work + (out ? 0 : order));
    return out;
}

}  // namespace

WeightedSolver::WeightedSolver(const Product& product, const Objectives& objectives, SolverOptions options)
    : product_(&product),
      objectives_(objectives),
      options_(options),
      order_(countedOrder(product.model, options.memory)) {
    if (!order_) {
        const SparseModel& m = product.model;
        const std::uint64_t n = m.numStates(), rows = m.numRows(), entries = m.numTransitions();
        // improperStates: flags, counts, predecessor lists (grown by push_back, with their heap blocks' headers),
        // row owners and a queue.
        const std::uint64_t improper =
            n * (2 + 4 + sizeof(std::vector<RowId>) + 32 + 4) + rows * (1 + 4) + 2 * entries * sizeof(RowId);
        // reachableClasses: the reversed graph, the masks and a queue grown by push_back.
        const std::uint64_t reachable =
            (n + 1) * 4 + entries * sizeof(StateId) + n * 4 + n * sizeof(ClassMask) + 3 * n * sizeof(StateId);
        if (options_.memory)
            options_.memory->allocate("the end-component check of " + std::to_string(n) + " product states", improper);
        const bool proper = improperStates(m).empty();
        if (options_.memory) options_.memory->release(improper);
        if (!proper) throw improperError(m, options_);
        if (options_.memory)
            options_.memory->allocate("the reachable classes of " + std::to_string(n) + " product states", reachable);
        reachable_ = reachableClasses(product);
        if (options_.memory) options_.memory->release(reachable - n * sizeof(ClassMask));
    }
    ClassMask present = 0;
    for (StateId x = 0; x < product.model.numStates(); ++x)
        if (product.isGoal(x)) present |= ClassMask{1} << product.goalClass[x];
    setStructurallyConstant(present);
    if (order_) core_ = std::make_unique<const detail::SweepCore>(buildCore(options_.dominanceReduction));
    countSweeps();
}

WeightedSolver::WeightedSolver(const ProductSpace& space, const Objectives& objectives, SolverOptions options)
    : space_(&space), objectives_(objectives), options_(options) {
    ClassMask present = 0;
    const StateRange goals = space.levelRange(0);  // level 0: the termination state
    for (StateId x = goals.begin; x < goals.end; ++x)
        if (space.isGoal(x)) present |= ClassMask{1} << space.goalClass(x);
    setStructurallyConstant(present);
    core_ = std::make_unique<const detail::SweepCore>(buildCore(options_.dominanceReduction));
    countSweeps();
}

void WeightedSolver::countSweeps() const {
    if (!options_.memory) return;
    const std::uint64_t threads = std::max<std::size_t>(1, options_.threads);
    std::uint64_t perThread = 0;
    if (core_) {  // one lane sweep: K values and choices per core state (twice: the sweep's and the result's), a
                  // lane mask per core row
        perThread = core_->size() * detail::kMaxLanes * (sizeof(double) + 2 * sizeof(std::uint32_t)) +
                    core_->numRows() * sizeof(detail::LaneMask);
    } else {  // interval iteration: bounds, values and a choice per state, two flags per row
        const SparseModel& m = product_->model;
        perThread = std::uint64_t{m.numStates()} * (3 * sizeof(double) + sizeof(RowId)) + 2 * m.numRows();
    }
    options_.memory->allocate("the sweeps' buffers on " + std::to_string(threads) + " threads", threads * perThread);
}

void WeightedSolver::countResults(std::size_t count) const {
    if (!options_.memory || count == 0) return;
    const std::uint64_t slots = core_ ? core_->size() : product_->model.numStates();
    // The policy's own choices, the result (twice: vectors of results grow) and its vectors (weights, value,
    // outcomes) with their heap blocks.
    const std::uint64_t each = slots * sizeof(RowId) + 2 * sizeof(WeightedResult) +
                               (2 * objectives_.size() + numClasses()) * sizeof(double) + 4 * 32;
    options_.memory->allocate("the policies of " + std::to_string(count) + " results", count * each);
}

std::uint64_t WeightedSolver::setupBytes() const {
    std::uint64_t out = core_ ? core_->bytes() : 0;
    if (order_) out += order_->capacity() * sizeof(StateId);
    return out + reachable_.capacity() * sizeof(ClassMask);
}

void WeightedSolver::setStructurallyConstant(ClassMask present) {
    for (ClassMask z : objectives_.classes)
        structurallyConstant_.push_back((z & present) == present || (z & present) == 0);
}

detail::SweepCore WeightedSolver::buildCore(bool reduce) const {
    if (space_)
        return detail::buildSweepCore(*space_, objectives_, reduce, options_.tieTolerance, options_.threads,
                                      options_.memory);
    return detail::buildSweepCore(*product_, objectives_, *order_, reduce, options_.tieTolerance, options_.memory);
}

WeightedSolver::~WeightedSolver() = default;

SweepSize WeightedSolver::sweepSize() const {
    if (!core_) return {};
    return {core_->size(), core_->numRows(), core_->column.size()};
}

const detail::SweepCore& WeightedSolver::coreFor(const std::vector<std::vector<double>>& weights, std::size_t begin,
                                                 std::size_t end) const {
    bool nonnegative = true;
    for (std::size_t k = begin; k < end; ++k)
        for (double w : weights[k]) nonnegative &= w >= 0.0;
    if (nonnegative || !options_.dominanceReduction) return *core_;
    std::call_once(fullCoreOnce_, [&] { fullCore_ = std::make_unique<const detail::SweepCore>(buildCore(false)); });
    return *fullCore_;
}

bool WeightedSolver::needsTiePass(const std::vector<double>& weights) const {
    bool zero = false;
    for (std::size_t i = 0; i < weights.size(); ++i) zero |= weights[i] == 0.0 && !structurallyConstant_[i];
    return zero && options_.lexicographicTies;
}

void WeightedSolver::finish(WeightedResult& res) const {
    res.scalarValue = 0.0;
    for (std::size_t i = 0; i < res.weights.size(); ++i) res.scalarValue += res.weights[i] * res.value[i];
    if (acyclic()) res.lower = res.upper = res.scalarValue;
}

std::vector<ObjectiveRange> WeightedSolver::objectiveRanges() const {
    if (acyclic()) return acyclicRanges();
    const std::size_t d = objectives_.size();
    std::vector<std::vector<double>> extremes;
    for (std::size_t i = 0; i < d; ++i)
        for (double sign : {1.0, -1.0}) {
            extremes.emplace_back(d, 0.0);
            extremes.back()[i] = sign;
        }
    const std::vector<WeightedResult> ext = solveMany(extremes);
    std::vector<ObjectiveRange> out(d);
    for (std::size_t i = 0; i < d; ++i) out[i] = {ext[2 * i + 1].value[i], ext[2 * i].value[i]};
    return out;
}

std::vector<ObjectiveRange> WeightedSolver::acyclicRanges() const {
    // lo[x * d + i], hi[x * d + i]: the least and greatest P(reach Z_i) from x, successors first.
    const std::size_t d = objectives_.size();
    const StateId n = product_ ? product_->model.numStates() : space_->numStates();
    const std::uint64_t bytes = 2ull * n * d * sizeof(double);
    if (options_.memory)
        options_.memory->allocate("the objective ranges' bounds (" + std::to_string(d) + " objectives) of " +
                                      std::to_string(n) + " product states",
                                  bytes);
    std::vector<double> lo(std::size_t(n) * d), hi(lo.size());
    auto settle = [&](StateId x, std::uint32_t c) {  // all of x's mass ends in class c
        for (std::size_t i = 0; i < d; ++i) lo[x * d + i] = hi[x * d + i] = double((objectives_.classes[i] >> c) & 1u);
    };
    auto visit = [&](StateId x, const detail::StateView& v, std::vector<double>& ql, std::vector<double>& qh) {
        double* ls = &lo[std::size_t(x) * d];
        double* hs = &hi[std::size_t(x) * d];
        std::fill(ls, ls + d, std::numeric_limits<double>::infinity());
        std::fill(hs, hs + d, -std::numeric_limits<double>::infinity());
        for (std::size_t k = 0; k < v.numRows(); ++k) {
            ql.assign(d, 0.0);
            qh.assign(d, 0.0);
            for (auto e = v.begin(k); e < v.end(k); ++e)
                for (std::size_t i = 0; i < d; ++i) {
                    ql[i] += v.prob[e] * lo[std::size_t(v.succ[e]) * d + i];
                    qh[i] += v.prob[e] * hi[std::size_t(v.succ[e]) * d + i];
                }
            for (std::size_t i = 0; i < d; ++i) ls[i] = std::min(ls[i], ql[i]), hs[i] = std::max(hs[i], qh[i]);
        }
    };
    StateId x0 = 0;
    if (product_) {
        std::vector<double> ql, qh;
        for (auto it = order_->rbegin(); it != order_->rend(); ++it) {
            if (product_->isGoal(*it))
                settle(*it, product_->goalClass[*it]);
            else
                visit(*it, detail::viewOf(product_->model, *it), ql, qh);
        }
        x0 = product_->model.initial();
    } else {
        // States whose PDFA state reaches one class only end in it under every policy.
        const std::vector<ClassMask> reachable = reachableClasses(space_->pdfa());
        struct Scratch {
            std::vector<double> ql, qh;
            std::vector<StateId> successors;
        };
        std::vector<Scratch> scratch(kChunks);
        space_->forEachLevelUp(
            options_.threads, kChunks,
            [&](std::size_t chunk, StateId s, const StateRows& rows) {
                Scratch& sc = scratch[chunk];
                for (std::uint64_t m = space_->pdfaMask(s); m != 0; m &= m - 1) {
                    const auto q = static_cast<std::uint32_t>(__builtin_ctzll(m));
                    const StateId x = space_->index(s, q);
                    if (space_->isGoal(x))
                        settle(x, space_->goalClass(x));
                    else if (__builtin_popcountll(reachable[q]) == 1)
                        settle(x, static_cast<std::uint32_t>(__builtin_ctzll(reachable[q])));
                    else
                        visit(x, detail::viewOf(*space_, x, rows, sc.successors), sc.ql, sc.qh);
                }
            },
            [](std::size_t) {});
        x0 = space_->initial();
    }
    std::vector<ObjectiveRange> out(d);
    for (std::size_t i = 0; i < d; ++i) out[i] = {lo[std::size_t(x0) * d + i], hi[std::size_t(x0) * d + i]};
    if (options_.memory) options_.memory->release(bytes);
    return out;
}

WeightedResult WeightedSolver::solve(const std::vector<double>& weights) const { return solveMany({weights})[0]; }

struct WeightedSolver::Swept {
    const detail::SweepCore* core = nullptr;
    std::vector<std::vector<std::uint32_t>> choice;  // per lane; a tie lane's is final after resolveTies
    std::vector<double> rootValue;                   // per lane, from the primary sweep
    std::vector<char> tie;                           // per lane: needs the lexicographic tie pass
    std::vector<detail::LaneMask> optimal;           // per core row: the lanes it is optimal in (tie lanes only)
};

std::size_t WeightedSolver::numChunks(std::size_t count) { return (count + detail::kMaxLanes - 1) / detail::kMaxLanes; }

void WeightedSolver::forEachChunk(std::size_t count, const ChunkFn& work) const {
    const std::size_t chunks = numChunks(count);
    auto run = [&](std::size_t c) {
        const std::size_t begin = c * detail::kMaxLanes;
        work(c, begin, std::min(count, begin + detail::kMaxLanes));
    };
    const std::size_t threads = std::min<std::size_t>(std::max<std::size_t>(1, options_.threads), chunks);
    if (threads <= 1) {
        for (std::size_t c = 0; c < chunks; ++c) run(c);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (std::size_t c; (c = next++) < chunks;) run(c);
        });
    for (auto& th : pool) th.join();
}

std::vector<WeightedResult> WeightedSolver::solveMany(const std::vector<std::vector<double>>& weights) const {
    for (const auto& w : weights) POPLAR_ASSERT(w.size() == objectives_.size(), "one weight per objective");
    std::vector<WeightedResult> out(weights.size());
    forEachChunk(weights.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
        if (!acyclic()) {
            for (std::size_t k = begin; k < end; ++k) out[k] = solveCyclic(weights[k]);
            return;
        }
        Swept swept = sweep(weights, begin, end);
        resolveTies(swept);
        for (std::size_t k = begin; k < end; ++k) out[k] = complete(swept, k - begin, weights[k]);
    });
    return out;
}

void WeightedSolver::solveEach(const std::vector<std::vector<double>>& weights, const DecideFn& decide,
                               const TakeFn& take) const {
    if (!acyclic()) {
        std::vector<WeightedResult> all = solveMany(weights);
        for (std::size_t k = 0; k < all.size(); ++k) {
            decide(k, all[k].scalarValue);
            take(k, std::move(all[k]));
        }
        return;
    }
    for (const auto& w : weights) POPLAR_ASSERT(w.size() == objectives_.size(), "one weight per objective");
    const std::size_t count = weights.size();
    // Every batch's choices are kept until the results are taken, and a lane mask per core row for its ties.
    const std::uint64_t sweptBytes =
        count * core_->size() * sizeof(std::uint32_t) + numChunks(count) * (core_->numRows() + sizeof(Swept) + 256);
    if (options_.memory)
        options_.memory->allocate("the sweeps' choices for " + std::to_string(count) + " weight vectors", sweptBytes);
    std::vector<Swept> swept(numChunks(count));
    forEachChunk(count, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
        swept[chunk] = sweep(weights, begin, end);
    });
    auto rootValue = [&](std::size_t k) { return swept[k / detail::kMaxLanes].rootValue[k % detail::kMaxLanes]; };
    // A wanted result not completed yet starts a wave: it and the next wanted ones, one per thread, are completed
    // together; a later one of the wave is wasted when a result taken before it changes its decision.
    const std::size_t threads = std::max<std::size_t>(1, options_.threads);
    std::vector<WeightedResult> done(count);
    std::vector<char> completed(count, 0);
    for (std::size_t k = 0; k < count; ++k) {
        if (decide(k, rootValue(k))) {
            if (!completed[k]) {
                std::vector<std::size_t> wave{k};
                for (std::size_t j = k + 1; j < count && wave.size() < threads; ++j)
                    if (decide(j, rootValue(j))) wave.push_back(j);
                completeWave(swept, weights, wave, done);
                for (const std::size_t j : wave) completed[j] = 1;
            }
            take(k, std::move(done[k]));
            continue;
        }
        WeightedResult res;
        res.weights = weights[k];
        res.scalarValue = res.lower = res.upper = rootValue(k);
        take(k, std::move(res));
    }
    if (options_.memory) options_.memory->release(sweptBytes);
}

void WeightedSolver::completeWave(std::vector<Swept>& swept, const std::vector<std::vector<double>>& weights,
                                  const std::vector<std::size_t>& wave, std::vector<WeightedResult>& done) const {
    // The tie passes first: one sweep per batch serves all its tie lanes.
    std::vector<std::size_t> ties;
    for (const std::size_t k : wave)
        if (swept[k / detail::kMaxLanes].tie[k % detail::kMaxLanes]) ties.push_back(k / detail::kMaxLanes);
    ties.erase(std::unique(ties.begin(), ties.end()), ties.end());
    base::forEachRange(ties.size(), ties.size(), options_.threads,
                       [&](std::size_t j, std::size_t, std::size_t) { resolveTies(swept[ties[j]]); });
    base::forEachRange(wave.size(), wave.size(), options_.threads, [&](std::size_t j, std::size_t, std::size_t) {
        const std::size_t k = wave[j];
        done[k] = complete(swept[k / detail::kMaxLanes], k % detail::kMaxLanes, weights[k]);
    });
}

WeightedSolver::Swept WeightedSolver::sweep(const std::vector<std::vector<double>>& weights, std::size_t begin,
                                            std::size_t end) const {
    const std::size_t nc = numClasses();
    Swept out;
    out.core = &coreFor(weights, begin, end);
    std::vector<std::vector<double>> rewards;
    bool anyTie = false;
    for (std::size_t k = begin; k < end; ++k) {
        rewards.push_back(classRewards(objectives_, nc, weights[k]));
        out.tie.push_back(needsTiePass(weights[k]));
        anyTie |= out.tie.back() != 0;
    }
    detail::LaneSweepResult first = detail::laneSweep(*out.core, rewards, nullptr, anyTie ? &out.optimal : nullptr,
                                                      options_.tieTolerance, options_.simd);
    out.choice = std::move(first.choice);
    out.rootValue = std::move(first.rootValue);
    return out;
}

void WeightedSolver::resolveTies(Swept& swept) const {
    std::vector<std::size_t> lanes;
    for (std::size_t lane = 0; lane < swept.tie.size(); ++lane)
        if (swept.tie[lane]) lanes.push_back(lane);
    if (lanes.empty()) return;
    // Among the optimal rows of each tie lane, maximise the sum of all objectives (every weight 1).
    const std::vector<double> secondary =
        classRewards(objectives_, numClasses(), std::vector<double>(objectives_.size(), 1.0));
    std::vector<detail::LaneMask> allowed(swept.optimal.size(), 0);
    for (std::size_t r = 0; r < allowed.size(); ++r)
        for (std::size_t j = 0; j < lanes.size(); ++j)
            if ((swept.optimal[r] >> lanes[j]) & 1u) allowed[r] |= detail::LaneMask(1u << j);
    detail::LaneSweepResult second =
        detail::laneSweep(*swept.core, std::vector<std::vector<double>>(lanes.size(), secondary), &allowed, nullptr,
                          options_.tieTolerance, options_.simd);
    for (std::size_t j = 0; j < lanes.size(); ++j) {
        swept.choice[lanes[j]] = std::move(second.choice[j]);
        swept.tie[lanes[j]] = 0;
    }
}

WeightedResult WeightedSolver::complete(const Swept& swept, std::size_t lane, const std::vector<double>& w) const {
    WeightedResult res;
    res.weights = w;
    res.outcomes = detail::forwardOutcomes(*swept.core, swept.choice[lane]);
    res.policy = detail::productPolicy(
        product_ ? std::span<const RowId>(product_->model.groupStart()) : std::span<const RowId>(space_->groupStart()),
        *swept.core, swept.choice[lane]);
    res.value = objectives_.valueOf(res.outcomes);
    finish(res);
    return res;
}

WeightedResult WeightedSolver::solveCyclic(const std::vector<double>& weights) const {
    const std::vector<double> reward = classRewards(objectives_, product_->numClasses, weights);
    WeightedResult res;
    res.weights = weights;
    std::vector<double> value;
    std::vector<RowId> choice;
    const IntervalResult ii = intervalIteration(*product_, reachable_, reward, nullptr, options_, value);
    const double tol = std::max(options_.tieTolerance, 2 * ii.gap);
    res.gap = ii.gap;
    res.iterations = ii.iterations;
    res.lower = ii.lower;
    res.upper = ii.upper;
    if (needsTiePass(weights)) {
        const std::vector<double> secondary =
            classRewards(objectives_, product_->numClasses, std::vector<double>(weights.size(), 1.0));
        const std::vector<char> optimal = optimalRows(*product_, value, tol);
        const IntervalResult ii2 = intervalIteration(*product_, reachable_, secondary, &optimal, options_, value);
        res.iterations += ii2.iterations;
        choice = greedy(*product_, value, &optimal, std::max(tol, 2 * ii2.gap));
    } else {
        choice = greedy(*product_, value, nullptr, tol);
    }
    res.policy = Policy::deterministic(product_->model, std::move(choice));
    const Evaluation e = evaluatePolicy(*product_, objectives_, res.policy);
    res.outcomes = e.outcomes;
    res.value = e.value;
    res.exact = false;
    finish(res);
    return res;
}

}  // namespace poplar::planner
