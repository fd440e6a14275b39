#include "ressort/compare/stability_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "ressort/scene/scene_world.hpp"
#include "ressort/world.hpp"
#include "text.hpp"

namespace ressort::compare {

namespace {

// The starting state of every trial: the scene's initial state, perturbed by a deterministic
// displacement of 1e-6 of its size on every free coordinate so that every mode starts with some
// energy (a network exactly at rest would be "stable" at any step).
State perturbed_start(const scene::Scene& scene) {
  State start = scene.initial;
  const double size =
      std::max(1.0e-3, (start.x.rowwise().maxCoeff() - start.x.rowwise().minCoeff()).norm());
  std::uint64_t seed = 0x2545F4914F6CDD1Dull;
  for (Eigen::Index i = 0; i < start.x.cols(); ++i) {
    for (int r = 0; r < 3; ++r) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      const double unit = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
      if (!scene.model.is_pinned(static_cast<int>(i))) start.x(r, i) += 1e-6 * size * unit;
    }
  }
  return start;
}

/// How far a perturbed run drifts from the unperturbed one: the distance at the start, the
/// largest over the first tenth of the trial, over its second half and over all of it (m;
/// velocities count as v / ω_max).
struct GrowthProfile {
  bool finite = false;  // every step of both runs accepted by the guard (finite, |x| < 1e10 m)
  double start = 0.0;
  double early = 0.0;
  double late = 0.0;
  double peak = 0.0;
};

// Two runs of `periods` periods of the fastest mode, 2π/ω_max, at step h: from the scene's
// initial state and from perturbed_start() (at most 2e5 steps: the smallest steps of a bisection
// are stable anyway for every scheme with a limit).
GrowthProfile profile(const scene::Scene& scene, Integrator integrator, double h, double omega,
                      int periods) {
  WorldSettings settings = scene.settings;
  settings.integrator = integrator;
  settings.dt = h;
  settings.guard.enabled = true;
  settings.guard.energy_factor = 0.0;  // judged from the perturbation instead, see stable_at
  World base = scene::make_world(scene, settings);
  World perturbed = scene::make_world(scene, settings, perturbed_start(scene));
  // The trial's length in steps of the world's own step.
  const double wanted = std::ceil(periods * 2.0 * std::numbers::pi / (omega * base.settings().dt));
  const auto steps = static_cast<std::int64_t>(std::min(wanted, 2e5));
  // Body by body (read in place, nothing copied per step), in the same order in both worlds.
  const std::vector<BodyId> base_bodies = base.bodies(), perturbed_bodies = perturbed.bodies();
  const auto distance = [&] {
    double squared = 0.0;
    for (std::size_t k = 0; k < base_bodies.size(); ++k) {
      const State& a = base.state(base_bodies[k]);
      const State& b = perturbed.state(perturbed_bodies[k]);
      squared += (b.x - a.x).squaredNorm() + (b.v - a.v).squaredNorm() / (omega * omega);
    }
    return std::sqrt(squared);
  };
  GrowthProfile p;
  p.start = distance();
  for (std::int64_t n = 0; n < steps; ++n) {
    if (!base.step().ok() || !perturbed.step().ok()) return p;
    const double d = distance();
    if (10 * n < steps) p.early = std::max(p.early, d);
    if (2 * n >= steps) p.late = std::max(p.late, d);
    p.peak = std::max(p.peak, d);
  }
  p.finite = true;
  return p;
}

// Stable means bounded: every state finite and inside |x| < 1e10 m, the perturbation of the
// second half of the trial at most 4 times the larger of (a) the largest of its own first tenth
// and (b) the largest of a reference pair — rk4 at 1/8 of its limit — over the same time, and
// (c) the perturbation never more than 100 times the larger of its start and (b).
// Linear stability is about perturbations (engine/README.md §6), so the growth of a 1e-6
// perturbation is judged, not the energy of the motion: a scene that starts far from rest (the
// oscillator at 10% stretch) can blow up within a few steps and then saturate — the particle passes
// through its pin, where the spring force turns — which bounds its energy, while a perturbation has
// a factor 1e6 to grow before it saturates. (a) admits bounded swings: semi-implicit Euler's swing
// up to 1/(1 − hω/2) below its limit is reached within a few periods. (b) admits the physical
// sensitivity of the motion (a buckling or chaotic network separates perturbed runs without
// being unstable). (c) catches a growth that saturates within the first tenth, which (a) alone
// takes for a swing: jelly_drop's light corner particles, above their damped limit (§6.1), grow
// from 1e-6 to 1e-2 m within 50 steps and then flap at a bounded amplitude. A stable scheme's
// transient amplification stays far below 100 (semi-implicit Euler's 1/√(1 − hω/2) in amplitude
// is 10 at hω = 1.98). Just above a limit the perturbation grows geometrically, by orders of
// magnitude over the trial.
bool stable_at(const scene::Scene& scene, Integrator integrator, double h, double omega,
               int periods, double reference) {
  const GrowthProfile p = profile(scene, integrator, h, omega, periods);
  return p.finite && p.late <= 4.0 * std::max(p.early, reference) &&
         p.peak <= 100.0 * std::max(p.start, reference);
}

}  // namespace

