#pragma once
/// \file
/// The bytes a job's large arrays hold, counted before each is allocated and checked against a memory budget in
/// one place, so that a model too large for the budget is refused (LimitError) instead of ending in
/// std::bad_alloc or being killed.

#include <cstdint>
#include <string>

#include "poplar/base/errors.h"

namespace poplar::base {

class MemoryLedger {
  public:
    /// A ledger that already holds `held` bytes (e.g. the model and the product, allocated before); LimitErrors
    /// name `where` (the model's file and line).
    MemoryLedger(std::uint64_t budget, SourceLocation where, std::uint64_t held = 0)
        : budget_(budget), where_(std::move(where)), held_(held), peak_(held) {}

    /// Counts `bytes` about to be allocated for `what`. Throws LimitError, naming what, its bytes, what is held
    /// already and the budget, when the sum would exceed the budget; nothing is counted then.
    void allocate(const std::string& what, std::uint64_t bytes);
    /// Uncounts `bytes` that were freed.
    void release(std::uint64_t bytes) { held_ -= bytes < held_ ? bytes : held_; }

    std::uint64_t budget() const { return budget_; }
    std::uint64_t held() const { return held_; }
    /// The most held at once.
    std::uint64_t peak() const { return peak_; }

  private:
    std::uint64_t budget_;
    SourceLocation where_;
    std::uint64_t held_, peak_;
};

}  // namespace poplar::base
