#include "ressort/step_status.hpp"

#include <string>

#include "format.hpp"

namespace ressort {

using detail::format;

std::string StepStatus::message() const {
  if (ok()) return "ok";
  const std::string name(integrator_name(integrator));
  std::string cause;
  switch (outcome) {
    case StepOutcome::non_finite:
      cause = format("particle %d got a non-finite position or velocity", particle);
      break;
    case StepOutcome::out_of_bounds:
      cause = format("particle %d left the |x| < %g m box", particle, max_coordinate);
      break;
    case StepOutcome::energy_growth:
      cause = format("total energy rose from %.6g J to %.6g J", initial_energy, energy);
      break;
    case StepOutcome::ok:
      break;
  }
  return format("unstable at step %lld (t = %.6g s) with %s: %s; %s", static_cast<long long>(step),
                t, name.c_str(), cause.c_str(),
                stability_advice(integrator, omega_max, stable_dt, dt).c_str());
}

}  // namespace ressort