const char* stability_label(StabilityFinding finding) {
  switch (finding) {
    case StabilityFinding::limit:
      return "";
    case StabilityFinding::damped_limit:
      return "stable only with damping";
    case StabilityFinding::unconditional:
      return "no limit";
    case StabilityFinding::unstable_at_large_h:
      return "unstable at large h";
    case StabilityFinding::unstable_at_every_h:
      return "unstable at every h";
    case StabilityFinding::unstable_at_every_h_tried:
      return "unstable at every h tried";
    case StabilityFinding::no_limit_found:
      return "no limit found";
  }
  return "";
}

StabilityStudy::StabilityStudy(const scene::Scene& scene, int periods)
    : scene_(&scene), periods_(periods) {
  omega_ = estimate_omega_max(scene.model, scene.initial.x);
  if (!(omega_.power_iteration > 0.0))
    throw std::invalid_argument(
        "the network has no stiffness (omega_max = 0): every step is stable");
  // The physical motion over a trial's duration, from rk4 well inside its limit.
  const double rk4_step = 2.0 * std::sqrt(2.0) / omega_.power_iteration / 8.0;
  const GrowthProfile ref =
      profile(scene, Integrator::rk4, rk4_step, omega_.power_iteration, periods_);
  reference_ = std::max(ref.early, ref.late);
}

// Bisection to 1% on a bracket [lo, hi] with lo stable and hi unstable, found by factors of 4
// around the prediction (or the leapfrog limit without one).
StabilityRow StabilityStudy::measure(Integrator integrator) const {
  const scene::Scene& scene = *scene_;
  const double omega = omega_.power_iteration;
  StabilityRow row;
  row.integrator = integrator;
  row.undamped = stable_step(integrator, omega);
  row.predicted = damped_stable_step(scene.model, scene.initial.x, integrator, omega);
  const double leapfrog_limit = 2.0 / omega;
  if (row.predicted && std::isinf(*row.predicted)) {
    // Implicit Euler: no limit to find. Check the largest step of the study, 100× leapfrog's,
    // over 100 steps with the blow-up guard (finite, bounded, energy never 10× its scale above
    // the start): a trial of a few fast periods would be a step or two at such an h.
    row.predicted.reset();
    row.undamped.reset();
    const double h = 100.0 * leapfrog_limit;
    WorldSettings settings = scene.settings;
    settings.integrator = integrator;
    settings.dt = h;
    settings.guard = GuardSettings{};
    World world = scene::make_world(scene, settings, perturbed_start(scene));
    bool ok = true;
    for (int n = 0; n < 100 && ok; ++n) ok = world.step().ok();
    if (ok) {
      row.measured = h;
      row.finding = StabilityFinding::unconditional;
      row.note = "unconditionally stable: stable at 100x the leapfrog limit, the largest h tried";
    } else {
      row.finding = StabilityFinding::unstable_at_large_h;
      row.note = "unstable at 100x the leapfrog limit: " + world.status().message();
    }
    return row;
  }
  const Model& model = scene.model;
  const bool damped =
      model.viscous_drag > 0.0 || std::any_of(model.springs.begin(), model.springs.end(),
                                              [](const Spring& sp) { return sp.damping > 0.0; });
  if (!row.undamped && !damped) {
    // Explicit Euler, RK2 and Taylor-2 multiply an undamped mode's energy by 1 + y² or
    // 1 + y⁴/4 every step (engine/README.md §4): there is no step to find, only growth too slow
    // to see at small h within a finite trial.
    row.finding = StabilityFinding::unstable_at_every_h;
    row.note = "unstable at every h: undamped springs gain energy every step (engine/README.md §4)";
    return row;
  }
  const double guess =
      row.predicted && std::isfinite(*row.predicted) ? *row.predicted : leapfrog_limit;
  double lo = guess / 4.0, hi = guess * 4.0;
  int tries = 0;
  while (!stable_at(scene, integrator, lo, omega, periods_, reference_) && ++tries < 6) lo /= 4.0;
  if (tries == 6) {
    row.finding = StabilityFinding::unstable_at_every_h_tried;
    row.note = detail::format("unstable at every h tried (down to %.3g s)", lo);
    return row;
  }
  tries = 0;
  while (stable_at(scene, integrator, hi, omega, periods_, reference_) && ++tries < 6) hi *= 4.0;
  if (tries == 6) {
    row.measured = hi;
    row.predicted.reset();  // the damped search's own "no limit" is +∞
    row.finding = StabilityFinding::no_limit_found;
    row.note = detail::format("stable at every h tried (up to %.3g s)", hi);
    return row;
  }
  while (hi / lo > 1.01) {
    const double mid = std::sqrt(lo * hi);
    (stable_at(scene, integrator, mid, omega, periods_, reference_) ? lo : hi) = mid;
  }
  row.measured = lo;
  row.unstable = hi;
  if (!row.undamped) {
    row.finding = StabilityFinding::damped_limit;
    row.note = "stable only thanks to the scene's damping";
  }
  if (row.predicted && std::isinf(*row.predicted)) row.predicted.reset();
  return row;
}

}  // namespace ressort::compare
