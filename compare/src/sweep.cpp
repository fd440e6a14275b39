#include "ressort/compare/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "ressort/compare/classic_calibration.hpp"
#include "ressort/compare/failure_monitor.hpp"
#include "ressort/compare/frame_schedule.hpp"
#include "ressort/compare/metrics.hpp"
#include "ressort/compare/recorded_run.hpp"
#include "ressort/guard.hpp"
#include "ressort/scene/scene_world.hpp"
#include "ressort/stability.hpp"
#include "text.hpp"
#include "timing.hpp"

namespace ressort::compare {

namespace {

using detail::median;

std::int64_t power_of_two(int k) { return std::int64_t{1} << k; }

/// Relative cost of one step, for the progress estimate only (force evaluations, roughly).
double cost_per_step(const RunSpec& spec) {
  if (spec.engine == Engine::bullet) return 2.0;
  switch (spec.integrator) {
    case Integrator::midpoint:
    case Integrator::heun:
      return 2.0;
    case Integrator::rk4:
      return 4.0;
    case Integrator::implicit_euler:
      return 6.0;
    case Integrator::fast_mass_spring:
      return 3.0;
    default:
      return 1.0;
  }
}

// Bullet keeps process-wide state (its profiler's roots, the soft-body world's static solver
// tables): its runs are taken one at a time, whatever the thread count. ressort's worlds share
// nothing.
std::mutex& bullet_mutex() {
  static std::mutex m;
  return m;
}

/// The rk4 reference's first refinement: dt_max / 2, or finer where rk4 is unstable at the
/// initial ω_max (0.9 of its limit), at most `finest`.
std::int64_t first_refinement(const scene::Scene& scene, double h, std::int64_t finest) {
  std::int64_t refine = 2;
  WorldSettings probe = scene.settings;
  probe.integrator = Integrator::rk4;
  const World w = scene::make_world(scene, probe);
  const std::optional<double> stable =
      stable_step(Integrator::rk4, scene::scene_omega_max(scene, w));
  while (stable && refine < finest && h / static_cast<double>(refine) > 0.9 * *stable) refine *= 2;
  return refine;
}

/// The rk4 reference, refined deterministically (its step depends on the scene and the options
/// only, never on the runs or on the shard, so every shard measures against the same one).
SweepReference rk4_sweep_reference(const scene::Scene& scene, const SweepOptions& options,
                                   const std::vector<std::int64_t>& frames, const ErrorNorm& norm,
                                   Trajectory& out) {
  SweepReference ref;
  ref.kind = ReferenceKind::rk4;
  const double h = options.dt_max;
  const std::int64_t finest = power_of_two(options.halvings + 6);  // dt_max / 2^halvings / 64
  // Start at dt_max / 2, or finer where rk4 is unstable at the initial ω_max (0.9 of its limit).
  std::int64_t refine = first_refinement(scene, h, finest);
  Trajectory coarse = rk4_trajectory(scene, scene.settings, h, refine, frames, options.stop);
  double previous_change = INFINITY;
  for (;;) {
    Trajectory fine = rk4_trajectory(scene, scene.settings, h, 2 * refine, frames, options.stop);
    const bool complete = coarse.failure.empty() && fine.failure.empty();
    double change = 0.0;
    if (complete)
      for (std::size_t f = 0; f < frames.size(); ++f)
        change = std::max(change, rms_distance(norm, coarse.x[f], fine.x[f]));
    ref.dt = h / static_cast<double>(2 * refine);
    const bool converged = complete && change <= options.reference_tolerance;
    // Halving no longer shrinks the change (by at least a quarter): rounding, or a motion that
    // is not smooth enough for rk4, sets the floor; finer steps would only cost.
    const bool stalled = complete && change > 0.75 * previous_change;
    if (converged || stalled || 2 * refine >= finest) {
      if (!complete) {
        ref.kind = ReferenceKind::none;
        ref.description = detail::format(
            "no reference: ressort rk4 failed down to h = %.6g s (%s); errors are not measured",
            ref.dt, (fine.failure.empty() ? coarse.failure : fine.failure).c_str());
        return ref;
      }
      ref.error_bound = change;
      ref.description = detail::format(
          "ressort rk4 at h = %.6g s (dt_max / %lld); halving its step moves it by %.3g "
          "(RMS / D, max over frames)%s, an upper bound on its own error: errors below 10x "
          "that are not measured",
          ref.dt, static_cast<long long>(2 * refine), change,
          converged
              ? detail::format(", within the tolerance %.3g", options.reference_tolerance).c_str()
          : stalled
              ? detail::format(", NOT within the tolerance %.3g: halving no longer shrinks it "
                               "(rounding, or a motion not smooth enough for rk4)",
                               options.reference_tolerance)
                    .c_str()
              : detail::format(", NOT within the tolerance %.3g at the finest step allowed "
                               "(dt_max / 2^halvings / 64)",
                               options.reference_tolerance)
                    .c_str());
      out = std::move(fine);
      return ref;
    }
    if (complete) previous_change = change;
    coarse = std::move(fine);
    refine *= 2;
  }
}

/// The particles touching a collider or another body in the last step (non-zero contact force),
/// in the scene's bodies' order.
void touching_particles(const World& world, std::vector<char>& out) {
  out.clear();
  for (const BodyId body : world.bodies()) {
    const Eigen::Matrix3Xd& f = world.contact_forces(body);
    for (Eigen::Index i = 0; i < f.cols(); ++i) out.push_back(f.col(i).squaredNorm() > 0.0 ? 1 : 0);
  }
}

/// Contact events located in an rk4 run: a step after which the set of touching particles is
/// not the set before it is taken again as two half steps, each checked the same way, down to
/// `depth` halvings. Steps `world` by dt; false if the guard refused a step.
class EventLocator {
 public:
  EventLocator(const scene::Scene& scene, World& world, int depth)
      : scene_(scene), world_(world), depth_(depth) {
    touching_particles(world_, before_);  // none before the first step
  }

