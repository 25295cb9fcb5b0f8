#pragma once
// The stochastic orders straight from their definitions, by enumerating subsets of classes: independent ground
// truth for the orders' objectives and dominance. better[c] = the classes preferred to c (transitively closed).

#include <cstdint>
#include <utility>
#include <vector>

#include "poplar/product/orders.h"

namespace poplar::test {

using planner::ClassMask;
using planner::Dominance;
using planner::StochasticOrder;

inline ClassMask upOf(const std::vector<ClassMask>& better, std::uint32_t c) { return better[c] | (ClassMask{1} << c); }

inline ClassMask downOf(const std::vector<ClassMask>& better, std::uint32_t c) {
    ClassMask down = ClassMask{1} << c;
    for (std::uint32_t d = 0; d < better.size(); ++d)
        if ((better[d] >> c) & 1u) down |= ClassMask{1} << d;
    return down;
}

/// Every subset closed under "preferred to", by enumerating all subsets.
inline std::vector<ClassMask> bruteUpSets(const std::vector<ClassMask>& better) {
    std::vector<ClassMask> out;
    for (ClassMask s = 0; s < (ClassMask{1} << better.size()); ++s) {
        bool closed = true;
        for (std::uint32_t c = 0; c < better.size(); ++c)
            if ((s >> c) & 1u) closed = closed && (better[c] & ~s) == 0;
        if (closed) out.push_back(s);
    }
    return out;
}

inline std::size_t bruteAntichains(const std::vector<ClassMask>& better) {
    std::size_t count = 0;
    for (ClassMask s = 0; s < (ClassMask{1} << better.size()); ++s) {
        bool anti = true;
        for (std::uint32_t c = 0; c < better.size(); ++c)
            if ((s >> c) & 1u) anti = anti && (better[c] & s) == 0;
        count += anti;
    }
    return count;
}

inline double mass(const std::vector<double>& p, ClassMask set) {
    double sum = 0;
    for (std::size_t c = 0; c < p.size(); ++c)
        if ((set >> c) & 1u) sum += p[c];
    return sum;
}

/// a against b straight from the definition of each order: P(up(c)) >= for every c (weak), P(down(c)) <= for
/// every c (weak-star), P(U) >= for every up-set U (strong).
inline Dominance definedDominance(StochasticOrder order, const std::vector<ClassMask>& better,
                                  const std::vector<double>& a, const std::vector<double>& b, double tol = 1e-9) {
    std::vector<std::pair<double, double>> gains;  // (gain of a over b, ...) must all be >= 0
    for (std::uint32_t c = 0; c < better.size(); ++c) {
        if (order == StochasticOrder::weak) gains.emplace_back(mass(a, upOf(better, c)), mass(b, upOf(better, c)));
        if (order == StochasticOrder::weakStar)
            gains.emplace_back(mass(b, downOf(better, c)), mass(a, downOf(better, c)));
    }
    if (order == StochasticOrder::strong)
        for (ClassMask u : bruteUpSets(better)) gains.emplace_back(mass(a, u), mass(b, u));
    Dominance d{true, false};
    for (auto [x, y] : gains) {
        d.weakly = d.weakly && x >= y - tol;
        d.strictly = d.strictly || x > y + tol;
    }
    d.strictly = d.strictly && d.weakly;
    return d;
}

}  // namespace poplar::test
