#pragma once
/// \file
/// The time integrators of the course (course: "Méthodes d'intégration numérique") plus
/// linearized implicit Euler (Baraff & Witkin 1998). Formulas: engine/README.md §3.

#include <optional>
#include <span>
#include <string_view>

namespace ressort {

/// Which scheme advances the state [x, v] by one step h.
enum class Integrator {
  explicit_euler,       ///< x' = x + h v, v' = v + h a(x, v). Order 1.
  semi_implicit_euler,  ///< v' = v + h a(x, v), x' = x + h v' (course form). Order 1, symplectic.
  stormer_verlet,       ///< x' = 2x - x_prev + h² a(x). Order 2.
  leapfrog,        ///< course form: v(t+h/2) = v(t-h/2) + h a(t), x' = x + h v(t+h/2). Order 2.
  taylor2,         ///< second-order Taylor with ȧ from the force Jacobians. Order 2.
  midpoint,        ///< explicit midpoint Runge–Kutta. Order 2.
  heun,            ///< Heun's (explicit trapezoidal) Runge–Kutta. Order 2.
  rk4,             ///< classic four-stage Runge–Kutta. Order 4.
  implicit_euler,  ///< linearized backward Euler, one sparse CG solve per step. Order 1.
  /// backward Euler by local/global iterations over a prefactored constant matrix (Liu,
  /// Bargteil, O'Brien & Kavan 2013), SolverSettings::local_global_iterations of them. Order 1.
  fast_mass_spring,
};

/// The scene/command-line name of an integrator, e.g. "semi-implicit-euler".
std::string_view integrator_name(Integrator integrator);

/// The integrator called `name`, or nothing if no integrator has that name.
std::optional<Integrator> integrator_from_name(std::string_view name);

/// Every integrator, in the order of the enum.
std::span<const Integrator> all_integrators();

/// Global order of accuracy of the scheme on smooth problems (1, 2 or 4).
int integrator_order(Integrator integrator);

/// True for the schemes that solve a system each step (implicit Euler, fast mass-spring):
/// stable at every h on the linear networks of engine/README.md §3.9, §3.11, with solver counters.
bool integrator_is_implicit(Integrator integrator);

}  // namespace ressort
