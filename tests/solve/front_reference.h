#pragma once
// Reference Pareto vertices of a finite point set (an LP per point, independent of the planner's LPs) and the
// check that a computed front has exactly these vertices.

#include <glpk.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include "poplar/solve/pareto.h"

namespace poplar::test {

/// The largest total gain sum over the axes of (q - pts[p]) over the points q >= pts[p] (on every axis, within
/// 1e-10) that are convex combinations of `pts` (without pts[p] itself when `others`); nothing when there is no
/// such point. A feasibility LP written here, independent of the planner's LPs.
inline std::optional<double> coverGain(const std::vector<std::vector<double>>& pts, std::size_t p,
                                       const std::vector<std::size_t>& axes, bool others) {
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MAX);
    const int m = int(pts.size());
    glp_add_cols(lp, m);
    for (int j = 1; j <= m; ++j) {
        glp_set_col_bnds(lp, j, others && j - 1 == int(p) ? GLP_FX : GLP_LO, 0.0, 0.0);
        double sum = 0;
        for (std::size_t a : axes) sum += pts[j - 1][a];
        glp_set_obj_coef(lp, j, sum);
    }
    glp_add_rows(lp, int(axes.size()) + 1);
    std::vector<int> idx(m + 1);
    std::vector<double> val(m + 1);
    for (int j = 1; j <= m; ++j) idx[j] = j, val[j] = 1.0;
    glp_set_mat_row(lp, 1, m, idx.data(), val.data());
    glp_set_row_bnds(lp, 1, GLP_FX, 1.0, 1.0);
    for (std::size_t a = 0; a < axes.size(); ++a) {
        for (int j = 1; j <= m; ++j) val[j] = pts[j - 1][axes[a]];
        glp_set_mat_row(lp, int(a) + 2, m, idx.data(), val.data());
        glp_set_row_bnds(lp, int(a) + 2, GLP_LO, pts[p][axes[a]] - 1e-10, 0.0);
    }
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;  // GLPK 5.0's presolver misreports some infeasible LPs as optimal
    std::optional<double> gain;
    if (glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT) {
        double own = 0;
        for (std::size_t a : axes) own += pts[p][a];
        gain = glp_get_obj_val(lp) - own;
    }
    glp_delete_prob(lp);
    return gain;
}

/// True when p is weakly dominated by a convex combination of the other points (over the given axes): then p is
/// not a vertex of the convex Pareto front.
inline bool coveredByOthers(const std::vector<std::vector<double>>& pts, std::size_t p,
                            const std::vector<std::size_t>& axes) {
    return coverGain(pts, p, axes, true).has_value();
}

inline std::vector<std::vector<double>> distinct(const std::vector<std::vector<double>>& pts) {
    std::vector<std::vector<double>> out;
    for (const auto& p : pts) {
        bool seen = false;
        for (const auto& q : out) {
            double d = 0;
            for (std::size_t i = 0; i < p.size(); ++i) d = std::max(d, std::abs(p[i] - q[i]));
            seen |= d < 1e-9;
        }
        if (!seen) out.push_back(p);
    }
    return out;
}

inline bool near(const std::vector<double>& a, const std::vector<double>& b, double tol) {
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > tol) return false;
    return true;
}

/// Checks that the front's vertices are exactly the points of `brute` (distinct value vectors of every
/// deterministic policy) that no convex combination of the others covers over the front's free objectives;
/// returns the number of reference vertices.
inline std::size_t checkFrontVertices(const planner::Front& front, const std::vector<std::vector<double>>& brute) {
    std::vector<std::vector<double>> reference;
    for (std::size_t i = 0; i < brute.size(); ++i)
        if (!coveredByOthers(brute, i, front.freeObjectives)) reference.push_back(brute[i]);
    if (front.freeObjectives.empty()) reference = {front.vertices[0].value};
    REQUIRE(front.vertices.size() == reference.size());
    for (const auto& v : front.vertices) {
        bool match = false;
        for (const auto& r : reference) match |= near(v.value, r, 1e-9);
        CHECK(match);
    }
    return reference.size();
}

/// Checks that two fronts are bit for bit the same: vertices (values, outcomes, weights, the chosen row of every
/// state with rows), gap and solves.
template <class IsGoal>
void checkSameFront(const planner::Front& a, const planner::Front& b, planner::StateId states, IsGoal isGoal) {
    CHECK(a.gap == b.gap);
    CHECK(a.solves == b.solves);
    CHECK(a.freeObjectives == b.freeObjectives);
    CHECK(a.constantValues == b.constantValues);
    REQUIRE(a.vertices.size() == b.vertices.size());
    for (std::size_t k = 0; k < a.vertices.size(); ++k) {
        CHECK(a.vertices[k].value == b.vertices[k].value);
        CHECK(a.vertices[k].outcomes == b.vertices[k].outcomes);
        CHECK(a.vertices[k].weights == b.vertices[k].weights);
        for (planner::StateId x = 0; x < states; ++x)
            if (!isGoal(x)) CHECK(a.vertices[k].policy.chosenRow(x) == b.vertices[k].policy.chosenRow(x));
    }
}

}  // namespace poplar::test
