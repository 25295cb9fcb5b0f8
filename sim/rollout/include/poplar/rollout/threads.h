#pragma once
/// \file
/// How many threads a command uses when none are asked for. Results never depend on it (rollout i depends only
/// on (seed, i); the solver's batches are combined in a fixed order).

namespace poplar::sim {

/// One thread per core (std::thread::hardware_concurrency(), at least 1).
int defaultThreads();

/// `requested` when positive, else defaultThreads().
int threadsOrDefault(int requested);

}  // namespace poplar::sim
