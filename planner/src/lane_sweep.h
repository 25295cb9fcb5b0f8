#pragma once
// The exact backward sweep of an acyclic product for up to 8 weight vectors at once ("lanes"): one pass over
// the transitions serves every lane, and each lane's arithmetic is exactly that of a single-lane sweep.

#include <cstdint>
#include <vector>

#include "poplar/planner/product.h"

namespace poplar::planner::detail {

inline constexpr std::size_t kMaxLanes = 8;
using LaneMask = std::uint8_t;  // bit k: lane k

struct LaneSweepResult {
    std::vector<std::vector<RowId>> choice;  // per lane: chosen row per state
};

/// Sweeps in reverse topological `order` maximising, per lane, the expected goal reward `rewards[k][class]`
/// (at most kMaxLanes lanes). The lowest row within `tol` of the best wins. With `allowed`, row r competes in
/// lane k only if bit k of allowed[r] is set; with `optimal`, bit k of optimal[r] is set when r is within tol
/// of the best in lane k.
LaneSweepResult laneSweep(const Product& product, const std::vector<StateId>& order,
                          const std::vector<std::vector<double>>& rewards, const std::vector<LaneMask>* allowed,
                          std::vector<LaneMask>* optimal, double tol);

/// The class distribution at x0 of the deterministic policy `choice` (a row per state) on the acyclic product:
/// the probability mass of x0 pushed forward along the chosen rows in topological `order`. It touches only the
/// chosen rows, once, which is a fraction of the sweep's work (the sweep reads every row).
std::vector<double> forwardOutcomes(const Product& product, const std::vector<StateId>& order,
                                    const std::vector<RowId>& choice);

}  // namespace poplar::planner::detail
