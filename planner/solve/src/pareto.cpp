#include "poplar/solve/pareto.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "poplar/base/errors.h"
#include "poplar/base/random.h"
#include "poplar/product/orders.h"
#include "poplar/solve/linear_program.h"

namespace poplar::planner {

bool dominates(const std::vector<double>& a, const std::vector<double>& b, double tol) {
    return compareValues(a, b, tol).strictly;
}

std::vector<std::pair<std::size_t, std::size_t>> dominatedPairs(const std::vector<std::vector<double>>& values,
                                                                double tol) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < values.size(); ++i)
        for (std::size_t j = 0; j < values.size(); ++j)
            if (i != j && dominates(values[i], values[j], tol)) out.emplace_back(i, j);
    return out;
}

std::vector<std::vector<double>> randomWeights(std::size_t count, std::size_t dims, std::uint64_t seed) {
    std::vector<std::vector<double>> out(count, std::vector<double>(dims));
    for (std::size_t k = 0; k < count; ++k) {
        base::CounterRng rng(seed, k);
        double sum = 0.0;
        for (double& w : out[k]) sum += (w = rng.exponential());
        for (double& w : out[k]) w /= sum;
    }
    return out;
}

std::vector<WeightedResult> solveRandomWeights(const WeightedSolver& solver, std::size_t count, std::uint64_t seed) {
    return solver.solveMany(randomWeights(count, solver.objectives().size(), seed));
}

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

/// A corner of the upper surface V_S(w) = max_{v in S} w.v over the weight simplex: a vertex of the polyhedron
/// {(w, u): w in the simplex, u >= w.v for v in S}. Constraint j < d is the facet w_j = 0; d + k is point k.
struct Corner {
    std::vector<double> w;            // over the free objectives
    double u = 0;                     // V_S(w)
    std::vector<std::size_t> active;  // constraints tight here (at least d)
    bool checked = false;
    double improvement = 0;
    bool looked = false;                                        // the solve cache was consulted
    double optimum = std::numeric_limits<double>::quiet_NaN();  // the optimal weighted value here, once solved
};

/// The optimistic linear support state over d free objectives. New corners are found along the edges of the
/// corners a new point cuts off (d-1 of a cut corner's active constraints plus the new point's hyperplane).
class LinearSupport {
  public:
    LinearSupport(std::size_t d, const std::vector<double>& first) : d_(d) {
        points_.push_back(first);
        flat_ = first;
        for (std::size_t j = 0; j < d; ++j) {
            Corner c;
            c.w.assign(d, 0.0);
            c.w[j] = 1.0;
            c.u = first[j];
            for (std::size_t i = 0; i < d; ++i)
                if (i != j) c.active.push_back(i);
            c.active.push_back(d);
            corners_.push_back(std::move(c));
        }
    }

    std::vector<Corner>& corners() { return corners_; }
    const std::vector<std::vector<double>>& points() const { return points_; }

    /// V_S(w): the highest of the points in direction w.
    double surface(const std::vector<double>& w) const {
        double best = -std::numeric_limits<double>::infinity();
        for (std::size_t at = 0; at < flat_.size(); at += d_) best = std::max(best, dotAt(w, at));
        return best;
    }

    /// Adds point v: drops the corners it cuts and adds the new corners on their edges.
    void add(const std::vector<double>& v) {
        const std::size_t id = d_ + points_.size();
        points_.push_back(v);
        flat_.insert(flat_.end(), v.begin(), v.end());
        std::vector<Corner> cut;
        near_.clear();
        std::size_t kept = 0;  // compacts the kept corners in place, in order
        for (std::size_t i = 0; i < corners_.size(); ++i) {
            Corner& c = corners_[i];
            const double above = dot(c.w, v) - c.u;
            if (above > kTight) {
                cut.push_back(std::move(c));
                continue;
            }
            if (above >= -kTight) c.active.push_back(id);  // the new hyperplane passes through this corner
            if (above >= -kNear) near_.push_back(kept);
            if (kept != i) corners_[kept] = std::move(c);
            ++kept;
        }
        corners_.resize(kept);
        std::vector<std::size_t> pick(d_ - 1);
        for (const auto& c : cut) subsets(c.active, pick, 0, 0, id);
    }

