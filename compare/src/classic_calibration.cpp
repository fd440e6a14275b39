#include "ressort/compare/classic_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ressort/scene/scene_world.hpp"
#include "ressort/world.hpp"

#include "text.hpp"

namespace ressort::compare {

namespace {

/// Centre of mass, m.
Eigen::Vector3d centre_of_mass(const Model& model, const Eigen::Matrix3Xd& x) {
  return (x * model.mass) / model.mass.sum();
}

/// The settings of ressort's run to rest: implicit Euler with a long step, 0.5 s (its fixed
/// point, v = 0, is exactly F = 0, and a long step damps every mode of a hanging network in a
/// few dozen steps: the slowest pendulum mode, ω ≈ 3 rad/s, loses half its amplitude per step).
WorldSettings settling() {
  WorldSettings settings;
  settings.integrator = Integrator::implicit_euler;
  settings.dt = 0.5;
  settings.solver.tolerance = 1e-12;
  return settings;
}

/// ressort's static sag: `world` (made with settling()) run until every speed is below 1e-9 m/s,
/// at most 2000 steps; `state` reads its state in the numbering of `model` and `initial`.
template <class ReadState>
double ressort_sag(World& world, ReadState state, const Model& model, const State& initial,
                   const Eigen::Vector3d& down) {
  for (int n = 0; n < 2000; ++n) {
    if (!world.step().ok()) break;
    if (n > 10 && state().v.colwise().norm().maxCoeff() < 1e-9) break;
  }
  return down.dot(centre_of_mass(model, state().x) - centre_of_mass(model, initial.x));
}

/// The classic world's static sag with calibration factor s: run with kDP = 0.05 per step
/// (velocity damping only; the position-based fixed point does not depend on it) until the
/// speeds are below 1e-7 m/s, at most 30 s of simulated time and 20000 steps (velocities decay
/// by (1 − kDP) per step: 0.95^20000 leaves nothing of the start).
double classic_sag(const Model& model, const State& initial, double h, double s,
                   const BulletOptions& options, const Eigen::Vector3d& down) {
  BulletOptions o = options;
  o.classic_stiffness_scale = s;
  o.classic_extra_damping = 0.05;
  BulletNetwork net(model, initial, h, BulletMode::classic, o);
  const int max_steps = std::min(20000, static_cast<int>(std::ceil(30.0 / h)));
  for (int n = 0; n < max_steps; ++n) {
    net.step();
    if (!net.state().x.allFinite()) return INFINITY;
    if (n > 10 && net.state().v.colwise().norm().maxCoeff() < 1e-7) break;
  }
  return down.dot(centre_of_mass(model, net.state().x) - centre_of_mass(model, initial.x));
}

}  // namespace

double classic_link_stiffness(double k, double w, double h, double scale) {
  const double a = scale * k * h * h * w;
  return a / (1.0 + a);
}

namespace {

/// calibrate_classic() with ressort's sag measured by `sag(down)`.
template <class Sag>
ClassicCalibration calibrate(const Model& model, const State& initial, double h,
                             const BulletOptions& options, Sag sag) {
  ClassicCalibration c;
  bool pinned = false;
  for (int i = 0; i < model.size(); ++i) pinned = pinned || model.is_pinned(i);
  if (!model.gravity || model.gravity->norm() == 0.0 || model.springs.empty() || !pinned) {
    c.description =
        "classic kLST = k h² w / (1 + k h² w) (XPBD, one iteration), not calibrated: the scene "
        "has no static sag to match (it needs gravity, springs and a pinned particle)";
    return c;
  }
  const Eigen::Vector3d down = model.gravity->normalized();
  c.target_sag = sag(down);
  c.uncalibrated_sag = classic_sag(model, initial, h, 1.0, options, down);

  // Root of log sag(s) − log target on log s, by regula falsi with the Illinois fix (the sag
  // falls smoothly and monotonically as s grows, so a handful of runs suffice): bracket
  // [1e-3, 1e4]; beyond 1e4 kLST is within 1e-4 of its ceiling for any scene of this suite.
  const auto f = [&](double log_s, double* sag) {
    *sag = classic_sag(model, initial, h, std::exp(log_s), options, down);
    return std::log(*sag) - std::log(c.target_sag);
  };
  double hi = std::log(1e4), sag_hi = 0.0;
  const double f_hi0 = f(hi, &sag_hi);
  if (f_hi0 > 0.0) {  // even the stiffest classic links sag more than ressort
    c.scale = std::exp(hi);
    c.achieved_sag = sag_hi;
    c.saturated = true;
    c.calibrated = true;
  } else {
    double lo = 0.0, sag_lo = c.uncalibrated_sag;
    double f_lo = std::log(sag_lo) - std::log(c.target_sag), f_hi = f_hi0;
    if (f_lo < 0.0) {  // s = 1 is already too stiff: bracket from below
      hi = lo;
      f_hi = f_lo;
      sag_hi = sag_lo;
      lo = std::log(1e-3);
      f_lo = f(lo, &sag_lo);
    }
    double best = std::abs(f_lo) < std::abs(f_hi) ? lo : hi;
    double best_sag = std::abs(f_lo) < std::abs(f_hi) ? sag_lo : sag_hi;
    int side = 0;
    // At most 12 runs, and none started after 20 s of calibration (a long scene at a small step
    // makes each run costly): the description gives the sag reached either way.
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    for (int it = 0;
         it < 12 && elapsed() < 20.0 && std::abs(std::log(best_sag / c.target_sag)) > 1e-3; ++it) {
      const double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
      double sag = 0.0;
      const double f_mid = f(mid, &sag);
      best = mid;
      best_sag = sag;
      if (f_mid > 0.0) {  // too soft: the root is above mid
        lo = mid;
        f_lo = f_mid;
        if (side == 1) f_hi *= 0.5;  // Illinois: halve the stale end
        side = 1;
      } else {
        hi = mid;
        f_hi = f_mid;
        if (side == -1) f_lo *= 0.5;
        side = -1;
      }
    }
    c.scale = std::exp(best);
    c.achieved_sag = best_sag;
    c.calibrated = true;
  }
  c.description = detail::format(
      "classic kLST = s k h² w / (1 + s k h² w) (XPBD mapping, one position iteration per "
      "step), s = %.4g calibrated on the static sag of the centre of mass: ressort %.6g m, "
      "classic %.6g m (uncalibrated s = 1: %.6g m)%s",
      c.scale, c.target_sag, c.achieved_sag, c.uncalibrated_sag,
      c.saturated ? "; saturated: even kLST → 1 sags more than ressort, one Gauss–Seidel sweep "
                    "per step cannot be that stiff at this resolution and step"
                  : "");
  return c;
}

}  // namespace

ClassicCalibration calibrate_classic(const Model& model, const State& initial, double h,
                                     const BulletOptions& options) {
  return calibrate(model, initial, h, options, [&](const Eigen::Vector3d& down) {
    World world(model, initial, settling());
    return ressort_sag(
        world, [&]() -> const State& { return world.state(); }, model, initial, down);
  });
}

ClassicCalibration calibrate_classic(const scene::Scene& scene, double h,
                                     const BulletOptions& options) {
  return calibrate(scene.model, scene.initial, h, options, [&](const Eigen::Vector3d& down) {
    World world = scene::make_world(scene, settling());
    return ressort_sag(
        world, [&] { return scene::scene_state(scene, world); }, scene.model, scene.initial, down);
  });
}

}  // namespace ressort::compare
