#include "finite_check.hpp"

#include <cmath>
#include <cstdio>

namespace ressort::scene::detail {

namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

std::optional<Overflow> find_overflow(const BodyDef& def, bool mesh) {
  const int n = def.size();
  const auto mass = [&](int i) {
    return def.masses.size() == n ? def.masses[i] : def.total_mass / std::max(n, 1);
  };
  const auto at = [&](const std::string& own, const std::string& in_mesh) {
    return mesh ? "/mesh" + in_mesh : own;
  };
  constexpr const char* scale_fix =
      "give values in SI units of a size a simulation can hold: energies and forces must stay "
      "below 1.8e308";
  // Every term of the start energy, and their sum, must be finite.
  double energy = 0.0;
  for (int i = 0; i < n; ++i) {
    const double reach = def.positions.col(i).cwiseAbs().maxCoeff();
    if (!(reach <= max_initial_coordinate)) {
      return Overflow{at("/particles/" + std::to_string(i) + "/position", "/translation"),
                      "particle " + std::to_string(i) + " starts at " + number(reach) +
                          " m from the origin, beyond the 1e10 m where the blow-up guard stops "
                          "every run",
                      "place the body within 1e10 m of the origin"};
    }
    if (def.velocities.cols() == n) {
      const double kinetic = 0.5 * mass(i) * def.velocities.col(i).squaredNorm();
      energy += kinetic;
      if (!std::isfinite(kinetic) || !std::isfinite(energy)) {
        return Overflow{at("/particles/" + std::to_string(i) + "/velocity", "/velocity"),
                        "the kinetic energy of particle " + std::to_string(i) +
                            " overflows (a velocity component of " +
                            number(def.velocities.col(i).cwiseAbs().maxCoeff()) +
                            " m/s, m = " + number(mass(i)) + " kg)",
                        scale_fix};
      }
    }
  }
  for (std::size_t k = 0; k < def.springs.size(); ++k) {
    const Spring& s = def.springs[k];
    const double length = (def.positions.col(s.j) - def.positions.col(s.i)).norm();
    const double stretch = std::abs(length - s.rest_length);
    const double elastic = 0.5 * s.stiffness * stretch * stretch;
    energy += elastic;
    // The force k|ℓ − L0| and the acceleration it gives the lighter end, k(ℓ + L0)/m, bound
    // what the first steps compute.
    const double light = std::min(mass(s.i), mass(s.j));
    const double acceleration = s.stiffness * (length + s.rest_length) / light;
    if (!std::isfinite(elastic) || !std::isfinite(energy) || !std::isfinite(acceleration) ||
        !(s.rest_length <= 2 * max_initial_coordinate)) {
      return Overflow{at("/springs/" + std::to_string(k), "/springs"),
                      "spring " + std::to_string(k) + " overflows: k = " + number(s.stiffness) +
                          " N/m, rest length " + number(s.rest_length) + " m, length " +
                          number(length) + " m, lighter end " + number(light) +
                          " kg give an energy ½k(ℓ − L0)² of " + number(elastic) +
                          " J and an acceleration k(ℓ + L0)/m of " + number(acceleration) + " m/s²",
                      scale_fix};
    }
  }
  return std::nullopt;
}

}  // namespace ressort::scene::detail
