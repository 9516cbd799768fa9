// SPDX-License-Identifier: MIT
#pragma once
/// \file Wall and CPU time for the benchmark programs' tables.

#include <chrono>
#include <ctime>

namespace tandem::bench {

using Clock = std::chrono::steady_clock;

/// Wall milliseconds since `t`.
inline double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// CPU milliseconds of this process since `c0` (std::clock).
inline double cpu_ms_since(std::clock_t c0) {
  return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

}  // namespace tandem::bench
