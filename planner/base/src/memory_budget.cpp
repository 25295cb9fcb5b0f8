#include "poplar/base/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace poplar::base {

std::uint64_t defaultMemoryBudget() {
    std::uint64_t budget = UINT64_MAX;
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && pageSize > 0) budget = std::uint64_t(pages) * std::uint64_t(pageSize);
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        budget = std::min<std::uint64_t>(budget, limit.rlim_cur);
    return budget;
}

std::uint64_t memoryBudget(std::uint64_t maxMemoryMiB) {
    if (maxMemoryMiB == 0) return defaultMemoryBudget();
    return maxMemoryMiB > (UINT64_MAX >> 20) ? UINT64_MAX : maxMemoryMiB << 20;
}

std::string formatMiB(std::uint64_t bytes) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f MiB", double(bytes) / double(1u << 20));
    return buffer;
}

}  // namespace poplar::base
