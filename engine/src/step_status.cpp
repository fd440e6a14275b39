#include "ressort/step_status.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace ressort {

namespace {
std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}
}  // namespace

std::string StepStatus::message() const {
  if (ok()) return "ok";
  const std::string name(integrator_name(integrator));
  std::string cause;
  switch (outcome) {
    case StepOutcome::non_finite:
      cause = format("particle %d got a non-finite position or velocity", particle);
      break;
    case StepOutcome::out_of_bounds:
      cause = format("particle %d left the |x| < 1e10 m box", particle);
      break;
    case StepOutcome::energy_growth:
      cause = format("total energy rose from %.6g J to %.6g J", initial_energy, energy);
      break;
    case StepOutcome::ok:
      break;
  }
  std::string advice;
  if (stable_dt && std::isinf(*stable_dt)) {
    advice =
        format("%s has no step limit here (omega_max = %.6g rad/s); reduce dt or check the scene",
               name.c_str(), omega_max);
  } else if (stable_dt) {
    advice =
        format("the largest stable step for %s is %.6g s (omega_max = %.6g rad/s), dt was %.6g s",
               name.c_str(), *stable_dt, omega_max, dt);
  } else {
    // Explicit Euler and the RK2 family amplify every undamped mode (PHYSICS.md §2).
    advice = format(
        "%s has no stable step on undamped springs (omega_max = %.6g rad/s); use "
        "semi-implicit-euler or leapfrog with dt < %.6g s, or implicit-euler",
        name.c_str(), omega_max, omega_max > 0.0 ? 2.0 / omega_max : INFINITY);
  }
  return format("unstable at step %lld (t = %.6g s) with %s: %s; %s", static_cast<long long>(step),
                t, name.c_str(), cause.c_str(), advice.c_str());
}

}  // namespace ressort
