#pragma once
/// \file
/// How much memory a build may take: the default budget checked before large allocations (the garden MDP, the
/// product's index), and its text for messages.

#include <cstdint>
#include <string>

namespace poplar::base {

/// The default budget in bytes: the machine's physical memory, or the address-space limit (`ulimit -v`) when it
/// is smaller. UINT64_MAX when neither is known.
std::uint64_t defaultMemoryBudget();

/// The budget for a `--max-memory` value in MiB: that many bytes, or defaultMemoryBudget() for 0.
std::uint64_t memoryBudget(std::uint64_t maxMemoryMiB);

/// "123.4 MiB".
std::string formatMiB(std::uint64_t bytes);

}  // namespace poplar::base
