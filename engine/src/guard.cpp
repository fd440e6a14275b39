#include "ressort/guard.hpp"

#include <algorithm>
#include <cmath>

#include "format.hpp"
#include "ressort/energy.hpp"
#include "ressort/stability.hpp"

namespace ressort {

const char* outcome_name(StepOutcome outcome) {
  switch (outcome) {
    case StepOutcome::ok:
      return "ok";
    case StepOutcome::non_finite:
      return "non-finite";
    case StepOutcome::out_of_bounds:
      return "out-of-bounds";
    case StepOutcome::energy_growth:
      return "energy-growth";
  }
  return "ok";
}

// E_scale (engine/README.md, "Blow-up guard"): |E|, or the scene's own energy scale when larger,
// so that a scene whose energy starts at zero or below (a particle at the origin, a bound orbit)
// is still guarded. The load term uses a 1 m reference length for bodies smaller than that.
double guard_energy_scale(const Model& model, const State& state, double extra_load) {
  const Energy e = compute_energy(model, state);
  double size = 1.0;
  if (state.x.cols() > 0)
    size = std::max(size, (state.x.rowwise().maxCoeff() - state.x.rowwise().minCoeff()).norm());
  double load = extra_load;
  if (model.gravity) load += model.mass.sum() * model.gravity->norm();
  for (const ConstantForce& c : model.constant_forces) load += c.force.norm();
  return std::max(std::abs(e.total()),
                  e.kinetic + e.elastic + std::abs(e.gravitation) + load * size);
}

BlowUpGuard::BlowUpGuard(const Model& model, const State& reference, const GuardSettings& settings,
                         double extra_load)
    : settings_(settings) {
  rebase(model, reference, extra_load);
}

void BlowUpGuard::rebase(const Model& model, const State& state, double extra_load) {
  if (!settings_.enabled) return;
  reference_energy_ = compute_energy(model, state).total();
  energy_scale_ = guard_energy_scale(model, state, extra_load);
}

GuardVerdict BlowUpGuard::check(const Model& model, const State& state,
                                std::optional<double> elastic) const {
  GuardVerdict verdict;
  if (!settings_.enabled) return verdict;
  // One pass over the particles: finiteness and bounds, stopping at the first offender, and the
  // kinetic and gravity terms with compute_energy's arithmetic (the same value, bit for bit).
  const bool energy = settings_.energy_factor > 0.0;
  Energy e;
  for (Eigen::Index i = 0; i < state.x.cols(); ++i) {
    if (!state.x.col(i).allFinite() || !state.v.col(i).allFinite()) {
      verdict.outcome = StepOutcome::non_finite;
    } else if (state.x.col(i).cwiseAbs().maxCoeff() > settings_.max_coordinate) {
      verdict.outcome = StepOutcome::out_of_bounds;
    }
    if (verdict.outcome != StepOutcome::ok) {
      verdict.particle = static_cast<int>(i);
      return verdict;
    }
    if (energy) {
      e.kinetic += 0.5 * model.mass[i] * state.v.col(i).squaredNorm();
      if (model.gravity) e.gravity -= model.mass[i] * model.gravity->dot(state.x.col(i));
    }
  }
  if (energy) {
    complete_energy(model, state, e, elastic);
    verdict.energy = e.total();
    // An energy that overflowed is refused whatever the factor (an infinite factor keeps only
    // this): no output ever holds a non-finite number.
    if (!std::isfinite(verdict.energy) ||
        verdict.energy - reference_energy_ > (settings_.energy_factor - 1.0) * energy_scale_) {
      verdict.outcome = StepOutcome::energy_growth;
    }
  }
  return verdict;
}

using detail::format;

std::string stability_advice(Integrator integrator, double omega_max, std::optional<double> stable,
                             double dt) {
  const std::string name(integrator_name(integrator));
  if (stable && std::isinf(*stable)) {
    return format(
        "%s has no step limit here (omega_max = %.6g rad/s); reduce dt or check the scene",
        name.c_str(), omega_max);
  }
  if (stable && *stable < dt) {
    return format(
        "the largest stable step for %s is %.6g s (omega_max = %.6g rad/s), dt was %.6g s",
        name.c_str(), *stable, omega_max, dt);
  }
  if (stable) {
    // The step was inside the predicted range: what the linearization at the initial state
    // leaves out (contacts, large deformations, §6.1) made it unstable, so the prediction is no
    // advice here.
    return format(
        "dt = %.6g s was below the largest stable step predicted for %s, %.6g s (omega_max = "
        "%.6g rad/s, linearized at the initial state), which did not hold here; use dt < %.6g s",
        dt, name.c_str(), *stable, omega_max, 0.5 * dt);
  }
  // Explicit Euler and the RK2 family amplify every undamped mode (engine/README.md §4).
  return format(
      "%s has no stable step on undamped springs (omega_max = %.6g rad/s); use "
      "semi-implicit-euler or leapfrog with dt < %.6g s, or implicit-euler",
      name.c_str(), omega_max, omega_max > 0.0 ? 2.0 / omega_max : INFINITY);
}

std::string stability_advice(Integrator integrator, double omega_max, double dt) {
  return stability_advice(integrator, omega_max, stable_step(integrator, omega_max), dt);
}

}  // namespace ressort
