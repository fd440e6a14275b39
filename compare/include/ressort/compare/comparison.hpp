#pragma once
/// \file
/// Runs one scene in ressort (each listed integrator) and in Bullet (each listed mode) at the
/// same step, samples every run at the same frames, and measures each against the reference.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ressort/compare/bullet_mapping.hpp"
#include "ressort/compare/bullet_network.hpp"
#include "ressort/compare/classic_calibration.hpp"
#include "ressort/compare/metrics.hpp"
#include "ressort/compare/recorded_run.hpp"
#include "ressort/compare/reference.hpp"
#include "ressort/compare/run_spec.hpp"
#include "ressort/compare/stop.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::compare {

/// What to run.
struct ComparisonOptions {
  std::vector<RunSpec> runs;  ///< ressort and Bullet runs, in report order
  std::optional<double> dt;   ///< step h of every run, s; default the scene's dt
  /// Timing repeats per run (≥ 1). The first is the recorded run itself, each step() call
  /// timed alone (sampling and checks excluded); the others re-run the same steps with nothing
  /// else. The reported wall time per step is their median.
  int repeats = 3;
  /// Repeats after the first are run only while the run's stepping so far took less than this,
  /// s: an expensive run is timed fewer times (at least once); the count is reported.
  double timing_budget = 2.0;
  BulletOptions bullet;                     ///< adapter settings
  std::int64_t max_reference_refine = 256;  ///< finest rk4 reference step: h / this
  double reference_budget = 30.0;           ///< wall time the rk4 reference may take, s
  /// Called with one line as each stage ends (progress on the command line); may be empty.
  std::function<void(const std::string&)> progress;
  /// Polled between frames (stop.hpp). Once it answers true, the run in progress ends at its
  /// last frame (status interrupted; a timing repeat is dropped), the runs after it are not
  /// run, and the rk4 reference is not computed (an exact one still is, it costs nothing):
  /// Comparison::stopped says where.
  StopRequest stop;
};

/// A finished comparison.
struct Comparison {
  std::string scene;                                  ///< scene name
  std::filesystem::path source;                       ///< scene file
  double dt = 0.0;                                    ///< step of every run, s
  double duration = 0.0;                              ///< s
  double frame_rate = 0.0;                            ///< frames per simulated second
  int particles = 0;                                  ///< N
  int springs = 0;                                    ///< spring count
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the scene's g, m/s² (0 if none)
  std::vector<std::int64_t> frame_steps;              ///< sampled steps (frame_schedule.hpp)
  ErrorNorm norm;                               ///< diagonal, counted particles, tracked particle
  Reference reference;                          ///< what errors are measured against
  std::vector<FrameMetrics> reference_metrics;  ///< the reference's own frames (zero error)
  std::vector<RunResult> runs;                  ///< in the order of ComparisonOptions::runs
  std::vector<BulletMapping> mappings;          ///< one per Bullet mode run, in run order
  std::optional<ClassicCalibration> classic;    ///< when the classic world was run
  /// The scene's body names when its bodies collide (each run's intersections and
  /// final_heights are filled then); empty otherwise.
  std::vector<std::string> colliding_bodies;
  int threads = 1;             ///< force-pass threads of ressort's runs (WorldSettings::threads)
  int repeats = 0;             ///< timing repeats asked for (ComparisonOptions::repeats)
  double timing_budget = 0.0;  ///< s (ComparisonOptions::timing_budget)
  /// Empty when the comparison ran to its end; else where ComparisonOptions::stop stopped it,
  /// e.g. "during the run of semi-implicit-euler, after step 1200 of 4000 (t = 0.3 s)".
  std::string stopped;
  std::vector<RunSpec> not_run;  ///< the runs not started because of the stop, in order
};

/// Runs the comparison. Never throws for a run that fails numerically (its status says so).
Comparison run_comparison(const scene::Scene& scene, const ComparisonOptions& options);

}  // namespace ressort::compare
