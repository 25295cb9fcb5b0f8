#pragma once
// Checks shared by the tests of the rollout engine (tests/rollout) and of the garden's physics rollouts
// (tests/garden): a policy that visits many state-action pairs, rollout options, binomial frequency checks and the
// comparison of two runs' records and trajectories.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

#include "poplar/product/product.h"
#include "poplar/rollout/rollout.h"
#include "poplar/solve/policy.h"

namespace poplar::test {

/// The uniform random policy over each state's rows (a stochastic policy that visits many state-action pairs).
inline planner::Policy uniformPolicy(const planner::Product& product) {
    const auto& m = product.model;
    std::vector<double> prob(m.numRows(), 0.0);
    for (planner::StateId x = 0; x < m.numStates(); ++x)
        for (planner::RowId r = m.rowBegin(x); r < m.rowEnd(x); ++r) prob[r] = 1.0 / m.numChoices(x);
    return planner::Policy::stochastic(m, prob);
}

inline sim::RolloutOptions rolloutOptions(std::uint64_t rollouts, int threads, std::uint64_t blockSize,
                                          std::uint64_t seed = 7) {
    sim::RolloutOptions o;
    o.seed = seed;
    o.rollouts = rollouts;
    o.threads = threads;
    o.blockSize = blockSize;
    return o;
}

/// |frequency - p| within `z` standard errors of a binomial proportion, per class; an impossible class
/// (p = 0) must not occur at all.
inline void requireFrequencies(const std::vector<std::uint64_t>& counts, const std::vector<double>& predicted,
                               double z) {
    const double n = static_cast<double>(std::accumulate(counts.begin(), counts.end(), std::uint64_t{0}));
    REQUIRE(counts.size() == predicted.size());
    for (std::size_t c = 0; c < counts.size(); ++c) {
        INFO("class " << c << ": " << counts[c] << " of " << n << ", predicted " << predicted[c]);
        if (predicted[c] <= 0) {
            CHECK(counts[c] == 0);
            continue;
        }
        const double se = std::sqrt(predicted[c] * (1 - predicted[c]) / n);
        CHECK(std::abs(counts[c] / n - predicted[c]) <= z * se);
    }
}

/// The world-independent part of two trajectories is equal.
inline bool sameTrajectory(const sim::Trajectory& a, const sim::Trajectory& b) {
    return a.productStates == b.productStates && a.pdfaStates == b.pdfaStates && a.actions == b.actions &&
           a.labels == b.labels;
}

using SameTrajectory = std::function<bool(const sim::Trajectory&, const sim::Trajectory&)>;

/// Rollouts whose (record, trajectory) differ between two runs; `same` compares trajectories.
inline std::size_t differences(const sim::RolloutSummary& a, const sim::RolloutSummary& b,
                               const SameTrajectory& same = sameTrajectory) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < a.records.size(); ++i)
        out += !(a.records[i] == b.records[i]) || !same(a.trajectories[i], b.trajectories[i]);
    return out;
}

}  // namespace poplar::test
