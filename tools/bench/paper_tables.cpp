// Compares the garden's plan.json files with the paper's Section V and prints the tables of
// docs/paper-reproduction.md (Markdown): model sizes, the equal-weight policies, Table I against our policies and
// our exact front, the random-weight policies against the exact front, and the qualitative claims.
//
// Usage: paper_tables DET_PLAN_JSON STO_PLAN_JSON [MORE_PLAN_JSON...]
// Every plan must hold random-weight policies and the exact front; the first two (deterministic and stochastic
// bee) also the equal-weight policy, and the first the ten weight vectors of Table I. Further plans (e.g. fronts
// at other epsilons) are added to the random-weight table. docs/paper-reproduction.md has the commands.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "poplar/base/format.h"
#include "poplar/solve/linear_program.h"
#include "poplar/solve/pareto.h"

namespace {

using poplar::base::formatVector;
using Vec = std::vector<double>;

/// Half a unit of the paper's last printed digit, plus room for binary rounding.
constexpr double kPrinted = 0.005 + 1e-9;
/// Two value vectors closer than this (max-norm) are the same policy value.
constexpr double kSame = 1e-9;

// ---------------------------------------------------------------------------------------------------------------
// The paper's numbers (Section V).

struct PaperRow {
    Vec weights, value, outcomes;
};

/// Table I: ten of the paper's random weight vectors with their policies (deterministic bee).
const std::array<PaperRow, 10> kTableOne{{
    {{0.50, 0.17, 0.21, 0.12}, {0.24, 0.25, 0.98, 1.0}, {0.24, 0.01, 0.74, 0.01}},
    {{0.08, 0.46, 0.38, 0.08}, {0.24, 0.42, 0.80, 1.0}, {0.24, 0.18, 0.56, 0.02}},
    {{0.73, 0.13, 0.13, 0.01}, {0.24, 0.32, 0.91, 1.0}, {0.24, 0.08, 0.67, 0.01}},
    {{0.67, 0.24, 0.02, 0.07}, {0.19, 0.63, 0.51, 1.0}, {0.19, 0.44, 0.32, 0.05}},
    {{0.16, 0.11, 0.04, 0.69}, {0.15, 0.71, 0.42, 1.0}, {0.15, 0.56, 0.27, 0.02}},
    {{0.26, 0.16, 0.03, 0.55}, {0.15, 0.72, 0.40, 1.0}, {0.15, 0.57, 0.25, 0.03}},
    {{0.24, 0.46, 0.26, 0.04}, {0.17, 0.64, 0.53, 1.0}, {0.17, 0.47, 0.36, 0.00}},
    {{0.22, 0.28, 0.13, 0.37}, {0.15, 0.73, 0.40, 1.0}, {0.15, 0.58, 0.25, 0.02}},
    {{0.07, 0.65, 0.04, 0.25}, {0.00, 1.00, 0.00, 1.0}, {0.00, 1.00, 0.00, 0.00}},
    {{0.18, 0.08, 0.01, 0.73}, {0.18, 0.63, 0.51, 1.0}, {0.18, 0.45, 0.33, 0.04}},
}};

const Vec kEqualWeights{0.25, 0.25, 0.25, 0.25};
const Vec kPaperEqualDeterministic{0.24, 0.05, 0.70, 0.01};
const Vec kPaperEqualStochastic{0.01, 0.82, 0.12, 0.05};

struct PaperSizes {
    long mdpStates, mdpTransitions, productStates, productTransitions;  // -1: not published
};
const PaperSizes kPaperDeterministic{10460, 280643, 36649, 946467};
const PaperSizes kPaperStochastic{10460, 779396, -1, -1};

// ---------------------------------------------------------------------------------------------------------------
// plan.json

struct Point {
    Vec weights, value, outcomes;
};

struct PlanData {
    nlohmann::json model;
    std::vector<std::string> classes;
    std::vector<Point> weighted, random, vertices;
    std::vector<std::size_t> freeObjectives;  // objectives that are not constant on the front
    std::uint64_t seed = 0;
    double epsilon = 0, gap = 0;  // of the front
};

Point pointOf(const nlohmann::json& j, const std::vector<std::string>& classes) {
    Point p{j.at("weights").get<Vec>(), j.at("value").get<Vec>(), {}};
    for (const auto& c : classes) p.outcomes.push_back(j.at("outcomes").at(c).get<double>());
    return p;
}

PlanData loadPlan(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    const nlohmann::json j = nlohmann::json::parse(in);
    PlanData d;
    d.model = j.at("model");
    d.classes = j.at("classes").get<std::vector<std::string>>();
    for (const auto& p : j.at("policies"))
        (p.at("source") == "weights" ? d.weighted : d.random).push_back(pointOf(p, d.classes));
    if (!j.contains("front") || !j.contains("random"))
        throw std::runtime_error(path + ": the plan needs --random and --front");
    for (const auto& v : j.at("front").at("vertices")) d.vertices.push_back(pointOf(v, d.classes));
    const auto constant = j.at("front").at("constant_objectives").get<std::vector<std::string>>();
    const auto& objectives = j.at("objectives");
    for (std::size_t i = 0; i < objectives.size(); ++i)
        if (std::find(constant.begin(), constant.end(), objectives[i].at("name")) == constant.end())
            d.freeObjectives.push_back(i);
    d.seed = j.at("random").at("seed").get<std::uint64_t>();
    d.epsilon = j.at("front").at("epsilon").get<double>();
    d.gap = j.at("front").at("gap").get<double>();
    return d;
}

// ---------------------------------------------------------------------------------------------------------------
// Vector helpers

double dot(const Vec& a, const Vec& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

double maxDiff(const Vec& a, const Vec& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

double distance(const Vec& a, const Vec& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
}

Vec normalised(Vec w) {
    double sum = 0;
    for (double x : w) sum += x;
    for (double& x : w) x /= sum;
    return w;
}

/// True when `ours` prints as `paper` at two decimals (up to the rounding of the paper's last digit).
bool printsAs(const Vec& ours, const Vec& paper) { return maxDiff(ours, paper) <= kPrinted; }

/// The point whose value vector is nearest to `value` in max-norm (the norm of printing to fixed decimals).
std::size_t nearest(const std::vector<Point>& points, const Vec& value) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < points.size(); ++k)
        if (maxDiff(points[k].value, value) < maxDiff(points[best].value, value)) best = k;
    return best;
}

/// The policy of `plan` computed for weight vector w (compared after normalisation).
const Point& weightedFor(const PlanData& plan, const Vec& w, const char* path) {
    for (const auto& p : plan.weighted)
        if (maxDiff(normalised(p.weights), normalised(w)) < 1e-9) return p;
    throw std::runtime_error(std::string(path) + ": no policy for the weights " + formatVector(w, 2));
}

// ---------------------------------------------------------------------------------------------------------------
// Linear programs: maximise t subject to w . (v - other_k) >= t for every other point, w in a box.

struct LpResult {
    double t = 0;  // the best margin (weights normalised to sum 1)
    Vec w;         // a weight attaining it (normalised)
};

/// Columns w_1..w_n with bounds [lo_i, hi_i] and t free; when `simplex`, sum w = 1 as well.
LpResult bestMargin(const Vec& v, const std::vector<Vec>& others, const Vec& lo, const Vec& hi, bool simplex) {
    const std::size_t n = v.size();
    using Bound = poplar::planner::LinearProgram::Bound;
    poplar::planner::LinearProgram lp(n + 1);
    for (std::size_t i = 0; i < n; ++i)
        lp.setColumnBounds(i, lo[i] == hi[i] ? Bound::kFixed : Bound::kDouble, lo[i], hi[i]);
    lp.setColumnBounds(n, Bound::kFree, 0, 0);
    lp.setObjective(n, 1.0);
    Vec row(n + 1);
    for (const Vec& o : others) {
        for (std::size_t i = 0; i < n; ++i) row[i] = v[i] - o[i];
        row[n] = -1.0;
        lp.addRow(row, Bound::kLower, 0);
    }
    if (simplex) lp.addRow(Vec(n, 1.0), Bound::kFixed, 1, 1);
    // A near-singular basis (vertices a hair apart) fails the first attempt: retry scaled, from a fresh basis.
    if (!lp.solve() && !lp.solveScaled()) throw std::runtime_error("GLPK found no optimum");
    LpResult r;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += lp.value(i);
    for (std::size_t i = 0; i < n; ++i) r.w.push_back(lp.value(i) / sum);
    r.t = lp.value(n) / sum;
    return r;
}

Vec project(const Vec& v, const std::vector<std::size_t>& idx) {
    Vec out;
    for (std::size_t i : idx) out.push_back(v[i]);
    return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Sections

void printSizes(const PlanData& det, const PlanData& sto) {
    auto num = [](long x) {
        if (x < 0) return std::string("not published");
        std::string s = std::to_string(x);
        for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
        return s;
    };
    auto json = [&](const PlanData& d, const char* key) { return num(d.model.at(key).get<long>()); };
    std::printf("## Model sizes\n\n| model | paper states | paper transitions | our states | our transitions |\n");
    std::printf("| --- | ---: | ---: | ---: | ---: |\n");
    auto row = [&](const char* name, long ps, long pt, const PlanData& d, const char* s, const char* t) {
        std::printf("| %s | %s | %s | %s | %s |\n", name, num(ps).c_str(), num(pt).c_str(), json(d, s).c_str(),
                    json(d, t).c_str());
    };
    row("MDP, deterministic bee", kPaperDeterministic.mdpStates, kPaperDeterministic.mdpTransitions, det, "mdp_states",
        "mdp_transitions");
    row("product, deterministic bee", kPaperDeterministic.productStates, kPaperDeterministic.productTransitions, det,
        "product_states", "product_transitions");
    row("MDP, stochastic bee", kPaperStochastic.mdpStates, kPaperStochastic.mdpTransitions, sto, "mdp_states",
        "mdp_transitions");
    row("product, stochastic bee", kPaperStochastic.productStates, kPaperStochastic.productTransitions, sto,
        "product_states", "product_transitions");
    std::printf("\n");
}

void printEqual(const PlanData& det, const PlanData& sto, const char* detPath, const char* stoPath) {
    std::printf("## Equal weights [0.25, 0.25, 0.25, 0.25] (Section V)\n\n");
    std::printf("| variant | paper [p1, p2, p3, p4] | ours | max abs difference | prints as the paper |\n");
    std::printf("| --- | --- | --- | ---: | --- |\n");
    auto row = [](const char* name, const PlanData& d, const char* path, const Vec& paper) {
        const Point& p = weightedFor(d, kEqualWeights, path);
        std::printf("| %s | %s | %s | %.4f | %s |\n", name, formatVector(paper, 2).c_str(),
                    formatVector(p.outcomes).c_str(), maxDiff(p.outcomes, paper),
                    printsAs(p.outcomes, paper) ? "yes" : "**no**");
    };
    row("deterministic", det, detPath, kPaperEqualDeterministic);
    row("stochastic", sto, stoPath, kPaperEqualStochastic);
    // Equal weights maximise 4 p1 + 2 p2 + 2 p3 + p4 = 2 + 2 p1 - p4 (the classes sum to 1).
    for (const auto& [name, d, path, paper] : {std::tuple{"deterministic", &det, detPath, &kPaperEqualDeterministic},
                                               std::tuple{"stochastic", &sto, stoPath, &kPaperEqualStochastic}}) {
        const Point& p = weightedFor(*d, kEqualWeights, path);
        const double ours = 2 * p.outcomes[0] - p.outcomes[3];
        const double paperLow = 2 * ((*paper)[0] - 0.005) - ((*paper)[3] + 0.005);
        std::printf(
            "\n%s: the equal-weight optimum of 2 p1 - p4 is %.5f; numbers that print as the paper's have "
            "2 p1 - p4 >= %.5f%s",
            name, ours, paperLow, ours < paperLow ? ", so no policy of our model prints as the paper's row." : ".");
    }
    std::printf("\n\n");
}

/// The outcomes the paper's value vector implies: p1 = V1, p2 = V2 - V1, p3 = V3 - V1, p4 = 1 - V2 - V3 + V1.
Vec impliedOutcomes(const Vec& v) { return {v[0], v[1] - v[0], v[2] - v[0], v[3] - v[1] - v[2] + v[0]}; }

/// The best margin of vertex k of the front over all other vertices, for weights within `slack` of `printed`.
LpResult regionMargin(const std::vector<Point>& vertices, std::size_t k, const Vec& printed, double slack) {
    std::vector<Vec> others;
    for (std::size_t j = 0; j < vertices.size(); ++j)
        if (j != k) others.push_back(vertices[j].value);
    Vec lo, hi;
    for (double w : printed) lo.push_back(std::max(0.0, w - slack)), hi.push_back(w + slack);
    return bestMargin(vertices[k].value, others, lo, hi, false);
}

struct Slack {
    double s = 1;  // the smallest max-norm slack around the printed weights at which the vertex is optimal
    Vec w;         // a weight there (normalised)
};

/// Bisection on the slack: the margin only grows with it, and at slack 1 the box holds every weight direction.
Slack minimalSlack(const std::vector<Point>& vertices, std::size_t k, const Vec& printed) {
    double lo = 0, hi = 1;
    for (int it = 0; it < 20; ++it) {
        const double mid = 0.5 * (lo + hi);
        (regionMargin(vertices, k, printed, mid).t >= 0 ? hi : lo) = mid;
    }
    return {hi, regionMargin(vertices, k, printed, hi).w};
}

void printTableOne(const PlanData& det, const char* path) {
    std::printf("## Table I (deterministic bee)\n\n");
    bool implied = true;
    for (const auto& row : kTableOne) implied &= maxDiff(impliedOutcomes(row.value), row.outcomes) < 1e-9;
    std::printf(
        "In %s ten rows the paper's outcomes equal those implied by its printed value vector (p1 = V1, "
        "p2 = V2 - V1, p3 = V3 - V1, p4 = 1 - V2 - V3 + V1), so a row is compared by its value vector; "
        "*outcomes* says whether our outcomes also print as the paper's.\n\n",
        implied ? "all" : "not all");
    std::printf(
        "| row | paper weights | paper value | our value | paper outcomes | our outcomes | value | outcomes |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    std::vector<std::size_t> differing;
    for (std::size_t k = 0; k < kTableOne.size(); ++k) {
        const PaperRow& row = kTableOne[k];
        const Point& p = weightedFor(det, row.weights, path);
        const bool same = printsAs(p.value, row.value);
        if (!same) differing.push_back(k);
        std::printf("| %zu | %s | %s | %s | %s | %s | %s | %s |\n", k + 1, formatVector(row.weights, 2).c_str(),
                    formatVector(row.value, 2).c_str(), formatVector(p.value).c_str(),
                    formatVector(row.outcomes, 2).c_str(), formatVector(p.outcomes).c_str(),
                    same ? "same" : "**differs**", printsAs(p.outcomes, row.outcomes) ? "same" : "differs");
    }

    std::printf(
        "\nRows whose value vector differs, against the %zu vertices of our exact front. *Candidates*: "
        "vertices whose value vector prints as the paper's. *Paper vertex*: see s*, or the vertex "
        "nearest in max-norm when there is no candidate. *t(s)*: the largest "
        "margin min_j w.(v - v_j) of that vertex v over every other vertex j, for weights w (normalised) "
        "within s of the paper's printed weights; t >= 0 means v is optimal for such weights. *s**: the "
        "smallest s with t >= 0, and a weight there (normalised); the paper vertex is the candidate with "
        "the smallest s*. *Score gap*: w.(ours) - w.(paper vertex) at the printed weights (normalised): how much our "
        "policy beats "
        "the paper's there.\n\n",
        det.vertices.size());
    std::printf(
        "| row | candidates | paper vertex value | its outcomes | max-norm distance | t(0.005) | t(0.01) | "
        "s* | a weight where it is optimal | score gap |\n");
    std::printf("| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | --- | ---: |\n");
    for (std::size_t k : differing) {
        const PaperRow& row = kTableOne[k];
        const Point& ours = weightedFor(det, row.weights, path);
        std::size_t best = nearest(det.vertices, row.value), candidates = 0;
        std::optional<Slack> slack;
        for (std::size_t j = 0; j < det.vertices.size(); ++j) {
            if (!printsAs(det.vertices[j].value, row.value)) continue;
            ++candidates;
            const Slack sj = minimalSlack(det.vertices, j, row.weights);
            if (!slack || sj.s < slack->s) slack = sj, best = j;
        }
        if (!slack) slack = minimalSlack(det.vertices, best, row.weights);
        const Point& pv = det.vertices[best];
        const double near = regionMargin(det.vertices, best, row.weights, 0.005).t;
        const double wide = regionMargin(det.vertices, best, row.weights, 0.01).t;
        const Vec w = normalised(row.weights);
        std::printf("| %zu | %zu | %s | %s | %.4f | %.2e | %.2e | %.4f | %s | %.2e |\n", k + 1, candidates,
                    formatVector(pv.value).c_str(), formatVector(pv.outcomes).c_str(), maxDiff(pv.value, row.value),
                    near, wide, slack->s, formatVector(slack->w, 3).c_str(), dot(w, ours.value) - dot(w, pv.value));
    }
    std::printf("\n");
}

void printRandom(const std::string& name, const PlanData& d) {
    std::vector<Vec> distinct;
    for (const auto& p : d.random) {
        bool seen = false;
        for (const auto& q : distinct) seen |= maxDiff(p.value, q) <= kSame;
        if (!seen) distinct.push_back(p.value);
    }
    std::vector<Vec> all;
    for (const auto& p : d.random) all.push_back(p.value);
    const std::size_t dominated = poplar::planner::dominatedPairs(all).size();

    // Random-weight policies that are vertices, and how far the others rise above the front at their own weight.
    std::size_t onVertex = 0;
    for (const auto& r : distinct) {
        bool found = false;
        for (const auto& v : d.vertices) found |= maxDiff(v.value, r) <= kSame;
        onVertex += found;
    }
    double excess = 0;
    for (const auto& p : d.random) {
        double front = -std::numeric_limits<double>::infinity();
        for (const auto& v : d.vertices) front = std::max(front, dot(p.weights, v.value));
        excess = std::max(excess, dot(p.weights, p.value) - front);
    }

    std::vector<Vec> freeDistinct;
    for (const auto& v : distinct) freeDistinct.push_back(project(v, d.freeObjectives));
    const std::size_t n = d.freeObjectives.size();
    double farthest = 0, regret = 0;
    std::size_t missed = 0, farthestVertex = 0;
    for (std::size_t k = 0; k < d.vertices.size(); ++k) {
        const Vec& v = d.vertices[k].value;
        double best = std::numeric_limits<double>::infinity();
        bool found = false;
        for (const auto& r : distinct) {
            best = std::min(best, distance(v, r));
            found |= maxDiff(v, r) <= kSame;
        }
        missed += !found;
        if (best > farthest) farthest = best, farthestVertex = k;
        if (found) continue;
        // The largest weighted-value loss of the random set at weights where this vertex is optimal.
        const LpResult lp = bestMargin(project(v, d.freeObjectives), freeDistinct, Vec(n, 0.0), Vec(n, 1.0), true);
        regret = std::max(regret, lp.t);
    }
    std::printf("| %s | %.0e (%.1e) | %llu | %zu | %zu | %zu | %zu | %.1e | %zu | %zu | %.4f | %s | %.2e |\n",
                name.c_str(), d.epsilon, d.gap, static_cast<unsigned long long>(d.seed), d.random.size(),
                distinct.size(), dominated, onVertex, excess, d.vertices.size(), missed, farthest,
                formatVector(d.vertices[farthestVertex].value).c_str(), regret);
}

void printRandomSection(const std::vector<std::pair<std::string, PlanData>>& plans) {
    std::printf("## Random weights against the exact front\n\n");
    std::printf(
        "Weights are uniform on the simplex (poplar::planner::randomWeights). *Distinct*: distinct value vectors. "
        "*Dominated*: pairs (i, j) where policy i dominates policy j (poplar::planner::dominatedPairs). *On a "
        "vertex*: distinct random-weight values that are front vertices. *Excess*: the largest w.v_random - "
        "max over the vertices of w.v at a random policy's own weight w (at most the front's certified gap). "
        "*Missed*: vertices that no random weight gives. *Farthest*: the largest Euclidean distance from a "
        "vertex to the nearest random-weight value vector, and that vertex. *Regret*: the largest loss in "
        "weighted value, max over w of [max over the front - max over the random policies], w over the "
        "non-constant objectives summing to 1.\n\n");
    std::printf(
        "| plan | front eps (gap) | seed | weights | distinct | dominated | on a vertex | excess | vertices | "
        "missed | farthest | farthest vertex | regret |\n");
    std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n");
    for (const auto& [name, plan] : plans) printRandom(name, plan);
    std::printf("\n");
}

void printClaims(const PlanData& det, const PlanData& sto, const char* detPath) {
    std::printf("## Qualitative claims\n\n");
    double maxP1 = 0;
    for (const auto& v : det.vertices) maxP1 = std::max(maxP1, v.outcomes[0]);
    std::printf(
        "- P(p1) < 0.25 for every policy (deterministic bee): the largest P(p1) over the %zu front vertices "
        "is %.4f (the maximum over all policies: the front contains the P(p1)-optimal vertex).\n",
        det.vertices.size(), maxP1);
    double maxP4 = 0;
    std::vector<Vec> rows;
    for (const auto& row : kTableOne) {
        const Point& p = weightedFor(det, row.weights, detPath);
        maxP4 = std::max(maxP4, p.outcomes[3]);
        rows.push_back(p.value);
    }
    std::printf("- P(p4) < 0.05 in every Table I row: our largest is %.4f.\n", maxP4);
    std::printf("- No Table I value vector dominates another: %zu dominated pairs among ours.\n",
                poplar::planner::dominatedPairs(rows).size());
    for (std::size_t k : {0u, 2u}) {
        const Point& p = weightedFor(det, kTableOne[k].weights, detPath);
        std::printf("- Row %zu (w2 ~ w3): V3 - V2 = %.4f (ours), %.2f (paper).\n", k + 1, p.value[2] - p.value[1],
                    kTableOne[k].value[2] - kTableOne[k].value[1]);
    }
    double stoMaxP1 = 0;
    for (const auto& v : sto.vertices) stoMaxP1 = std::max(stoMaxP1, v.outcomes[0]);
    std::printf("- Stochastic bee: the largest P(p1) over the %zu front vertices is %.4f.\n\n", sto.vertices.size(),
                stoMaxP1);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s DET_PLAN_JSON STO_PLAN_JSON [MORE_PLAN_JSON...]\n", argv[0]);
        return 2;
    }
    try {
        std::vector<std::pair<std::string, PlanData>> plans;
        for (int i = 1; i < argc; ++i) plans.emplace_back(argv[i], loadPlan(argv[i]));
        const PlanData& det = plans[0].second;
        const PlanData& sto = plans[1].second;
        printSizes(det, sto);
        printEqual(det, sto, argv[1], argv[2]);
        printTableOne(det, argv[1]);
        printRandomSection(plans);
        printClaims(det, sto, argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "paper_tables: %s\n", e.what());
        return 2;
    }
    return 0;
}
