#pragma once
/// \file
/// Mechanical energy of a network, every term in joules.

#include <optional>

#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort {

/// The energy of a state, split by term, J.
struct Energy {
  double kinetic = 0.0;      ///< Σ ½ m_i |v_i|², J
  double gravity = 0.0;      ///< uniform gravity potential −Σ m_i g·x_i, J (zero at the origin)
  double gravitation = 0.0;  ///< pairwise potential −Σ_{i<j} G m_i m_j / √(r² + ε²), J
  double elastic = 0.0;      ///< Σ ½ k (ℓ − L0)², J
  double external = 0.0;     ///< constant loads' potential −Σ F·x_i, J

  /// All potential terms, J.
  double potential() const { return gravity + gravitation + elastic + external; }
  /// Kinetic plus potential, J.
  double total() const { return kinetic + potential(); }
};

/// The energy of `state` under `model`'s conservative forces (damping has no potential).
Energy compute_energy(const Model& model, const State& state);

/// The terms of `e` that are not sums over the particles (gravitation, elastic, external), for a
/// caller that summed the kinetic and gravity terms in its own pass; `elastic`, J, when the
/// springs' energy at state.x is already known (the step's force pass), else computed here.
void complete_energy(const Model& model, const State& state, Energy& e,
                     std::optional<double> elastic = std::nullopt);

}  // namespace ressort
