// The solver's memory counting (SolverOptions::memory) on random models, stored (acyclic and cyclic) and implicit:
// the real heap peak while the solver is set up and (acyclic: one pass) its objective ranges computed, measured by
// counting every allocation of this test executable, stays within what the ledger counted; the ledger keeps at
// least the arrays the solver holds; a budget one byte below the counted peak is a LimitError, the peak itself is
// enough. Under AddressSanitizer, which owns operator new and delete, the heap is not counted (a replacement here
// mismatches its allocator): the sanitizer build checks the ledger alone, the Release build the heap as well.
#include <malloc.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "../product/random_models.h"
#include "poplar/base/errors.h"
#include "poplar/base/memory_ledger.h"
#include "poplar/base/random.h"
#include "poplar/model/mdp_rows.h"
#include "poplar/product/orders.h"
#include "poplar/product/product_space.h"
#include "poplar/solve/solver.h"
#include "small_models.h"

using namespace poplar;
using namespace poplar::planner;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountsHeap = false;
#else
constexpr bool kCountsHeap = true;
#endif

std::atomic<std::uint64_t> heapLive{0}, heapPeak{0};

#if !defined(__SANITIZE_ADDRESS__)
void* counted(std::size_t n) {
    void* p = std::malloc(n ? n : 1);
    if (!p) throw std::bad_alloc();
    const std::uint64_t live = heapLive += malloc_usable_size(p);
    for (std::uint64_t peak = heapPeak.load(); live > peak && !heapPeak.compare_exchange_weak(peak, live);) {
    }
    return p;
}

void uncounted(void* p) noexcept {
    if (!p) return;
    heapLive -= malloc_usable_size(p);
    std::free(p);
}
#endif

/// Small blocks the ledger leaves out: the visitors' scratch rows, messages, std::function state, the heap's
/// rounding of every block.
constexpr std::uint64_t kSlack = 64 << 10;

/// The heap's peak above its level at the start, while `work` runs.
template <class Work>
std::uint64_t heapPeakOf(Work&& work) {
    const std::uint64_t start = heapLive.load();
    heapPeak = start;
    work();
    return heapPeak.load() - start;
}

/// Sets the solver up with a ledger of `budget` (nothing held before) and computes its objective ranges; checks
/// that the solver's arrays are counted while it lives. Returns the ledger's peak.
template <class ProductModel>
std::uint64_t setUp(const ProductModel& product, const Objectives& objectives, std::uint64_t budget,
                    std::size_t threads) {
    base::MemoryLedger ledger(budget, {"model.tra", 1, ""});
    SolverOptions options;
    options.memory = &ledger;
    options.threads = threads;
    const WeightedSolver solver(product, objectives, options);
    CHECK(ledger.held() >= solver.setupBytes());
    if (solver.acyclic()) solver.objectiveRanges();  // cyclic: solves, counted by the plan (PlanMemory)
    CHECK(ledger.held() >= solver.setupBytes());
    return ledger.peak();
}

/// The three checks of the file on one product.
template <class ProductModel>
void checkCounting(const ProductModel& product, const Objectives& objectives, std::size_t threads) {
    std::uint64_t counted = 0;
    const std::uint64_t real = heapPeakOf([&] { counted = setUp(product, objectives, UINT64_MAX, threads); });
    if (kCountsHeap) CHECK(real <= counted + kSlack);
    CHECK_THROWS_AS(setUp(product, objectives, counted - 1, threads), base::LimitError);
    CHECK(setUp(product, objectives, counted, threads) == counted);
}

}  // namespace

#if !defined(__SANITIZE_ADDRESS__)
void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }
#endif

TEST_CASE("solver memory: the stored product's set-up is counted before it is allocated", "[memory]") {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
        base::CounterRng rng(seed, 71);
        const bool cyclic = seed % 3 == 2;
        const std::size_t classes = 2 + rng.below(3);
        const Product product = test::randomProduct(2000 + rng.below(3000), classes, cyclic, rng);
        std::vector<ClassMask> better(classes, 0);
        for (std::size_t c = 1; c < classes; ++c) better[c] = better[c - 1] | (ClassMask{1} << (c - 1));
        const Objectives objectives = test::makeObjectives(better);
        INFO("seed " << seed << (cyclic ? ", cyclic" : ", acyclic"));
        checkCounting(product, objectives, 1);
    }
}

TEST_CASE("solver memory: the implicit product's set-up is counted before it is allocated", "[memory]") {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
        base::CounterRng rng(seed, 72);
        const LabeledMdp mdp = test::randomLayeredMdp(6 + rng.below(6), 100 + rng.below(300), rng);
        const Pdfa pdfa = test::randomPdfa(rng);
        const StoredMdpRows rows(mdp);
        const ProductSpace space(rows, pdfa);
        const Objectives objectives = makeObjectives(pdfa);
        INFO("seed " << seed << ", " << space.numStates() << " product states");
        checkCounting(space, objectives, 1 + seed % 2);
    }
}
