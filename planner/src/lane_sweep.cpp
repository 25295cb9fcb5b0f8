#include "lane_sweep.h"

#include <algorithm>
#include <array>
#include <limits>

#include "poplar/planner/errors.h"

namespace poplar::planner::detail {

namespace {

template <std::size_t K>
LaneSweepResult run(const Product& p, const std::vector<StateId>& order,
                    const std::vector<std::vector<double>>& rewards, const std::vector<LaneMask>* allowed,
                    std::vector<LaneMask>* optimal, double tol) {
    const SparseModel& m = p.model;
    const std::size_t n = m.numStates();
    const std::size_t lanes = rewards.size();
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    const auto* col = m.column().data();
    const auto* prob = m.prob().data();
    const auto* rowStart = m.rowStart().data();

    std::vector<double> value(n * K, 0.0);
    std::vector<RowId> choice(n * K, 0);
    if (optimal) optimal->assign(m.numRows(), 0);
    std::vector<double> q;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const StateId s = *it;
        double* vs = &value[std::size_t(s) * K];
        if (p.isGoal(s)) {
            const std::uint32_t c = p.goalClass[s];
            for (std::size_t k = 0; k < K; ++k) vs[k] = rewards[std::min(k, lanes - 1)][c];
            continue;
        }
        const RowId begin = m.rowBegin(s), end = m.rowEnd(s);
        q.resize(std::size_t(end - begin) * K);
        std::array<double, K> best;
        best.fill(kNone);
        for (RowId r = begin; r < end; ++r) {
            std::array<double, K> acc{};
            for (auto e = rowStart[r]; e < rowStart[r + 1]; ++e) {
                const double pe = prob[e];
                const double* vt = &value[std::size_t(col[e]) * K];
                for (std::size_t k = 0; k < K; ++k) acc[k] += pe * vt[k];
            }
            double* qr = &q[std::size_t(r - begin) * K];
            const LaneMask mask = allowed ? (*allowed)[r] : LaneMask(0xff);
            for (std::size_t k = 0; k < K; ++k) {
                qr[k] = ((mask >> k) & 1u) ? acc[k] : kNone;
                best[k] = std::max(best[k], qr[k]);
            }
        }
        RowId* cs = &choice[std::size_t(s) * K];
        for (std::size_t k = 0; k < K; ++k) {
            RowId pick = begin;
            while (q[std::size_t(pick - begin) * K + k] < best[k] - tol) ++pick;
            cs[k] = pick;
            vs[k] = q[std::size_t(pick - begin) * K + k];
        }
        if (optimal)
            for (RowId r = begin; r < end; ++r) {
                LaneMask mask = 0;
                for (std::size_t k = 0; k < K; ++k)
                    if (q[std::size_t(r - begin) * K + k] >= best[k] - tol) mask |= LaneMask(1u << k);
                (*optimal)[r] = mask;
            }
    }
    LaneSweepResult out;
    for (std::size_t k = 0; k < lanes; ++k) {
        std::vector<RowId> ck(n);
        for (std::size_t s = 0; s < n; ++s) ck[s] = choice[s * K + k];
        out.choice.push_back(std::move(ck));
    }
    return out;
}

}  // namespace

LaneSweepResult laneSweep(const Product& product, const std::vector<StateId>& order,
                          const std::vector<std::vector<double>>& rewards, const std::vector<LaneMask>* allowed,
                          std::vector<LaneMask>* optimal, double tol) {
    POPLAR_ASSERT(!rewards.empty() && rewards.size() <= kMaxLanes, "1 to 8 lanes");
    if (rewards.size() == 1) return run<1>(product, order, rewards, allowed, optimal, tol);
    if (rewards.size() <= 4) return run<4>(product, order, rewards, allowed, optimal, tol);
    return run<8>(product, order, rewards, allowed, optimal, tol);
}

std::vector<double> forwardOutcomes(const Product& product, const std::vector<StateId>& order,
                                    const std::vector<RowId>& choice) {
    const SparseModel& m = product.model;
    std::vector<double> mass(m.numStates(), 0.0);
    std::vector<double> outcomes(product.numClasses, 0.0);
    mass[m.initial()] = 1.0;
    const auto* col = m.column().data();
    const auto* prob = m.prob().data();
    const auto* rowStart = m.rowStart().data();
    for (const StateId s : order) {  // every predecessor of s comes before s
        const double ms = mass[s];
        if (ms == 0.0) continue;
        if (product.isGoal(s)) {
            outcomes[product.goalClass[s]] += ms;
            continue;
        }
        for (auto e = rowStart[choice[s]]; e < rowStart[choice[s] + 1]; ++e) mass[col[e]] += ms * prob[e];
    }
    return outcomes;
}

}  // namespace poplar::planner::detail
