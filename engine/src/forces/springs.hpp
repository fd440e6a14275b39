#pragma once
// Hooke springs with axial damping: force, Jacobians and energy as pure functions of values
// (engine/README.md §2.1; Baraff & Witkin 1998 §4.1 for the Jacobian blocks).

#include <Eigen/Core>
#include <span>

#include "ressort/model.hpp"

namespace ressort::forces {

/// Spring geometry: ℓ = |x_j − x_i| and u = (x_j − x_i)/ℓ. A degenerate spring (ℓ = 0, or ℓ below
/// 1e-12·L0) has no direction: its force and Jacobian are taken as zero (L0 = 0 springs excepted,
/// whose force k d is smooth through ℓ = 0). Never divides by zero.
struct SpringFrame {
  Eigen::Vector3d d;  ///< x_j − x_i, m
  double length;      ///< ℓ, m
  Eigen::Vector3d u;  ///< unit direction, or zero when degenerate
  bool degenerate;    ///< no direction
};

inline SpringFrame spring_frame(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, double L0) {
  SpringFrame f;
  f.d = xj - xi;
  f.length = f.d.norm();
  f.degenerate = !(f.length > 1e-12 * L0) || f.length == 0.0;
  f.u = f.degenerate ? Eigen::Vector3d::Zero() : Eigen::Vector3d(f.d / f.length);
  return f;
}

/// Force on particle i, N: k (ℓ − L0) u + c ((v_j − v_i)·u) u. The force on j is its opposite.
inline Eigen::Vector3d spring_force(const SpringFrame& f, const Eigen::Vector3d& vi,
                                    const Eigen::Vector3d& vj, const Spring& s) {
  if (f.degenerate)
    return s.rest_length == 0.0 ? Eigen::Vector3d(s.stiffness * f.d) : Eigen::Vector3d::Zero();
  return (s.stiffness * (f.length - s.rest_length) + s.damping * (vj - vi).dot(f.u)) * f.u;
}

/// Elastic energy ½ k (ℓ − L0)², J.
inline double spring_energy(const Spring& s, const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  const double stretch = (xj - xi).norm() - s.rest_length;
  return 0.5 * s.stiffness * stretch * stretch;
}

/// (∂F_i/∂x_j) δ, N, for δ = δx_j − δx_i: k [u uᵀ + (1 − L0/ℓ)(I − u uᵀ)] δ plus, when `exact`,
/// the damping force's dependence on the direction, (c/ℓ) [u wᵀ P + (w·u) P] δ with
/// w = v_j − v_i and P = I − u uᵀ. With `exact` false the transverse term is clamped at zero for
/// compressed springs, (1 − L0/ℓ)₊, and the damping term dropped, so the matrix stays symmetric
/// negative semidefinite for the implicit solver (Choi & Ko 2002 §4; Baraff & Witkin 1998 §5.2).
inline Eigen::Vector3d spring_dfdx_times(const SpringFrame& f, const Spring& s,
                                         const Eigen::Vector3d& w, const Eigen::Vector3d& delta,
                                         bool exact) {
  if (f.degenerate)
    return s.rest_length == 0.0 ? Eigen::Vector3d(s.stiffness * delta) : Eigen::Vector3d::Zero();
  const double along = f.u.dot(delta);
  const Eigen::Vector3d transverse = delta - along * f.u;
  double geometric = 1.0 - s.rest_length / f.length;
  if (!exact && geometric < 0.0) geometric = 0.0;
  Eigen::Vector3d out = s.stiffness * (along * f.u + geometric * transverse);
  if (exact && s.damping != 0.0) {
    out += (s.damping / f.length) * (w.dot(transverse) * f.u + w.dot(f.u) * transverse);
  }
  return out;
}

/// ∂F_i/∂x_j as a 3×3 matrix, N/m, in the symmetric (implicit-solver) form of spring_dfdx_times.
Eigen::Matrix3d spring_stiffness_block(const SpringFrame& f, const Spring& s);

/// ∂F_i/∂v_j = c u uᵀ, N·s/m.
inline Eigen::Matrix3d spring_damping_block(const SpringFrame& f, const Spring& s) {
  return s.damping * f.u * f.u.transpose();
}

/// One spring's (∂F_i/∂x) dx + (∂F_i/∂v) dv, exact Jacobian (Taylor-2's ȧ), N/s: added to
/// particle i and subtracted from j (forces::SpringPass::add_jacobian_product).
Eigen::Vector3d spring_jacobian_product(const Spring& s, const Eigen::Matrix3Xd& x,
                                        const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& dx,
                                        const Eigen::Matrix3Xd& dv);

/// Σ ½ k (ℓ − L0)², J.
double springs_energy(std::span<const Spring> springs, const Eigen::Matrix3Xd& x);

}  // namespace ressort::forces