  bool advance(double dt) { return advance(dt, depth_); }

 private:
  bool advance(double dt, int depth) {
    const State start = scene::scene_state(scene_, world_);
    if (world_.settings().dt != dt) world_.set_dt(dt);
    if (!world_.step().ok()) return false;
    touching_particles(world_, after_);
    if (depth == 0 || after_ == before_) {
      before_.swap(after_);
      return true;
    }
    scene::set_scene_state(scene_, world_, start);
    return advance(0.5 * dt, depth - 1) && advance(0.5 * dt, depth - 1);
  }

  const scene::Scene& scene_;
  World& world_;
  int depth_;
  std::vector<char> before_, after_;  // touching particles before and after the step
};

/// How finely contact events are located in the reference of a scene with contacts: to the
/// member's step / 2^10.
constexpr int kEventDepth = 10;

/// rk4 at h / refine, its contact events located (EventLocator, to h / refine / 2^kEventDepth),
/// sampled at `frames` × h in the scene's numbering; `stop` polled after each frame.
Trajectory located_rk4_trajectory(const scene::Scene& scene, double h, std::int64_t refine,
                                  const std::vector<std::int64_t>& frames,
                                  const StopRequest& stop) {
  WorldSettings settings = scene.settings;
  settings.integrator = Integrator::rk4;
  settings.dt = h / static_cast<double>(refine);
  World world = scene::make_world(scene, settings);
  EventLocator locator(scene, world, kEventDepth);
  Trajectory tr;
  std::int64_t done = 0;
  for (const std::int64_t frame : frames) {
    for (; done < frame * refine; ++done) {
      if (!locator.advance(settings.dt)) {
        tr.failure = world.status().message();
        return tr;
      }
    }
    tr.t.push_back(static_cast<double>(frame) * h);
    tr.x.push_back(scene::scene_state(scene, world).x);
    tr.energy.push_back(scene::scene_energy(scene, world).total());
    poll(stop);
  }
  return tr;
}

/// Max over frames of the RMS distance (÷ D) between two trajectories of the same schedule.
double max_distance(const ErrorNorm& norm, const Trajectory& a, const Trajectory& b) {
  double d = 0.0;
  for (std::size_t f = 0; f < a.x.size() && f < b.x.size(); ++f)
    d = std::max(d, rms_distance(norm, a.x[f], b.x[f]));
  return d;
}

/// Σ over frames of the squared RMS distance: the whole trajectory's change, whose ratio between
/// two halvings gives the order (less noisy than the largest frame's, which may move).
double squared_distance(const ErrorNorm& norm, const Trajectory& a, const Trajectory& b) {
  double s = 0.0;
  for (std::size_t f = 0; f < a.x.size() && f < b.x.size(); ++f)
    s += std::pow(rms_distance(norm, a.x[f], b.x[f]), 2);
  return s;
}

/// Richardson's extrapolation of a sequence whose error is e(h) = C h^p, from its members at
/// 2h (`coarse`) and h (`fine`), frame by frame: fine + (fine − coarse) / (2^p − 1). Energies are
/// extrapolated the same way.
Trajectory extrapolate(const Trajectory& coarse, const Trajectory& fine, double order) {
  const double w = 1.0 / (std::exp2(order) - 1.0);
  Trajectory e = fine;
  for (std::size_t f = 0; f < e.x.size(); ++f) {
    e.x[f] += w * (fine.x[f] - coarse.x[f]);
    e.energy[f] += w * (fine.energy[f] - coarse.energy[f]);
  }
  return e;
}

/// The reference of a scene with contacts (colliders, or bodies that collide), where the contact
/// projection makes rk4 first order (engine/README.md §8.3) and where each contact event adds an
/// error of the order of h that jumps with where the event falls in its step (so halving alone
/// gains about one bit per halving, erratically, and no extrapolation can remove it):
/// - the rk4 sequence of rk4_sweep_reference(), R_j at h_j = dt_max / refine / 2^j, with its
///   contact events located (located_rk4_trajectory()): what is left is a first-order error
///   C h_j that is smooth in h, plus the events' at h_j / 2^10;
/// - from three members, the order p = ½ log2(S(R_{j−2}, R_{j−1}) / S(R_{j−1}, R_j)) (S: the
///   squared RMS distance summed over frames), Richardson's extrapolations E_{j−1} =
///   extrapolate(R_{j−2}, R_{j−1}, p) and E_j = extrapolate(R_{j−1}, R_j, p), and their
///   distance max_f |E_j − E_{j−1}| (RMS / D) as E_j's bound: with E converging at order q ≥ 1
///   it is (2^q − 1) ≥ 1 times E_j's own error. E_j is kept when that is below R_j's halving
///   change (R_j's bound) and p is within [0.5, 5];
/// - refined until the bound is within the tolerance or dt_max / 2^halvings / 64 is reached
///   (the finest step of rk4_sweep_reference(), without its stop when the change no longer
///   shrinks by a quarter: the bound shrinks unevenly near the events' floor); the candidate
///   with the smallest bound is kept.
SweepReference contact_sweep_reference(const scene::Scene& scene, const SweepOptions& options,
                                       const std::vector<std::int64_t>& frames,
                                       const ErrorNorm& norm, Trajectory& out) {
  const double h = options.dt_max;
  const std::int64_t finest = power_of_two(options.halvings + 6);  // dt_max / 2^halvings / 64
  std::int64_t refine = first_refinement(scene, h, finest);
  std::vector<Trajectory> r;  // the last three members of the sequence, the finest last
  r.push_back(located_rk4_trajectory(scene, h, refine, frames, options.stop));
  struct Candidate {
    Trajectory trajectory;
    double bound = INFINITY;  // RMS / D, max over frames
    double change = 0.0;      // the halving change of its finest rk4 member
    double order = 0.0;       // p, 0 if not extrapolated
    std::int64_t refine = 0;  // its finest member's step is dt_max / refine
  };
  Candidate best;
  bool converged = false;
  SweepReference ref;
  ref.kind = ReferenceKind::rk4;
  for (;;) {
    refine *= 2;
    r.push_back(located_rk4_trajectory(scene, h, refine, frames, options.stop));
    if (r.size() > 3) r.erase(r.begin());
    const Trajectory &coarse = r[r.size() - 2], &fine = r.back();
    if (!coarse.failure.empty() || !fine.failure.empty()) {
      ref.kind = ReferenceKind::none;
      ref.dt = h / static_cast<double>(refine);
      ref.description = detail::format(
          "no reference: ressort rk4 failed down to h = %.6g s (%s); errors are not measured",
          ref.dt, (fine.failure.empty() ? coarse.failure : fine.failure).c_str());
      return ref;
    }
    Candidate c;
    c.refine = refine;
    c.change = c.bound = max_distance(norm, coarse, fine);
    if (c.change > options.reference_tolerance && r.size() == 3) {
      const double p =
          0.5 * std::log2(squared_distance(norm, r[0], r[1]) / squared_distance(norm, r[1], r[2]));
      if (p >= 0.5 && p <= 5.0) {
        Trajectory e = extrapolate(r[1], r[2], p);
        const double bound = max_distance(norm, extrapolate(r[0], r[1], p), e);
        if (bound < c.change) {
          c.trajectory = std::move(e);
          c.bound = bound;
          c.order = p;
        }
      }
    }
    if (c.order == 0.0) c.trajectory = fine;
    converged = c.bound <= options.reference_tolerance;
    if (c.bound < best.bound) best = std::move(c);
    if (converged || refine >= finest) break;
  }
  ref.dt = h / static_cast<double>(best.refine);
  ref.error_bound = best.bound;
  const std::string how =
      best.order > 0.0
          ? detail::format(
                "Richardson's extrapolation of ressort rk4 at h = %.6g s and twice that (dt_max "
                "/ %lld, contact events located to h / %lld), order p = %.3f measured from "
                "h to 4h; its distance to the extrapolation from 2h and 4h is %.3g (RMS / D, max "
                "over frames; halving rk4 alone moves it by %.3g)",
                ref.dt, static_cast<long long>(best.refine),
                static_cast<long long>(power_of_two(kEventDepth)), best.order, best.bound,
                best.change)
          : detail::format(
                "ressort rk4 at h = %.6g s (dt_max / %lld, contact events located to h / %lld); "
                "halving its step moves it by %.3g (RMS / D, max over frames)",
                ref.dt, static_cast<long long>(best.refine),
                static_cast<long long>(power_of_two(kEventDepth)), best.bound);
  ref.description = detail::format(
      "%s, an upper bound on its own error: errors below 10x that are not measured%s", how.c_str(),
      converged ? detail::format(", within the tolerance %.3g", options.reference_tolerance).c_str()
                : detail::format(", NOT within the tolerance %.3g at the finest step allowed "
                                 "(dt_max / 2^halvings / 64)",
                                 options.reference_tolerance)
                      .c_str());
  out = std::move(best.trajectory);
  return ref;
}

/// A finished run, before it is scored against the reference.
struct Outcome {
  RunResult run;
  double wall_s = 0.0;
};

Outcome run_job(const scene::Scene& scene, const SweepOptions& options, const SweepJob& job,
                const std::vector<std::int64_t>& frames) {
  const double h = options.dt_max / static_cast<double>(power_of_two(job.halving));
  std::vector<std::int64_t> steps = frames;
  for (std::int64_t& n : steps) n *= power_of_two(job.halving);
  std::unique_lock<std::mutex> bullet_lock;
  BulletOptions bullet = options.bullet;
  if (job.spec.engine == Engine::bullet) {
    bullet_lock = std::unique_lock<std::mutex>(bullet_mutex());
    // The classic world's stiffness is calibrated for each step (classic_calibration.hpp).
    if (job.spec.bullet == BulletMode::classic)
      bullet.classic_stiffness_scale = calibrate_classic(scene, h, options.bullet).scale;
  }
  Outcome o;
  o.run = record_run(scene, job.spec, h, steps, bullet, options.stop);
  if (o.run.status == RunStatus::interrupted) throw Stopped{};  // a point needs the whole run
  // The recorded run is the warm-up; the repeats time the simulation alone. A failed run is not
  // plotted: its recorded time is kept without repeats.
  double per_step = o.run.wall_s_per_step_repeats.empty() ? 0.0 : o.run.wall_s_per_step_repeats[0];
  if (o.run.status == RunStatus::ok && o.run.steps > 0) {
    std::vector<double> repeats;
    for (int r = 0; r < options.repeats; ++r)
      repeats.push_back(time_run(scene, job.spec, h, o.run.steps, bullet, options.stop));
    per_step = median(repeats);
  }
  o.wall_s = per_step * static_cast<double>(o.run.steps);
  return o;
}

std::string scheme_column(const RunSpec& spec) {
  return spec.engine == Engine::bullet ? "bullet:" + spec.scheme_name() : spec.scheme_name();
}

/// The largest coordinate of the initial state over D: positions far from the origin round to
/// ε|x| per step.
double position_scale(const scene::Scene& scene, const ErrorNorm& norm) {
  const double largest = scene.initial.x.size() > 0 ? scene.initial.x.cwiseAbs().maxCoeff() : 0.0;
  return std::max(1.0, largest / norm.diagonal);
}

SweepPoint score(const scene::Scene& scene, const SweepJob& job, const Outcome& o,
                 const SweepReference& reference, const Trajectory& ref, const ErrorNorm& norm,
                 double energy_scale, double roundoff_per_step) {
  SweepPoint p;
  p.scene = scene.name;
  p.integrator = scheme_column(job.spec);
  p.dt = o.run.dt;
  p.steps = o.run.steps;
  p.force_evals = o.run.force_evaluations;
  p.wall_s = o.wall_s;
  if (o.run.status != RunStatus::ok) {
    p.status = SweepStatus::unstable;
    p.failure = o.run.status;
    return p;
  }
  p.status = SweepStatus::ok;
  if (reference.kind == ReferenceKind::none) return p;
  const Trajectory& tr = o.run.trajectory;
  double worst = 0.0;
  for (std::size_t f = 0; f < tr.x.size(); ++f)
    worst = std::max(worst, rms_distance(norm, tr.x[f], ref.x[f]));
  p.err_max = worst;
  p.err_final = rms_distance(norm, tr.x.back(), ref.x.back());
  p.energy_drift = (tr.energy.back() - ref.energy.back()) / energy_scale;
  // Errors that cannot be told from the reference's own, or from rounding, are listed, not
  // measured (engine/README.md §10).
  if (worst < 10.0 * reference.error_bound) {
    p.status = SweepStatus::below_reference_accuracy;
  } else if (worst < 10.0 * roundoff_per_step * static_cast<double>(p.steps)) {
    p.status = SweepStatus::round_off;
  }
  return p;
}

}  // namespace

std::string sweep_status_text(const SweepPoint& p) {
  switch (p.status) {
    case SweepStatus::ok:
      return "ok";
    case SweepStatus::below_reference_accuracy:
      return "ok (below reference accuracy)";
    case SweepStatus::round_off:
      return "ok (round-off)";
    case SweepStatus::unstable:
      break;
  }
  return detail::format("unstable at step %lld (t = %.6g s): %s", static_cast<long long>(p.steps),
                        static_cast<double>(p.steps) * p.dt, run_status_name(p.failure));
}

bool parse_sweep_status(std::string_view text, SweepPoint& p) {
  for (const SweepStatus s :
       {SweepStatus::ok, SweepStatus::below_reference_accuracy, SweepStatus::round_off}) {
    SweepPoint q = p;
    q.status = s;
    q.failure = RunStatus::ok;
    if (text == sweep_status_text(q)) {
      p = q;
      return true;
    }
  }
  constexpr std::string_view unstable = "unstable at step ";
  const std::size_t code = text.rfind("): ");
  if (text.substr(0, unstable.size()) != unstable || code == std::string_view::npos) return false;
  const std::optional<RunStatus> failure = run_status_from_name(text.substr(code + 3));
  if (!failure || *failure == RunStatus::ok || *failure == RunStatus::interrupted) return false;
  SweepPoint q = p;
  q.status = SweepStatus::unstable;
  q.failure = *failure;
  // The step and time must be this row's: the merged file is then written back byte for byte.
  if (text != sweep_status_text(q)) return false;
  p = q;
  return true;
}

std::vector<SweepJob> sweep_jobs(const SweepOptions& options) {
  std::vector<SweepJob> jobs;
  for (const RunSpec& spec : options.runs)
    for (int k = 0; k <= options.halvings; ++k) jobs.push_back({spec, k});
  return jobs;
}

void check_sweep_options(const scene::Scene& scene, const SweepOptions& options) {
  if (!(options.dt_max > 0.0) || !std::isfinite(options.dt_max))
    throw std::invalid_argument(
        detail::format("--dt-max must be a positive step in seconds, "
                       "got %g",
                       options.dt_max));
  if (options.halvings < 0 || options.halvings > 24)
    throw std::invalid_argument("--halvings must be between 0 and 24");
  if (options.repeats < 1) throw std::invalid_argument("--repeats must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards)
    throw std::invalid_argument(detail::format(
        "--shard %d/%d: the slice must be I/N with 1 <= I <= N", options.shard, options.shards));
  if (options.runs.empty()) throw std::invalid_argument("no scheme to sweep (--integrators)");
  const double n = scene.duration / options.dt_max;
  if (n < 0.5 || std::abs(n - std::round(n)) > 1e-9 * n)
    throw std::invalid_argument(detail::format(
        "--dt-max %.9g s does not divide the scene's duration %.9g s (%.6g steps): every step "
        "of the sweep must end the run at the same time; choose dt_max = duration / n",
        options.dt_max, scene.duration, n));
}

Sweep run_sweep(const scene::Scene& scene, const SweepOptions& options) {
  check_sweep_options(scene, options);  // everything is checked before anything runs
  const double n = scene.duration / options.dt_max;
  Sweep sweep;
  sweep.scene = scene.name;
  sweep.duration = scene.duration;
  sweep.dt_max = options.dt_max;
  sweep.halvings = options.halvings;
  sweep.repeats = options.repeats;
  sweep.threads = options.threads;
  sweep.shard = options.shard;
  sweep.shards = options.shards;
  const std::vector<std::int64_t> frames =
      frame_steps(scene.duration, scene.frame_rate, options.dt_max);
  sweep.frames = frames.size();
  const ErrorNorm norm = make_error_norm(scene.model, scene.initial, {});

  // This shard's jobs, then the order they are run in: the costliest first, so that the threads
  // finish together (the order of the results does not depend on it).
  std::vector<SweepJob> jobs;
  const std::vector<SweepJob> all = sweep_jobs(options);
  for (std::size_t j = 0; j < all.size(); ++j)
    if (static_cast<int>(j % static_cast<std::size_t>(options.shards)) == options.shard - 1)
      jobs.push_back(all[j]);
  std::vector<double> cost(jobs.size());
  double total = 0.0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    cost[j] = n * static_cast<double>(power_of_two(jobs[j].halving)) * cost_per_step(jobs[j].spec) *
              (1.0 + options.repeats);
    total += cost[j];
  }
  // The reference counts as about two rk4 runs at the finest step (a rough guess, for the ETA).
  const double reference_cost = 2.0 * n * static_cast<double>(power_of_two(options.halvings)) *
                                cost_per_step(RunSpec{Engine::ressort, Integrator::rk4});
  total += reference_cost;
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });

  // The reference is one more task, first in line: exact, or rk4 refined (as costly as a
  // fine rk4 run, about 4 (halvings + 1) of the cheapest jobs).
  // Bodies in contact follow no closed form of the joined network.
  const std::optional<AnalyticSolution> exact =
      scene::bodies_collide(scene) ? std::nullopt
                                   : analytic_solution(scene.model, scene.initial, scene.duration);
  Trajectory ref;
  const auto compute_reference = [&] {
    if (exact) {
      sweep.reference.kind = ReferenceKind::analytic;
      sweep.reference.description = exact->description;
      ref = sample_analytic(*exact, scene.model, frames, options.dt_max);
    } else {
      sweep.reference = options.contact_reference == ContactReference::extrapolated &&
                                (!scene.model.colliders.empty() || scene::bodies_collide(scene))
                            ? contact_sweep_reference(scene, options, frames, norm, ref)
                            : rk4_sweep_reference(scene, options, frames, norm, ref);
    }
  };

  std::vector<Outcome> outcomes(jobs.size());
  std::vector<char> finished(jobs.size(), 0);  // written by the job's thread, read after join
  bool reference_finished = false;
  std::atomic<bool> stopped{false};
  std::atomic<std::size_t> next{0};
  std::mutex report;
  double done = 0.0;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t task = next++; task <= jobs.size(); task = next++) {
      if (stopped || (options.stop && options.stop())) {
        stopped = true;  // this task and the next are left undone
        continue;
      }
      try {
        if (task == 0) {
          compute_reference();
          reference_finished = true;
          const std::lock_guard<std::mutex> lock(report);
          done += reference_cost;
          if (options.progress) options.progress(done, total);
          continue;
        }
        const std::size_t j = order[task - 1];
        outcomes[j] = run_job(scene, options, jobs[j], frames);
        finished[j] = 1;
        const std::lock_guard<std::mutex> lock(report);
        done += cost[j];
        if (options.progress) options.progress(done, total);
      } catch (const Stopped&) {
        stopped = true;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < options.threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  const double scale = guard_energy_scale(scene.model, scene.initial);
  const double energy_scale = scale > 0.0 ? scale : 1.0;  // 1 J for a scene without energy
  const double roundoff = std::numeric_limits<double>::epsilon() * position_scale(scene, norm);
  if (!reference_finished) {
    sweep.reference = SweepReference{};
    sweep.reference.description =
        "not computed: the sweep was stopped before its reference was finished; errors are not "
        "measured";
    ref = Trajectory{};
  }
  std::size_t runs = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!finished[j]) continue;
    ++runs;
    sweep.points.push_back(
        score(scene, jobs[j], outcomes[j], sweep.reference, ref, norm, energy_scale, roundoff));
  }
  if (stopped)
    sweep.stopped = detail::format("after %zu of %zu runs, the reference %s", runs, jobs.size(),
                                   reference_finished ? "finished" : "not finished");
  return sweep;
}

}  // namespace ressort::compare
