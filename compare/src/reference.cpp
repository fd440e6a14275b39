#include "ressort/compare/reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ressort/energy.hpp"
#include "ressort/scene/scene_world.hpp"
#include "ressort/stability.hpp"

#include "text.hpp"

namespace ressort::compare {

namespace {

/// s(t), s'(t) of m s'' + c s' + k s = 0 from s(0) = s0, s'(0) = v0 (engine/README.md §5, all
/// three damping regimes).
std::pair<double, double> damped_oscillation(double k, double m, double c, double s0, double v0,
                                             double t) {
  const double w = std::sqrt(k / m), z = c / (2.0 * std::sqrt(k * m));
  if (z < 1.0) {
    const double wd = w * std::sqrt(1.0 - z * z), e = std::exp(-z * w * t);
    const double A = s0, B = (v0 + z * w * s0) / wd;
    const double s = e * (A * std::cos(wd * t) + B * std::sin(wd * t));
    const double v = -z * w * s + e * wd * (-A * std::sin(wd * t) + B * std::cos(wd * t));
    return {s, v};
  }
  if (z == 1.0) {  // critical: (A + B t) e^{−ω t}
    const double e = std::exp(-w * t), A = s0, B = v0 + w * s0;
    return {(A + B * t) * e, (B - w * (A + B * t)) * e};
  }
  // over-damped: A e^{r1 t} + B e^{r2 t}
  const double r1 = -w * (z - std::sqrt(z * z - 1.0)), r2 = -w * (z + std::sqrt(z * z - 1.0));
  const double B = (v0 - r1 * s0) / (r2 - r1), A = s0 - B;
  return {A * std::exp(r1 * t) + B * std::exp(r2 * t),
          A * r1 * std::exp(r1 * t) + B * r2 * std::exp(r2 * t)};
}

std::optional<AnalyticSolution> oscillator(const Model& model, const State& initial) {
  if (model.size() != 2 || model.springs.size() != 1) return std::nullopt;
  const Spring& s = model.springs[0];
  const int p = model.is_pinned(0) ? 0 : 1, q = 1 - p;
  if (!model.is_pinned(p) || model.is_pinned(q)) return std::nullopt;
  const Eigen::Vector3d d = initial.x.col(q) - initial.x.col(p);
  if (d.norm() == 0.0) return std::nullopt;
  const Eigen::Vector3d u = d.normalized(), v = initial.v.col(q);
  if ((v - v.dot(u) * u).norm() > 1e-14 * std::max(1.0, v.norm())) return std::nullopt;
  const double m = model.mass[q], k = s.stiffness, c = s.damping;
  const double s0 = d.norm() - s.rest_length, v0 = v.dot(u);
  // The 1D solution holds while the particle stays on its side of the pin (energy bound on the
  // amplitude), or everywhere when L0 = 0 (F = −k d is then linear through the pin).
  const double amplitude = std::sqrt(s0 * s0 + m * v0 * v0 / k);
  if (s.rest_length > 0.0 && amplitude >= s.rest_length) return std::nullopt;
  AnalyticSolution a;
  const double w = std::sqrt(k / m), z = c / (2.0 * std::sqrt(k * m));
  a.description = detail::format(
      "exact linear oscillator: particle %d on a spring of k = %g N/m, c = %g N·s/m to pinned "
      "particle %d, displacement s(t) from rest along the spring with s(0) = %g m, s'(0) = %g "
      "m/s, ω = %g rad/s, ζ = %g (engine/README.md §4–5)",
      q, k, c, p, s0, v0, w, z);
  const Eigen::Vector3d anchor = initial.x.col(p);
  const double L0 = s.rest_length;
  State start = initial;
  a.state = [=](double t) {
    const auto [st, vt] = damped_oscillation(k, m, c, s0, v0, t);
    State out = start;
    out.x.col(q) = anchor + (L0 + st) * u;
    out.v.col(q) = vt * u;
    out.v.col(p).setZero();
    out.t = t;
    return out;
  };
  return a;
}

std::optional<AnalyticSolution> uniform_acceleration(const Model& model, const State& initial) {
  if (!model.springs.empty() || model.gravitation || model.viscous_drag != 0.0 ||
      !model.colliders.empty() || model.size() == 0) {
    return std::nullopt;
  }
  Eigen::Matrix3Xd a = Eigen::Matrix3Xd::Zero(3, model.size());
  for (int i = 0; i < model.size(); ++i)
    if (model.gravity && !model.is_pinned(i)) a.col(i) = *model.gravity;
  for (const ConstantForce& f : model.constant_forces)
    if (!model.is_pinned(f.particle)) a.col(f.particle) += f.force / model.mass[f.particle];
  AnalyticSolution s;
  s.description =
      "exact uniform acceleration: x(t) = x0 + v0 t + ½ (g + F/m) t² per particle "
      "(engine/README.md §7)";
  State start = initial;
  for (int i = 0; i < model.size(); ++i)
    if (model.is_pinned(i)) start.v.col(i).setZero();
  s.state = [=](double t) {
    State out = start;
    out.x = start.x + t * start.v + 0.5 * t * t * a;
    out.v = start.v + t * a;
    out.t = t;
    return out;
  };
  return s;
}

}  // namespace

const char* reference_kind_name(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::analytic:
      return "analytic";
    case ReferenceKind::rk4:
      return "rk4";
    case ReferenceKind::none:
      return "none";
  }
  return "?";
}

