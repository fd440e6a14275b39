#pragma once
/// \file
/// Frame times split into physics (World::step) and drawing (GL + panel), for the panel's
/// read-out and the headless run's report.

#include <chrono>
#include <vector>

namespace ressort::playground {

class FrameStats {
 public:
  /// Records one frame's two parts, s.
  void add(double physics_s, double draw_s);
  /// Medians over every frame recorded (NaN if none), s: the report a headless run prints,
  /// robust to the first frames' shader compiles and to other processes on the machine.
  double median_physics() const;
  double median_draw() const;
  /// Running averages over about the last 30 frames, s (the panel's read-out).
  double recent_physics() const { return recent_physics_; }
  double recent_draw() const { return recent_draw_; }

 private:
  std::vector<double> physics_, draw_;
  double recent_physics_ = 0.0, recent_draw_ = 0.0;
};

/// Seconds since an arbitrary start, monotonic.
inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace ressort::playground
