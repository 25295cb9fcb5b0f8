#pragma once
/// \file
/// The names of the three stochastic orders (orders.h makes their objectives).

#include <array>
#include <string_view>

#include "poplar/base/errors.h"

namespace poplar::planner {

enum class StochasticOrder { weak, weakStar, strong };

/// The three orders, in the enum's order.
inline constexpr std::array<StochasticOrder, 3> kStochasticOrders = {StochasticOrder::weak, StochasticOrder::weakStar,
                                                                     StochasticOrder::strong};

/// "weak", "weak-star" or "strong".
const char* toString(StochasticOrder order);

/// The order named `text` (as toString writes it); throws InputError at `where` naming the accepted names.
StochasticOrder parseStochasticOrder(std::string_view text, const base::SourceLocation& where = {});

}  // namespace poplar::planner