std::optional<AnalyticSolution> analytic_solution(const Model& model, const State& initial,
                                                  double /*duration*/) {
  if (model.gravitation || !model.colliders.empty() || model.viscous_drag != 0.0) {
    return std::nullopt;
  }
  if (!model.constant_forces.empty() || (model.gravity && model.gravity->norm() > 0.0)) {
    return uniform_acceleration(model, initial);
  }
  if (auto osc = oscillator(model, initial)) return osc;
  return uniform_acceleration(model, initial);
}

Trajectory sample_analytic(const AnalyticSolution& solution, const Model& model,
                           const std::vector<std::int64_t>& steps, double h) {
  Trajectory tr;
  for (std::int64_t n : steps) {
    const double t = static_cast<double>(n) * h;
    const State s = solution.state(t);
    tr.t.push_back(t);
    tr.x.push_back(s.x);
    tr.energy.push_back(compute_energy(model, s).total());
  }
  return tr;
}

namespace {

/// The settings of an rk4 reference run: the scene's guard and solver, rk4 at h / refine.
WorldSettings rk4_settings(const WorldSettings& settings, double h, std::int64_t refine) {
  WorldSettings s = settings;
  s.integrator = Integrator::rk4;
  s.dt = h / static_cast<double>(refine);
  return s;
}

/// Steps `world` with its rk4 and samples it at `steps` × h (refine steps of the world per step
/// of h), positions and energy read by `sample` (the world's own, or the scene's numbering);
/// `stop` polled after each frame.
template <class Sample>
Trajectory sample_rk4(World& world, std::int64_t refine, const std::vector<std::int64_t>& steps,
                      double h, const StopRequest& stop, Sample sample) {
  Trajectory tr;
  std::int64_t done = 0;
  for (std::int64_t n : steps) {
    for (; done < n * refine; ++done) {
      if (!world.step().ok()) {
        tr.failure = world.status().message();
        return tr;
      }
    }
    tr.t.push_back(static_cast<double>(n) * h);  // the schedule's time (rk4 lands on it)
    sample(tr);
    poll(stop);
  }
  return tr;
}

}  // namespace

Trajectory rk4_trajectory(const Model& model, const State& initial, const WorldSettings& settings,
                          double h, std::int64_t refine, const std::vector<std::int64_t>& steps,
                          const StopRequest& stop) {
  World world(model, initial, rk4_settings(settings, h, refine));
  return sample_rk4(world, refine, steps, h, stop, [&](Trajectory& tr) {
    tr.x.push_back(world.state().x);
    tr.energy.push_back(world.energy().total());
  });
}

Trajectory rk4_trajectory(const scene::Scene& scene, const WorldSettings& settings, double h,
                          std::int64_t refine, const std::vector<std::int64_t>& steps,
                          const StopRequest& stop) {
  World world = scene::make_world(scene, rk4_settings(settings, h, refine));
  return sample_rk4(world, refine, steps, h, stop, [&](Trajectory& tr) {
    tr.x.push_back(scene::scene_state(scene, world).x);
    tr.energy.push_back(scene::scene_energy(scene, world).total());
  });
}

