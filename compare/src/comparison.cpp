#include "ressort/compare/comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "ressort/compare/bullet_bodies.hpp"
#include "ressort/compare/failure_monitor.hpp"
#include "ressort/compare/frame_schedule.hpp"
#include "ressort/compare/intersections.hpp"
#include "ressort/scene/scene_world.hpp"
#include "ressort/stability.hpp"
#include "ressort/world.hpp"

#include "text.hpp"
#include "timing.hpp"

namespace ressort::compare {

namespace {

using detail::Clock;
using detail::median;
using detail::seconds_since;

/// The smallest max-over-frames RMS error of the runs that did not fail, against `reference`.
double smallest_error(const std::vector<RunResult>& runs, const ErrorNorm& norm,
                      const Trajectory& reference) {
  double smallest = INFINITY;
  for (const RunResult& r : runs) {
    if (r.status != RunStatus::ok) continue;
    double worst = 0.0;
    const std::size_t frames = std::min(r.trajectory.x.size(), reference.x.size());
    for (std::size_t f = 0; f < frames; ++f)
      worst = std::max(worst, rms_distance(norm, r.trajectory.x[f], reference.x[f]));
    smallest = std::min(smallest, worst);
  }
  return smallest;
}

/// Each body's centre-of-mass height along `up` at positions x (3×N, scene numbering), m.
std::vector<double> body_heights(const scene::Scene& scene, const Eigen::Matrix3Xd& x,
                                 const Eigen::Vector3d& up) {
  std::vector<double> heights;
  for (const scene::SceneBody& b : scene.bodies) {
    const int n = b.size();
    const auto m = scene.model.mass.segment(b.first_particle, n);
    const Eigen::Vector3d com = x.middleCols(b.first_particle, n) * m / m.sum();
    heights.push_back(up.dot(com));
  }
  return heights;
}

/// Fills the intersection counts and final heights of a run of a scene whose bodies collide.
void record_contacts(const scene::Scene& scene, const Eigen::Vector3d& up, RunResult& r) {
  for (const std::vector<SurfaceMesh>& frame : surface_frames(scene, r.trajectory))
    r.intersections.push_back(intersecting_triangle_pairs(frame));
  if (!r.trajectory.x.empty()) r.final_heights = body_heights(scene, r.trajectory.x.back(), up);
}

}  // namespace

Comparison run_comparison(const scene::Scene& scene, const ComparisonOptions& options) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  Comparison c;
  c.scene = scene.name;
  c.threads = scene.settings.threads;
  c.source = scene.source;
  c.dt = options.dt.value_or(scene.settings.dt);
  c.repeats = options.repeats;
  c.timing_budget = options.timing_budget;
  c.duration = scene.duration;
  c.frame_rate = scene.frame_rate;
  c.particles = scene.model.size();
  c.springs = static_cast<int>(scene.model.springs.size());
  c.gravity = scene.model.gravity.value_or(Eigen::Vector3d::Zero());
  c.frame_steps = frame_steps(scene.duration, scene.frame_rate, c.dt);
  c.norm = make_error_norm(scene.model, scene.initial, {});
  const std::int64_t planned = std::llround(scene.duration / c.dt);

  // The classic world's stiffness is calibrated once for the scene and step.
  BulletOptions bullet = options.bullet;
  const auto stop_requested = [&] { return options.stop && options.stop(); };
  for (const RunSpec& spec : options.runs) {
    if (spec.engine == Engine::bullet && spec.bullet == BulletMode::classic && !c.classic &&
        !stop_requested()) {
      const Clock::time_point start = Clock::now();
      c.classic = calibrate_classic(scene, c.dt, bullet);
      bullet.classic_stiffness_scale = c.classic->scale;
      say(detail::format("classic calibration: s = %.4g (%.1f s)", c.classic->scale,
                         seconds_since(start)));
    }
  }

