// The memory budget: --max-memory's MiB, or the machine's memory capped by the address-space limit.
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <cstdint>

#include "poplar/base/memory_budget.h"

using namespace poplar::base;

TEST_CASE("memory budgets are given in MiB, and 0 is the default budget", "[memory]") {
    CHECK(memoryBudget(1) == 1048576u);
    CHECK(memoryBudget(3000) == 3000ull * 1048576u);
    CHECK(memoryBudget(0) == defaultMemoryBudget());
    CHECK(memoryBudget(UINT64_MAX) == UINT64_MAX);  // saturates instead of wrapping
}

TEST_CASE("the default budget is at most the address-space limit", "[memory]") {
    rlimit limit{};
    REQUIRE(::getrlimit(RLIMIT_AS, &limit) == 0);
    if (limit.rlim_cur != RLIM_INFINITY) CHECK(defaultMemoryBudget() <= limit.rlim_cur);
    CHECK(defaultMemoryBudget() > (std::uint64_t{64} << 20));  // any machine that runs the suite has 64 MiB
}

TEST_CASE("formatMiB prints one decimal", "[memory]") {
    CHECK(formatMiB(0) == "0.0 MiB");
    CHECK(formatMiB(1048576) == "1.0 MiB");
    CHECK(formatMiB(3 * 1048576 / 2) == "1.5 MiB");
}
