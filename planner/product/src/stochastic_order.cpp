#include "poplar/product/stochastic_order.h"

#include <string>

namespace poplar::planner {

const char* toString(StochasticOrder order) {
    switch (order) {
        case StochasticOrder::weak:
            return "weak";
        case StochasticOrder::weakStar:
            return "weak-star";
        case StochasticOrder::strong:
            return "strong";
    }
    POPLAR_ASSERT(false, "unknown stochastic order");
    return "";
}

StochasticOrder parseStochasticOrder(std::string_view text, const base::SourceLocation& where) {
    for (StochasticOrder order : kStochasticOrders)
        if (text == toString(order)) return order;
    throw base::InputError(where, "'" + std::string(text) + "' is not a stochastic order (weak, weak-star or strong)");
}

}  // namespace poplar::planner
