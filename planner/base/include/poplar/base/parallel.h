#pragma once
/// \file
/// Deterministic splitting of index ranges over threads: the ranges depend only on the count and the number of
/// chunks, never on the number of threads, so results assembled in chunk order are the same for any thread count.

#include <cstddef>
#include <functional>

namespace poplar::base {

/// Runs fn(chunk, begin, end) for each of `chunks` contiguous ranges that split [0, count) into near-equal parts
/// (chunk k is [k * count / chunks, (k + 1) * count / chunks)), on up to `threads` threads including the caller.
/// Empty ranges are skipped. The first exception thrown by fn is rethrown after all threads have stopped.
void forEachRange(std::size_t count, std::size_t chunks, std::size_t threads,
                  const std::function<void(std::size_t chunk, std::size_t begin, std::size_t end)>& fn);

}  // namespace poplar::base
