#pragma once
/// \file
/// What the blow-up guard reports after a step (engine/README.md §9).

#include <cstdint>
#include <optional>
#include <string>

#include "ressort/guard.hpp"
#include "ressort/integrator.hpp"

namespace ressort {

/// The result of World::step. When not ok, the world keeps the last good state and refuses to
/// step until World::set_state is called.
struct StepStatus {
  StepOutcome outcome = StepOutcome::ok;  ///< ok or why the step was refused
  std::int64_t step = 0;                  ///< index of the refused step (1 = the first step)
  double t = 0.0;                         ///< time the refused step would have reached, s
  Integrator integrator = Integrator::semi_implicit_euler;  ///< integrator that failed
  double dt = 0.0;                                          ///< step size used, s
  int particle = -1;                                        ///< first offending particle, or −1
  double max_coordinate = 1e10;  ///< the guard's bound on |x|, m (GuardSettings::max_coordinate)
  double energy = 0.0;           ///< total energy the refused step reached, J
  double initial_energy = 0.0;   ///< total energy at the start, J
  double omega_max = 0.0;        ///< ω_max of the network at its initial state, rad/s
  /// Largest stable step for `integrator` with the network's damping (damped_stable_step at the
  /// initial state, engine/README.md §6.1), s; +∞ for implicit Euler; none if unstable at every h.
  std::optional<double> stable_dt;

  /// True if the step was accepted.
  bool ok() const { return outcome == StepOutcome::ok; }
  /// One line naming the step, the time, the integrator, the cause and a stable step size.
  std::string message() const;
};

}  // namespace ressort
