#pragma once
/// \file
/// One run of ressort or Bullet from a scene's initial state at a step h: recorded at given
/// steps with every step checked by a FailureMonitor, and timed. Comparisons and work-precision
/// sweeps are made of these.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ressort/compare/bullet_network.hpp"
#include "ressort/compare/failure_monitor.hpp"
#include "ressort/compare/metrics.hpp"
#include "ressort/compare/reference.hpp"
#include "ressort/compare/run_spec.hpp"
#include "ressort/compare/stop.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::compare {

/// One run's outcome.
struct RunResult {
  RunSpec spec;                                 ///< engine and scheme
  double dt = 0.0;                              ///< step, s
  std::int64_t planned_steps = 0;               ///< round(duration / dt)
  std::int64_t steps = 0;                       ///< steps taken (fewer after a failure)
  double wall_s_per_step = 0.0;                 ///< median over the timing repeats, s
  std::vector<double> wall_s_per_step_repeats;  ///< each repeat's time per step, s
  /// ok, or the first failure the FailureMonitor saw (non-finite, out-of-bounds, bbox-growth,
  /// energy-rise), for both engines alike; outputs print run_status_name()
  RunStatus status = RunStatus::ok;
  std::string message;  ///< one line about the failure, or empty
  std::string solver;   ///< e.g. CG iterations per step of implicit-euler, or empty
  /// ressort's F(x, v) evaluations over the recorded steps (World::force_evaluations());
  /// none for Bullet, which does not report its own
  std::optional<std::int64_t> force_evaluations;
  Trajectory trajectory;              ///< sampled frames (up to a failure)
  std::vector<FrameMetrics> metrics;  ///< per frame, against the reference
  /// rms_error of the last frame sampled; NaN when there is no reference (ReferenceKind::none)
  double final_rms_error = 0.0;
  double max_rms_error = 0.0;  ///< largest rms_error over the frames sampled; NaN as above
  /// Scenes whose bodies collide (scene::bodies_collide), filled by run_comparison(): the
  /// intersecting pairs of the bodies' drawn triangles at each sampled frame, counted by the
  /// independent exact test (intersections.hpp; compare/README.md §14). Empty otherwise.
  std::vector<std::int64_t> intersections;
  /// The same scenes: each body's centre-of-mass height along −g (z without gravity) at the last
  /// sampled frame, m, in scene body order. Empty otherwise.
  std::vector<double> final_heights;
};

/// Runs `spec` at step h for steps[back()] steps, recording the frames at `steps` (steps[0] =
/// 0). Each step is checked by a FailureMonitor with the scene's guard settings (ressort's own
/// guard is off, so both engines are judged alike) and the run stops at the first failure.
/// Each step() call is timed alone; their mean is the first entry of wall_s_per_step_repeats.
/// Fills spec, dt, steps, status, message, solver, force_evaluations and trajectory; leaves the
/// metrics to the caller. `options` carries Bullet's settings (classic stiffness scale
/// included). `stop` is polled after each recorded frame: once it answers true the run ends
/// there, status RunStatus::interrupted, its trajectory complete up to that frame.
RunResult record_run(const scene::Scene& scene, const RunSpec& spec, double h,
                     const std::vector<std::int64_t>& steps, const BulletOptions& options,
                     const StopRequest& stop = {});

/// A timing repeat: `steps` steps of `spec` at h from the initial state with nothing else (no
/// sampling, no checks), s per step. Polls `stop` every kStopPollSteps steps and throws
/// Stopped when it answers true.
double time_run(const scene::Scene& scene, const RunSpec& spec, double h, std::int64_t steps,
                const BulletOptions& options, const StopRequest& stop = {});

/// Steps between two polls of a timing repeat's StopRequest: its cost (an atomic load behind a
/// std::function, a few ns) is then under 1% of even a two-particle step.
inline constexpr std::int64_t kStopPollSteps = 16;

}  // namespace ressort::compare
