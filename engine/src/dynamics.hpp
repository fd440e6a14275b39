#pragma once
// The right-hand side of the first-order system [x, v]' = [v, a(x, v)], a = M⁻¹ F(x, v)
// (course: "F = m a se ramène à un système du premier ordre"). Built once per world from the
// model; each force term is visited only if the model has it.

#include <Eigen/Core>
#include <cstdint>

#include "ressort/model.hpp"

namespace ressort {

class Dynamics {
 public:
  explicit Dynamics(const Model& model);

  /// F(x, v), N, into F (3×N, overwritten). Counted in evaluations().
  void forces(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F) const;
  /// a = M⁻¹ F(x, v), m/s², into a (3×N, overwritten); zero on pinned particles.
  void acceleration(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                    Eigen::Matrix3Xd& a) const;
  /// M⁻¹ [(∂F/∂x) dx + (∂F/∂v) dv], m/s², into out (3×N, overwritten): the directional
  /// derivative of a, exact (Taylor-2 uses it for ȧ).
  void acceleration_derivative(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                               const Eigen::Matrix3Xd& dx, const Eigen::Matrix3Xd& dv,
                               Eigen::Matrix3Xd& out) const;

  /// Applies M⁻¹ column by column: a_i = F_i / m_i, and 0 for pinned particles.
  void scale_by_inverse_mass(Eigen::Matrix3Xd& m) const {
    m.array().rowwise() *= inverse_mass_.transpose().array();
  }

  const Model& model() const { return model_; }
  /// Calls of forces() so far (acceleration() included): the "force evaluations" that the
  /// work-precision study reports per run (World::force_evaluations()).
  std::int64_t evaluations() const { return evaluations_; }
  /// 1/m_i, 1/kg; 0 for pinned particles.
  const Eigen::VectorXd& inverse_mass() const { return inverse_mass_; }

 private:
  const Model& model_;
  Eigen::VectorXd inverse_mass_;
  Eigen::Matrix3Xd state_independent_force_;  // m_i g plus the constant loads, N
  mutable std::int64_t evaluations_ = 0;      // forces() calls; a counter, not state
};

}  // namespace ressort