  private:
    static constexpr double kTight = 1e-11;
    // A new corner lies on the new point's hyperplane, so a kept corner at its weight lies within this of it.
    static constexpr double kNear = 1e-9;

    double dotAt(const std::vector<double>& w, std::size_t at) const {
        double s = 0.0;
        for (std::size_t j = 0; j < d_; ++j) s += w[j] * flat_[at + j];
        return s;
    }

    void subsets(const std::vector<std::size_t>& active, std::vector<std::size_t>& pick, std::size_t pos,
                 std::size_t from, std::size_t id) {
        if (pos == pick.size()) {
            tryCorner(pick, id);
            return;
        }
        for (std::size_t i = from; i < active.size(); ++i) {
            pick[pos] = active[i];
            subsets(active, pick, pos + 1, i + 1, id);
        }
    }

    const std::vector<double>& point(std::size_t constraint) const { return points_[constraint - d_]; }

    void tryCorner(const std::vector<std::size_t>& pick, std::size_t id) {
        // Unknowns (w_1..w_d, u): sum w = 1; u = w.v for the new point; and each picked constraint.
        const auto n = static_cast<Eigen::Index>(d_ + 1);
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
        for (std::size_t j = 0; j < d_; ++j) a(0, Eigen::Index(j)) = 1.0;
        b(0) = 1.0;
        auto setRow = [&](Eigen::Index row, std::size_t constraint) {
            if (constraint < d_) {
                a(row, Eigen::Index(constraint)) = 1.0;
                return;
            }
            const auto& v = point(constraint);
            for (std::size_t j = 0; j < d_; ++j) a(row, Eigen::Index(j)) = -v[j];
            a(row, Eigen::Index(d_)) = 1.0;
        };
        setRow(1, id);
        for (std::size_t i = 0; i < pick.size(); ++i) setRow(Eigen::Index(i + 2), pick[i]);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
        if (!lu.isInvertible()) return;
        const Eigen::VectorXd z = lu.solve(b);
        Corner c;
        c.w.resize(d_);
        for (std::size_t j = 0; j < d_; ++j) {
            if (z(Eigen::Index(j)) < -1e-12) return;
            c.w[j] = std::max(0.0, z(Eigen::Index(j)));
        }
        c.u = z(Eigen::Index(d_));
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const double above = dotAt(c.w, k * d_) - c.u;
            if (above > 1e-10) return;  // infeasible: another point is higher here
            if (above >= -kTight) c.active.push_back(d_ + k);
        }
        for (std::size_t j = 0; j < d_; ++j)
            if (c.w[j] <= 1e-12) c.active.push_back(j);
        std::sort(c.active.begin(), c.active.end());
        for (const std::size_t other : near_) {
            double diff = 0.0;
            for (std::size_t j = 0; j < d_; ++j) diff = std::max(diff, std::abs(corners_[other].w[j] - c.w[j]));
            if (diff < 1e-12) return;
        }
        near_.push_back(corners_.size());
        corners_.push_back(std::move(c));
    }

    std::size_t d_;
    std::vector<std::vector<double>> points_;
    std::vector<double> flat_;  // the points again, d_ values each, for the hot loops
    std::vector<Corner> corners_;
    std::vector<std::size_t> near_;  // add(): the corners a new corner may coincide with
};

/// The vertices of the front among the points of a finished linear support: point k is a vertex when the corners
/// where it is active span a full-dimensional region; then it is the unique maximiser at their centroid, which
/// is returned as the weight that finds it. Returns (point index, weight) pairs.
std::vector<std::pair<std::size_t, std::vector<double>>> frontVertices(LinearSupport& ls, std::size_t d) {
    const auto& pts = ls.points();
    std::vector<std::vector<double>> centroid(pts.size(), std::vector<double>(d, 0.0));
    std::vector<std::size_t> count(pts.size(), 0);
    for (const auto& c : ls.corners())
        for (std::size_t a : c.active) {
            if (a < d) continue;
            for (std::size_t j = 0; j < d; ++j) centroid[a - d][j] += c.w[j];
            ++count[a - d];
        }
    std::vector<std::pair<std::size_t, std::vector<double>>> out;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        if (count[k] < d) continue;
        for (double& x : centroid[k]) x /= double(count[k]);
        double margin = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < pts.size(); ++j)
            if (j != k) margin = std::min(margin, dot(centroid[k], pts[k]) - dot(centroid[k], pts[j]));
        if (margin > 1e-12) out.emplace_back(k, centroid[k]);
    }
    return out;
}

