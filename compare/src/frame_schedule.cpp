#include "ressort/compare/frame_schedule.hpp"

#include <cmath>

namespace ressort::compare {

std::vector<std::int64_t> frame_steps(double duration, double frame_rate, double h) {
  const std::int64_t total = std::llround(duration / h);
  const double tolerance = 1e-9 * h;
  std::vector<std::int64_t> steps{0};
  // The largest k whose frame time k / frame_rate has been reached at time t.
  const auto frame_index = [&](double t) { return std::floor((t + tolerance) * frame_rate); };
  double last = frame_index(0.0);
  for (std::int64_t n = 1; n <= total; ++n) {
    const double k = frame_index(static_cast<double>(n) * h);
    if (k > last) {
      steps.push_back(n);
      last = k;
    }
  }
  return steps;
}

}  // namespace ressort::compare
