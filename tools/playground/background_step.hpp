#pragma once
// One frame's physics on a second thread while the main thread draws the frame before: on two
// cores a frame then costs about max(physics, drawing) instead of their sum
// (README.md, "Playground": frame loop). The world must not be read by anyone else until
// join(): the caller captures what it draws before starting the step.

#include <exception>
#include <functional>
#include <thread>
#include <utility>

#include "frame_stats.hpp"

namespace ressort::playground {

class BackgroundStep {
 public:
  /// Starts `step` on its own thread.
  explicit BackgroundStep(std::function<void()> step)
      : thread_([this, step = std::move(step)] {
          const double t0 = now_s();
          try {
            step();
          } catch (...) {
            error_ = std::current_exception();
          }
          seconds_ = now_s() - t0;
        }) {}
  BackgroundStep(const BackgroundStep&) = delete;
  BackgroundStep& operator=(const BackgroundStep&) = delete;
  ~BackgroundStep() {
    if (thread_.joinable()) thread_.join();
  }

  /// Waits for the step; rethrows what it threw; returns how long it took, s.
  double join() {
    thread_.join();
    if (error_) std::rethrow_exception(error_);
    return seconds_;
  }

 private:
  std::exception_ptr error_;
  double seconds_ = 0.0;
  std::thread thread_;  // last: started once the members it writes exist
};

}  // namespace ressort::playground