std::vector<double> project(const std::vector<double>& v, const std::vector<std::size_t>& idx) {
    std::vector<double> out;
    for (std::size_t i : idx) out.push_back(v[i]);
    return out;
}

}  // namespace

namespace {

/// Solved weights (over the free objectives) and the optimal weighted value found there, keyed by the weight
/// rounded to a 1e-11 grid so that corners met again are not solved twice.
class SolveCache {
  public:
    const double* find(const std::vector<double>& w) const {
        auto it = map_.find(key(w));
        return it == map_.end() ? nullptr : &it->second;
    }
    void insert(const std::vector<double>& w, double value) { map_.emplace(key(w), value); }

  private:
    static std::vector<long long> key(const std::vector<double>& w) {
        std::vector<long long> k;
        for (double x : w) k.push_back(std::llround(x * 1e11));
        return k;
    }
    std::map<std::vector<long long>, double> map_;
};

/// Corners solved per round: four sweeps of eight lanes. Smaller rounds waste fewer solves on corners that a
/// point found in the same round cuts off; larger ones keep more lanes (and threads) busy. Measured on the
/// stochastic garden, 8 to 64 make no difference in time (within 5 %); all corners at once made 7 % more solves.
constexpr std::size_t kBatch = 32;

}  // namespace

Front computeFront(const WeightedSolver& solver, const FrontOptions& options) {
    const std::size_t n = solver.objectives().size();
    Front front;
    front.epsilon = options.epsilon;

    // Constant objectives: the maximum equals the minimum. The maximisers of the objectives that are not
    // constant by structure usually show every such objective's range to exceed the tolerance; only otherwise
    // are the ranges computed (one pass over the whole product).
    std::vector<std::size_t> open;          // the objectives not constant by structure
    std::vector<std::vector<double>> unit;  // their unit weights
    for (std::size_t i = 0; i < n; ++i)
        if (!solver.structurallyConstant()[i]) open.push_back(i), unit.emplace_back(n, 0.0), unit.back()[i] = 1.0;
    solver.countResults(unit.size());
    std::vector<WeightedResult> maximisers = solver.solveMany(unit);
    front.solves += maximisers.size();
    std::vector<ObjectiveRange> ranges(  // over the maximisers' values
        n, {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    for (const WeightedResult& r : maximisers)
        for (std::size_t i = 0; i < n; ++i)
            ranges[i] = {std::min(ranges[i].min, r.value[i]), std::max(ranges[i].max, r.value[i])};
    bool shown = !maximisers.empty();
    for (const std::size_t i : open) shown = shown && ranges[i].max - ranges[i].min > options.constantTolerance;
    if (!shown) ranges = solver.objectiveRanges();
    for (std::size_t i = 0; i < n; ++i) {
        if (ranges[i].max - ranges[i].min <= options.constantTolerance) {
            front.constantObjectives.push_back(i);
            front.constantValues.push_back(ranges[i].max);
        } else {
            front.freeObjectives.push_back(i);
        }
    }
    const std::size_t d = front.freeObjectives.size();
    auto fullWeights = [&](const std::vector<double>& w) {
        std::vector<double> full(n, 0.0);
        for (std::size_t j = 0; j < d; ++j) full[front.freeObjectives[j]] = w[j];
        return full;
    };
    if (d == 0) {
        const std::vector<double> w(n, 1.0 / double(n));
        WeightedResult r = solver.solve(w);
        ++front.solves;
        front.vertices.push_back({r.value, r.outcomes, w, std::move(r.policy)});
        return front;
    }

    // Start from the first free objective's optimum; then solve all unchecked corners in batches until none
    // improves the surface by more than epsilon.
    std::vector<WeightedResult> found;  // one per point of the linear support, same order
    std::vector<double> first(d, 0.0);
    first[0] = 1.0;
    found.push_back(std::move(
        maximisers[std::size_t(std::find(open.begin(), open.end(), front.freeObjectives[0]) - open.begin())]));
    SolveCache cache;
    cache.insert(first, found[0].scalarValue);
    LinearSupport ls(d, project(found[0].value, front.freeObjectives));
    for (;;) {
        std::vector<Corner>& corners = ls.corners();
        std::vector<std::size_t> batch;  // corner indices
        std::vector<std::vector<double>> full;
        for (std::size_t i = 0; i < corners.size(); ++i) {
            Corner& c = corners[i];
            if (!c.looked) {
                c.looked = true;
                if (const double* hit = cache.find(c.w)) c.optimum = *hit;
            }
            if (!c.checked && std::isnan(c.optimum) && batch.size() < kBatch)
                batch.push_back(i), full.push_back(fullWeights(c.w));
        }
        if (batch.empty()) {
            // Every corner's weight is solved: record improvements and stop when all are checked.
            bool any = false;
            for (Corner& c : corners) {
                if (c.checked) continue;
                c.checked = any = true;
                c.improvement = std::max(0.0, c.optimum - c.u);
            }
            if (!any) break;
            continue;
        }
        if (front.solves + batch.size() > options.maxSolves)
            throw base::LimitError("the exact front needs more than " + std::to_string(options.maxSolves) + " solves");
        // Only the weights that beat the surface by more than epsilon need their policy and value vector; the
        // surface includes the points this round has added so far (results arrive in order). To decide which
        // to complete the corner's height stands for the surface at round start (it may lie up to 1e-10 below
        // it); whether a completed result adds a point is decided against the exact surface, so that a point
        // is never added twice.
        std::vector<std::vector<double>> weights, added;
        std::vector<double> height;  // the surface at each weight when the round began
        for (const std::size_t i : batch) {
            weights.push_back(corners[i].w);
            height.push_back(corners[i].u);
            corners[i].looked = false;  // after the round, the cache gives the surviving corners their optimum
        }
        auto surface = [&](std::size_t b) {
            double u = height[b];
            for (const auto& pt : added) u = std::max(u, dot(weights[b], pt));
            return u;
        };
        solver.solveEach(
            full, [&](std::size_t b, double scalar) { return scalar - surface(b) > options.epsilon; },
            [&](std::size_t b, WeightedResult&& result) {
                cache.insert(weights[b], result.scalarValue);
                if (result.value.empty()) return;
                std::vector<double> v = project(result.value, front.freeObjectives);
                if (dot(weights[b], v) - ls.surface(weights[b]) <= options.epsilon) return;
                solver.countResults(1);
                found.push_back(std::move(result));
                ls.add(v);
                added.push_back(std::move(v));
            });
        front.solves += batch.size();
        if (options.progress) options.progress(ls.points().size(), ls.points().size() + ls.corners().size());
    }
    for (const auto& c : ls.corners()) front.gap = std::max(front.gap, c.improvement);

    // Keep the vertices: points that are the unique maximiser for a full-dimensional region of weights.
    for (auto& [k, w] : frontVertices(ls, d)) {
        found[k].weights = fullWeights(w);
        front.vertices.push_back({found[k].value, found[k].outcomes, found[k].weights, std::move(found[k].policy)});
    }
    return front;
}

namespace {

/// The mixture of vertices with the largest sum of the free objectives among those >= target in every free
/// objective; nothing when there is none (the target lies above the front).
std::optional<Mixture> bestMixtureAbove(const Front& front, const std::vector<double>& target) {
    const std::size_t n = front.vertices[0].value.size(), m = front.vertices.size();
    LinearProgram lp(m);
    for (std::size_t j = 0; j < m; ++j) {
        double sum = 0.0;
        for (std::size_t i : front.freeObjectives) sum += front.vertices[j].value[i];
        lp.setObjective(j, sum);
    }
    lp.addRow(std::vector<double>(m, 1.0), LinearProgram::Bound::kFixed, 1.0, 1.0);
    for (std::size_t i : front.freeObjectives) {
        std::vector<double> row(m);
        for (std::size_t j = 0; j < m; ++j) row[j] = front.vertices[j].value[i];
        lp.addRow(row, LinearProgram::Bound::kLower, target[i] - 1e-12);
    }
    if (!lp.solve()) return std::nullopt;
    Mixture mix;
    mix.value.assign(n, 0.0);
    double total = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
        const double lambda = lp.value(j);
        if (lambda <= 1e-12) continue;
        mix.vertex.push_back(j);
        mix.weight.push_back(lambda);
        total += lambda;
    }
    for (std::size_t k = 0; k < mix.vertex.size(); ++k) {
        mix.weight[k] /= total;
        for (std::size_t i = 0; i < n; ++i) mix.value[i] += mix.weight[k] * front.vertices[mix.vertex[k]].value[i];
    }
    return mix;
}

}  // namespace

Mixture mixtureFor(const Front& front, const std::vector<double>& target) {
    POPLAR_ASSERT(!front.vertices.empty(), "a front has at least one vertex");
    const std::size_t n = front.vertices[0].value.size();
    if (target.size() != n)
        throw base::InputError("the target has " + std::to_string(target.size()) + " values but there are " +
                               std::to_string(n) + " objectives");
    for (std::size_t k = 0; k < front.constantObjectives.size(); ++k)
        if (target[front.constantObjectives[k]] > front.constantValues[k] + 1e-9)
            throw base::InputError("the target asks " + std::to_string(target[front.constantObjectives[k]]) +
                                   " of objective " + std::to_string(front.constantObjectives[k] + 1) +
                                   ", which is always " + std::to_string(front.constantValues[k]));
    std::optional<Mixture> mix = bestMixtureAbove(front, target);
    if (!mix) throw base::InputError("the target lies above the Pareto front: no policy achieves it");
    return std::move(*mix);
}

std::optional<Mixture> dominatingMixture(const Front& front, const std::vector<double>& value, double tol) {
    POPLAR_ASSERT(!front.vertices.empty() && value.size() == front.vertices[0].value.size(),
                  "one value per objective of the front");
    std::optional<Mixture> mix = bestMixtureAbove(front, value);
    if (!mix) return std::nullopt;  // above the computed front (within its gap): nothing beats it
    // The LP solver meets its rows within its own feasibility tolerance: check the mixture again.
    bool better = false;
    for (std::size_t i : front.freeObjectives) {
        if (mix->value[i] < value[i] - tol) return std::nullopt;
        better = better || mix->value[i] > value[i] + tol;
    }
    return better ? mix : std::nullopt;
}

Policy stochasticPolicyFor(const Product& product, const Front& front, const Mixture& mixture) {
    const SparseModel& m = product.model;
    std::vector<double> mass(m.numStates(), 0.0);
    std::vector<double> rowProb(m.numRows(), 0.0);
    std::size_t heaviest = 0;
    for (std::size_t k = 0; k < mixture.vertex.size(); ++k) {
        if (mixture.weight[k] > mixture.weight[heaviest]) heaviest = k;
        const Policy& pk = front.vertices[mixture.vertex[k]].policy;
        const std::vector<double> y = occupationMeasure(product, pk);
        for (StateId s = 0; s < m.numStates(); ++s) {
            const double ys = mixture.weight[k] * y[s];
            if (ys == 0.0) continue;
            mass[s] += ys;
            for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r) rowProb[r] += ys * pk.probability(s, r);
        }
    }
    // States no component visits follow the heaviest component.
    const Policy& fallback = front.vertices[mixture.vertex[heaviest]].policy;
    for (StateId s = 0; s < m.numStates(); ++s)
        for (RowId r = m.rowBegin(s); r < m.rowEnd(s); ++r)
            rowProb[r] = mass[s] > 0.0 ? rowProb[r] / mass[s] : fallback.probability(s, r);
    return Policy::stochastic(m, std::move(rowProb));
}

}  // namespace poplar::planner
