#include "poplar/rollout/threads.h"

#include <algorithm>
#include <thread>

namespace poplar::sim {

int defaultThreads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

int threadsOrDefault(int requested) { return requested > 0 ? requested : defaultThreads(); }

}  // namespace poplar::sim
