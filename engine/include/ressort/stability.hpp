#pragma once
/// \file
/// The largest angular frequency of a network and the stable step it allows, without and with
/// damping (engine/README.md §6, §6.1).

#include <optional>

#include "ressort/integrator.hpp"
#include "ressort/model.hpp"

namespace ressort {

/// Estimates of ω_max = √λ_max(M⁻¹K) for the network linearized at positions x, rad/s.
struct OmegaMax {
  double power_iteration = 0.0;  ///< Rayleigh quotient after power iteration (a lower bound), rad/s
  double bound = 0.0;            ///< Gershgorin-type bound √(2 max_i Σ_j k_ij / m_i), rad/s
  int iterations = 0;            ///< power iterations used
};

/// ω_max of the free particles of `model` at positions `x` (3×N, m). Springs are linearized at
/// their rest length (stiffness k u uᵀ); pairwise gravitation adds its tidal stiffness.
OmegaMax estimate_omega_max(const Model& model, const Eigen::Matrix3Xd& x,
                            int max_iterations = 500);

/// Largest stable step for `integrator` on an undamped linear oscillator of frequency ω, s:
/// 2/ω (semi-implicit Euler, Störmer–Verlet, leapfrog), 2√2/ω (rk4), +∞ (implicit Euler), and
/// nothing for explicit Euler, midpoint, Heun and taylor2, which grow at every h on undamped
/// springs (engine/README.md §4).
std::optional<double> stable_step(Integrator integrator, double omega);

/// Largest stable step for `integrator` on the network of `model` linearized at positions `x`
/// (3×N, m) with its damping — the springs' dashpots along their axis and the viscous drag —
/// together with its stiffness, s (engine/README.md §6.1): the largest h, to 0.5%, at which the
/// spectral radius of the scheme's one-step map is at most 1, by power iteration on that map and
/// bisection on h. +∞ for implicit Euler; nothing when the scheme is unstable at every h (explicit
/// Euler, midpoint, Heun and taylor2 on undamped springs). Without any damping it is
/// stable_step(integrator, omega_max), exact there (§4); `omega_max` (rad/s) is ω_max at x
/// (estimate_omega_max), used as the search's starting point and scale.
std::optional<double> damped_stable_step(const Model& model, const Eigen::Matrix3Xd& x,
                                         Integrator integrator, double omega_max);

/// Whether the step h is stable by the same test as damped_stable_step (h ≤ its result, up to
/// the search's 0.5%), from one power iteration instead of a bisection's ten or so: what a
/// warning needs before it knows the limit.
bool damped_step_is_stable(const Model& model, const Eigen::Matrix3Xd& x, Integrator integrator,
                           double omega_max, double h);

}  // namespace ressort
