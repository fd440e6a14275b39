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
  /// Records the wall-clock time from one frame's start to the next's, s: where physics and
  /// drawing overlap (the playground's frame loop) the frame rate is 1 / this, not 1 / their sum.
  void add_period(double frame_s);
  double median_period() const;  ///< NaN if no period was recorded
  /// Running averages over about the last 30 frames, s (the panel's read-out).
  double recent_physics() const { return recent_physics_; }
  double recent_draw() const { return recent_draw_; }
  /// The recent frame period, s, or physics + drawing where no period is recorded.
  double recent_period() const {
    return periods_.empty() ? recent_physics_ + recent_draw_ : recent_period_;
  }

 private:
  std::vector<double> physics_, draw_, periods_;
  double recent_physics_ = 0.0, recent_draw_ = 0.0, recent_period_ = 0.0;
};

/// Seconds since an arbitrary start, monotonic.
inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace ressort::playground
