#include "poplar/base/memory_ledger.h"

#include "poplar/base/memory_budget.h"

namespace poplar::base {

void MemoryLedger::allocate(const std::string& what, std::uint64_t bytes) {
    const std::uint64_t total = held_ + bytes < held_ ? UINT64_MAX : held_ + bytes;
    if (total > budget_)
        throw LimitError(where_, what + " needs up to " + formatMiB(bytes) + " beside the " + formatMiB(held_) +
                                     " already counted: " + formatMiB(total) + " in all, more than the limit of " +
                                     formatMiB(budget_) +
                                     " (--max-memory; default: the machine's memory or ulimit -v); use a smaller "
                                     "MDP or PDFA");
    held_ = total;
    if (held_ > peak_) peak_ = held_;
}

}  // namespace poplar::base
