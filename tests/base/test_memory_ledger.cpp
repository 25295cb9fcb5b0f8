// The memory ledger: bytes counted before they are allocated, released when freed, refused above the budget with
// a message naming the file, what would be allocated, how much, what is held and the budget.
#include <catch2/catch.hpp>

#include "poplar/base/errors.h"
#include "poplar/base/memory_ledger.h"

using namespace poplar::base;

TEST_CASE("the ledger counts what is held and its peak", "[memory]") {
    MemoryLedger ledger(10 << 20, {"g.yaml", 3, "garden"}, 1 << 20);
    CHECK(ledger.held() == 1u << 20);
    ledger.allocate("a", 4 << 20);
    ledger.release(3 << 20);
    ledger.allocate("b", 2 << 20);
    CHECK(ledger.held() == 4u << 20);
    CHECK(ledger.peak() == 5u << 20);
    ledger.allocate("c", 6 << 20);  // exactly the budget
    CHECK(ledger.held() == ledger.budget());
}

TEST_CASE("the ledger refuses what would exceed the budget and counts nothing then", "[memory]") {
    MemoryLedger ledger(10 << 20, {"g.yaml", 3, "garden"}, 4 << 20);
    CHECK_THROWS_MATCHES(ledger.allocate("the sweep core", (6 << 20) + 1), LimitError,
                         Catch::Matchers::Message("g.yaml:3: garden: the sweep core needs up to 6.0 MiB beside the "
                                                  "4.0 MiB already counted: 10.0 MiB in all, more than the limit of "
                                                  "10.0 MiB (--max-memory; default: the machine's memory or ulimit "
                                                  "-v); use a smaller MDP or PDFA"));
    CHECK(ledger.held() == 4u << 20);
    CHECK_THROWS_AS(ledger.allocate("everything", UINT64_MAX), LimitError);  // no wrap-around
    CHECK(ledger.peak() == 4u << 20);
}
