#pragma once
/// \file
/// The work-precision study of one scene (compare/README.md §11): every scheme at h = dt_max,
/// dt_max / 2, …, each run scored against one reference and timed.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ressort/compare/bullet_network.hpp"
#include "ressort/compare/failure_monitor.hpp"
#include "ressort/compare/reference.hpp"
#include "ressort/compare/run_spec.hpp"
#include "ressort/compare/stop.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::compare {

/// The reference of a scene with contacts (colliders, or bodies that collide), where the contact
/// projection makes rk4 first order (compare/README.md §11).
enum class ContactReference {
  /// Richardson's extrapolation of the rk4 sequence, with the order measured from three of its
  /// members; its bound is the change between the last two extrapolations.
  extrapolated,
  rk4,  ///< the rk4 sequence alone, as for a scene without contacts (the reference before)
};

/// What to sweep.
struct SweepOptions {
  std::vector<RunSpec> runs;  ///< ressort integrators and Bullet modes, in output order
  double dt_max = 0.0;        ///< largest step, s; must divide the scene's duration
  int halvings = 5;           ///< steps dt_max / 2^k for k = 0 … halvings
  /// Timing repeats per run after the warm-up (the recorded run); wall_s is their median.
  int repeats = 5;
  int threads = 1;  ///< runs in parallel; results other than wall_s do not depend on it
  int shard = 1;    ///< this process runs the jobs j with j mod shards = shard − 1 (1-based)
  int shards = 1;   ///< number of slices the job list is split into
  /// The rk4 reference (scenes without a closed form) is refined until halving its step moves
  /// it by at most this (RMS / D), down to dt_max / 2^halvings / 64 (compare/README.md §11).
  double reference_tolerance = 1e-10;
  /// How the reference of a scene with contacts is made (scenes without contacts: rk4).
  ContactReference contact_reference = ContactReference::extrapolated;
  BulletOptions bullet;  ///< Bullet's settings
  /// Called after each finished run with (work done, total work) in arbitrary units,
  /// from whichever thread finished it (calls are serialized).
  std::function<void(double done, double total)> progress;
  /// Polled between frames (stop.hpp), from every thread. Once it answers true no run starts,
  /// the runs in progress are dropped at their next frame (a point needs the whole run), and
  /// the reference, unless finished, is not: Sweep::stopped says so and the finished runs are
  /// its points.
  StopRequest stop;
};

/// One job of the sweep: a scheme at a step.
struct SweepJob {
  RunSpec spec;     ///< the scheme
  int halving = 0;  ///< k: h = dt_max / 2^k
};

/// The jobs of a sweep in output order (scheme by scheme, h decreasing), all shards included.
std::vector<SweepJob> sweep_jobs(const SweepOptions& options);

/// How a point of the sweep ended.
enum class SweepStatus {
  ok,                        ///< finished, and scored when there is a reference
  below_reference_accuracy,  ///< finished, err_max below 10× the reference's own error
  round_off,                 ///< finished, err_max below 10× the rounding of n steps
  unstable,                  ///< the run failed (SweepPoint::failure says how)
};

/// One row of work_precision.csv.
struct SweepPoint {
  std::string scene;                        ///< scene name
  std::string integrator;                   ///< ressort's scheme name, or "bullet:<mode>"
  double dt = 0.0;                          ///< step, s
  std::int64_t steps = 0;                   ///< steps taken (up to the failure, if any)
  std::optional<std::int64_t> force_evals;  ///< F(x, v) evaluations (ressort only)
  double wall_s = 0.0;  ///< simulation time of the whole run, s: median over the repeats
  /// Relative RMS position error (÷ the bounding-box diagonal) at the last frame and the largest
  /// over frames; none when the run failed or there is no reference.
  std::optional<double> err_final, err_max;
  /// (E − E_ref) / E_scale at the last frame (E_scale: the guard's energy scale, J/J); none
  /// when the run failed or there is no reference.
  std::optional<double> energy_drift;
  /// ok; below_reference_accuracy or round_off when err_max is too small to be measured
  /// (engine/README.md §10: ≥ 10× the reference's error, and 10× the rounding of n steps); or
  /// unstable.
  SweepStatus status = SweepStatus::ok;
  RunStatus failure = RunStatus::ok;  ///< unstable: the first failure of the run, else ok
};

/// The status column of work_precision.csv: "ok", "ok (below reference accuracy)",
/// "ok (round-off)", or "unstable at step n (t = T s): <failure code>" with n = steps and
/// T = n·dt (the failure code is run_status_name(failure)).
std::string sweep_status_text(const SweepPoint& p);

/// The point `text` (a status column) describes: sets p.status and p.failure, given p.steps and
/// p.dt. False, p unchanged, when `text` is not what sweep_status_text() writes for such a point
/// (an unknown status, or an unstable one whose step is not p.steps).
bool parse_sweep_status(std::string_view text, SweepPoint& p);

/// True for the points that count in plots and orders: finished, scored and resolved ("ok").
inline bool is_measured(const SweepPoint& p) {
  return p.status == SweepStatus::ok && p.err_max.has_value();
}

/// The reference of a sweep.
struct SweepReference {
  ReferenceKind kind = ReferenceKind::none;  ///< analytic, rk4, or none when rk4 failed
  std::string description;  ///< one line: which solution or step, and how it was checked
  double dt = 0.0;          ///< rk4 step, s (0 for the analytic solution)
  /// An upper bound on the reference's own error (RMS ÷ D over frames): the change when its
  /// step was last halved (0 for the analytic solution). Errors below 10× this are not
  /// measured.
  double error_bound = 0.0;
};

/// A finished sweep (this shard's part of it).
struct Sweep {
  std::string scene;      ///< scene name
  double duration = 0.0;  ///< s
  double dt_max = 0.0;    ///< s
  int halvings = 0;
  int repeats = 0;
  int threads = 1;
  int shard = 1, shards = 1;
  std::size_t frames = 0;    ///< frames per run at which errors are measured
  SweepReference reference;  ///< what errors are measured against
  /// This shard's finished jobs, in job order: all of them unless `stopped` is set.
  std::vector<SweepPoint> points;
  /// Empty when the sweep ran to its end; else how far SweepOptions::stop let it go, e.g.
  /// "after 7 of 12 runs, the reference finished".
  std::string stopped;
};

/// Checks that `options` fit `scene`; throws std::invalid_argument with one line when they do
/// not (dt_max not dividing the duration, shard out of range, no scheme, …).
void check_sweep_options(const scene::Scene& scene, const SweepOptions& options);

/// Runs the sweep. Throws std::invalid_argument with one line when the options do not fit the
/// scene (dt_max not dividing the duration, shard out of range, …). Never throws for a run that
/// fails numerically: its status says so.
Sweep run_sweep(const scene::Scene& scene, const SweepOptions& options);

}  // namespace ressort::compare
