#include "ressort/guard.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "format.hpp"
#include "parallel.hpp"
#include "particle_sums.hpp"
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

namespace {

// One chunk of the guard's pass (parallel.hpp): its first offender, else its energy sums.
struct ChunkVerdict {
  StepOutcome outcome = StepOutcome::ok;
  int particle = -1;
  detail::ParticleSums sums;
};

ChunkVerdict check_chunk(const Model& model, const State& state, double max_coordinate, bool energy,
                         Eigen::Index begin, Eigen::Index end) {
  ChunkVerdict v;
  for (Eigen::Index i = begin; i < end; ++i) {
    if (!state.x.col(i).allFinite() || !state.v.col(i).allFinite()) {
      v.outcome = StepOutcome::non_finite;
    } else if (state.x.col(i).cwiseAbs().maxCoeff() > max_coordinate) {
      v.outcome = StepOutcome::out_of_bounds;
    }
    if (v.outcome != StepOutcome::ok) {
      v.particle = static_cast<int>(i);
      return v;
    }
  }
  if (energy) v.sums = detail::particle_sums(model, state, begin, end);
  return v;
}

}  // namespace

GuardVerdict BlowUpGuard::check(const Model& model, const State& state,
                                std::optional<double> elastic, int threads) const {
  GuardVerdict verdict;
  if (!settings_.enabled) return verdict;
  // The particles in chunks (parallel.hpp), each read twice while it is in cache: finiteness
  // and bounds, the first offender in particle order, then the kinetic and gravity terms with
  // compute_energy's arithmetic (chunk sums in chunk order: the same value, bit for bit, on
  // every thread count).
  const bool energy = settings_.energy_factor > 0.0;
  const Eigen::Index n = state.x.cols();
  Energy e;
  const auto judge = [&](const ChunkVerdict& c) {
    if (c.outcome != StepOutcome::ok) {
      verdict.outcome = c.outcome;
      verdict.particle = c.particle;
      return false;
    }
    e.kinetic += c.sums.kinetic;
    e.gravity += c.sums.gravity;
    return true;
  };
  if (threads <= 1 || parallel::chunks(n) <= 1) {
    for (Eigen::Index c = 0; c < parallel::chunks(n); ++c) {
      const Eigen::Index begin = c * parallel::kChunk;
      if (!judge(check_chunk(model, state, settings_.max_coordinate, energy, begin,
                             std::min(n, begin + parallel::kChunk))))
        return verdict;
    }
  } else {
    std::vector<ChunkVerdict> chunks(static_cast<std::size_t>(parallel::chunks(n)));
    parallel::for_chunks(n, threads, [&](Eigen::Index c, Eigen::Index begin, Eigen::Index end) {
      chunks[static_cast<std::size_t>(c)] =
          check_chunk(model, state, settings_.max_coordinate, energy, begin, end);
    });
    for (const ChunkVerdict& c : chunks)
      if (!judge(c)) return verdict;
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
