#pragma once
// The CLI's exit codes (documented in the README).

#include <stdexcept>

namespace poplar::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;    ///< a verdict or a regression check failed
inline constexpr int kExitBadInput = 2;  ///< bad input or usage
inline constexpr int kExitInternal = 3;  ///< internal error

/// Thrown by a command after it wrote its outputs, when its verdict is FAIL (exit code 1).
class VerdictFailed : public std::runtime_error {
  public:
    VerdictFailed() : std::runtime_error("verdict failed") {}
};

}  // namespace poplar::cli