  // The runs, then their timing repeats.
  for (const RunSpec& spec : options.runs) {
    if (!c.stopped.empty() || stop_requested()) {
      if (c.stopped.empty()) c.stopped = "before the run of " + spec.id();
      c.not_run.push_back(spec);
      continue;
    }
    const Clock::time_point start = Clock::now();
    RunResult r = record_run(scene, spec, c.dt, c.frame_steps, bullet, options.stop);
    r.planned_steps = planned;
    if (r.status == RunStatus::interrupted)
      c.stopped =
          detail::format("during the run of %s, after step %lld of %lld (t = %.6g s)",
                         spec.id().c_str(), static_cast<long long>(r.steps),
                         static_cast<long long>(planned), static_cast<double>(r.steps) * c.dt);
    // More timing repeats while the run's stepping has cost less than the budget.
    double spent = r.wall_s_per_step_repeats.empty()
                       ? 0.0
                       : r.wall_s_per_step_repeats.front() * static_cast<double>(r.steps);
    try {
      while (r.steps > 0 && r.status != RunStatus::interrupted &&
             static_cast<int>(r.wall_s_per_step_repeats.size()) < options.repeats &&
             spent < options.timing_budget) {
        r.wall_s_per_step_repeats.push_back(
            time_run(scene, spec, c.dt, r.steps, bullet, options.stop));
        spent += r.wall_s_per_step_repeats.back() * static_cast<double>(r.steps);
      }
    } catch (const Stopped&) {  // the run is complete; its unfinished repeat is dropped
      c.stopped = "during the timing repeats of " + spec.id() + " (its run complete)";
    }
    r.wall_s_per_step = median(r.wall_s_per_step_repeats);
    if (spec.engine == Engine::bullet) {
      c.mappings.push_back(plan_bullet_mapping(scene, c.dt, spec.bullet));
    }
    say(detail::format("%s: %lld of %lld steps, %s, %.4g ms/step (%.1f s)", spec.id().c_str(),
                       static_cast<long long>(r.steps), static_cast<long long>(planned),
                       run_status_name(r.status), 1e3 * r.wall_s_per_step, seconds_since(start)));
    c.runs.push_back(std::move(r));
  }

  // The reference: exact where the scene has a closed form, else rk4 refined against the runs
  // (not after a stop: it may take as long as the runs).
  const Clock::time_point start = Clock::now();
  // Bodies in contact follow no closed form of the joined network.
  const std::optional<AnalyticSolution> exact =
      scene::bodies_collide(scene) ? std::nullopt
                                   : analytic_solution(scene.model, scene.initial, scene.duration);
  const auto no_reference = [&](const std::string& why) {
    c.reference = Reference{};
    c.reference.kind = ReferenceKind::none;
    c.reference.converged = false;
    c.reference.description = "not computed: " + why + "; errors are not measured";
  };
  if (exact) {
    c.reference.kind = ReferenceKind::analytic;
    c.reference.description = exact->description;
    c.reference.trajectory = sample_analytic(*exact, scene.model, c.frame_steps, c.dt);
  } else if (!c.stopped.empty() || stop_requested()) {
    if (c.stopped.empty()) c.stopped = "before the rk4 reference (every run complete)";
    no_reference("the comparison was stopped before its rk4 reference");
  } else {
    try {
      c.reference = rk4_reference(
          scene, scene.settings, c.dt, c.frame_steps, c.norm,
          [&](const Trajectory& candidate) { return smallest_error(c.runs, c.norm, candidate); },
          options.max_reference_refine, options.reference_budget, options.stop);
    } catch (const Stopped&) {
      c.stopped = "during the rk4 reference (every run complete)";
      no_reference("the comparison was stopped while its rk4 reference was refined");
    }
  }
  say(detail::format("reference: %s (%.1f s)", reference_kind_name(c.reference.kind),
                     seconds_since(start)));

  // Metrics, with the tracked particle chosen on the reference.
  c.norm = make_error_norm(scene.model, scene.initial, c.reference.trajectory.x);
  const Trajectory& ref = c.reference.trajectory;
  for (std::size_t f = 0; f < ref.x.size(); ++f) {
    c.reference_metrics.push_back(
        measure(scene.model, c.norm, ref.x[f], ref.x[f], ref.t[f], ref.energy[f]));
  }
  const bool contacts = scene::bodies_collide(scene);
  if (contacts)
    for (const scene::SceneBody& b : scene.bodies) c.colliding_bodies.push_back(b.name);
  const Eigen::Vector3d up =
      c.gravity.norm() > 0 ? Eigen::Vector3d(-c.gravity.normalized()) : Eigen::Vector3d::UnitZ();
  for (RunResult& r : c.runs) {
    if (contacts) record_contacts(scene, up, r);
    if (c.reference.kind == ReferenceKind::none) {
      // Every frame is kept (centre of mass, tracked particle, energy); its errors are not
      // known, NaN here and empty fields in the outputs (report.hpp).
      for (std::size_t f = 0; f < r.trajectory.x.size(); ++f) {
        FrameMetrics m = measure(scene.model, c.norm, r.trajectory.x[f], r.trajectory.x[f],
                                 r.trajectory.t[f], r.trajectory.energy[f]);
        m.rms_error = m.max_error = NAN;
        r.metrics.push_back(m);
      }
      r.final_rms_error = r.max_rms_error = NAN;
      continue;
    }
    const std::size_t frames = std::min(r.trajectory.x.size(), ref.x.size());
    for (std::size_t f = 0; f < frames; ++f) {
      r.metrics.push_back(measure(scene.model, c.norm, r.trajectory.x[f], ref.x[f],
                                  r.trajectory.t[f], r.trajectory.energy[f]));
      r.max_rms_error = std::max(r.max_rms_error, r.metrics.back().rms_error);
    }
    if (!r.metrics.empty()) r.final_rms_error = r.metrics.back().rms_error;
  }
  return c;
}

}  // namespace ressort::compare