namespace {

/// rk4_reference() with ω_max given and the runs made by `trajectory(refine)`.
Reference refine_rk4(double omega, const std::function<Trajectory(std::int64_t refine)>& trajectory,
                     double h, const ErrorNorm& norm,
                     const std::function<double(const Trajectory&)>& smallest_error,
                     std::int64_t max_refine, double budget) {
  Reference ref;
  ref.kind = ReferenceKind::rk4;
  // First step: 0.9 of rk4's stable step at the initial ω_max (the halving test below catches
  // a network whose ω_max grows as it deforms), and at least one halving of the run step.
  std::int64_t refine = 2;
  {
    const std::optional<double> stable = stable_step(Integrator::rk4, omega);
    while (stable && refine < max_refine && h / static_cast<double>(refine) > 0.9 * *stable)
      refine *= 2;
  }
  // Wall-time budget: each refinement costs twice the last, so stop before one that would take
  // the total past `budget` seconds (a chaotic scene never converges; say so instead).
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Trajectory coarse = trajectory(refine);
  double last_cost = elapsed();
  bool out_of_time = false;
  for (;;) {
    const double before = elapsed();
    Trajectory fine = trajectory(2 * refine);
    last_cost = elapsed() - before;
    double change = 0.0;
    const std::size_t frames = std::min(coarse.x.size(), fine.x.size());
    for (std::size_t f = 0; f < frames; ++f)
      change = std::max(change, rms_distance(norm, coarse.x[f], fine.x[f]));
    const bool complete = fine.failure.empty() && coarse.failure.empty();
    ref.trajectory = std::move(fine);
    ref.dt = h / static_cast<double>(2 * refine);
    ref.halving_change = change;
    ref.smallest_error = smallest_error(ref.trajectory);
    ref.converged = complete && (change < 0.1 * ref.smallest_error || change < 1e-13);
    if (ref.converged || 2 * refine >= max_refine || !complete) break;
    if (elapsed() + 2.0 * last_cost > budget) {
      out_of_time = true;
      break;
    }
    coarse = std::move(ref.trajectory);
    refine *= 2;
  }
  if (!ref.trajectory.failure.empty()) {
    ref.description = detail::format("ressort rk4 at h = %.6g s failed: %s", ref.dt,
                                     ref.trajectory.failure.c_str());
  } else {
    const bool roundoff = ref.halving_change < 1e-13;
    std::string capped;
    if (out_of_time) {
      capped = detail::format(
          "; refinement stopped at the time budget of %g s: the smallest errors are not "
          "resolved by this reference (a chaotic motion, or one that needs a finer step)",
          budget);
    } else if (!ref.converged) {
      capped = detail::format(
          "; refinement stopped at the cap of h / %lld: the smallest errors are not resolved "
          "by this reference",
          static_cast<long long>(max_refine));
    }
    ref.description = detail::format(
        "ressort rk4 at h = %.6g s (the run step / %lld); with twice that step the result moves "
        "by %.3g of the bounding-box diagonal at most, %s a tenth of the smallest error "
        "reported (%.3g)%s",
        ref.dt, static_cast<long long>(2 * refine), ref.halving_change,
        roundoff ? "round-off, and so below" : (ref.converged ? "below" : "NOT below"),
        ref.smallest_error, capped.c_str());
  }
  return ref;
}

/// The settings of the ω_max probe: the world rk4 would be stepped in.
WorldSettings probe_settings(const WorldSettings& settings) {
  WorldSettings probe = settings;
  probe.integrator = Integrator::rk4;
  return probe;
}

}  // namespace

Reference rk4_reference(const Model& model, const State& initial, const WorldSettings& settings,
                        double h, const std::vector<std::int64_t>& steps, const ErrorNorm& norm,
                        const std::function<double(const Trajectory&)>& smallest_error,
                        std::int64_t max_refine, double budget, const StopRequest& stop) {
  const double omega = World(model, initial, probe_settings(settings)).omega_max();
  return refine_rk4(
      omega,
      [&](std::int64_t refine) {
        return rk4_trajectory(model, initial, settings, h, refine, steps, stop);
      },
      h, norm, smallest_error, max_refine, budget);
}

Reference rk4_reference(const scene::Scene& scene, const WorldSettings& settings, double h,
                        const std::vector<std::int64_t>& steps, const ErrorNorm& norm,
                        const std::function<double(const Trajectory&)>& smallest_error,
                        std::int64_t max_refine, double budget, const StopRequest& stop) {
  const World probe = scene::make_world(scene, probe_settings(settings));
  const double omega = scene::scene_omega_max(scene, probe);
  return refine_rk4(
      omega,
      [&](std::int64_t refine) { return rk4_trajectory(scene, settings, h, refine, steps, stop); },
      h, norm, smallest_error, max_refine, budget);
}

}  // namespace ressort::compare
