#include "poplar/base/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace poplar::base {

void forEachRange(std::size_t count, std::size_t chunks, std::size_t threads,
                  const std::function<void(std::size_t, std::size_t, std::size_t)>& fn) {
    if (count == 0 || chunks == 0) return;
    auto bound = [&](std::size_t k) { return k * count / chunks; };
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        for (std::size_t k; !failed && (k = next++) < chunks;) {
            const std::size_t begin = bound(k), end = bound(k + 1);
            if (begin == end) continue;
            try {
                fn(k, begin, end);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(errorMutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    const std::size_t helpers = std::min(std::max<std::size_t>(threads, 1), chunks) - 1;
    std::vector<std::thread> pool;
    pool.reserve(helpers);
    for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace poplar::base
