#include "frame_stats.hpp"

#include <algorithm>
#include <cmath>

namespace ressort::playground {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

}  // namespace

void FrameStats::add(double physics_s, double draw_s) {
  physics_.push_back(physics_s);
  draw_.push_back(draw_s);
  constexpr double weight = 1.0 / 30.0;  // exponential average over ~30 frames
  recent_physics_ += weight * (physics_s - recent_physics_);
  recent_draw_ += weight * (draw_s - recent_draw_);
}

void FrameStats::add_period(double frame_s) {
  if (periods_.empty()) recent_period_ = frame_s;
  periods_.push_back(frame_s);
  recent_period_ += (1.0 / 30.0) * (frame_s - recent_period_);
}

double FrameStats::median_period() const { return median(periods_); }
double FrameStats::median_physics() const { return median(physics_); }
double FrameStats::median_draw() const { return median(draw_); }

}  // namespace ressort::playground
