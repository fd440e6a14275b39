#pragma once
// Private to ressort::compare: wall-clock timing of runs and the median of their repeats
// (compare/README.md: every time in a report is the median of its repeats).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace ressort::compare::detail {

using Clock = std::chrono::steady_clock;

/// Seconds of wall-clock time since `start`.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The median of `v` (the mean of the two middle values for an even count); NaN when empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace ressort::compare::detail
