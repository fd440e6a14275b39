#pragma once
// Newtonian gravitation between every pair of particles, with Plummer softening ε:
// F_i = G m_i m_j d / s³, d = x_j − x_i, s = √(|d|² + ε²); potential −G m_i m_j / s.
// Each pair is visited once and gets ±F (course: "gravitation universelle").
// A pair with s = 0 (coincident particles, no softening) has no direction and is skipped.

#include <Eigen/Core>

#include "ressort/model.hpp"

namespace ressort::forces {

/// F += gravitational forces. mass is N, x and F are 3×N.
void add_gravitation_forces(const Gravitation& g, const Eigen::VectorXd& mass,
                            const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& F);

/// out += (∂F/∂x) dx: the tidal Jacobian G m_i m_j (I/s³ − 3 d dᵀ/s⁵) per pair.
void add_gravitation_jacobian_product(const Gravitation& g, const Eigen::VectorXd& mass,
                                      const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& dx,
                                      Eigen::Matrix3Xd& out);

/// ∂F_i/∂x_j for one pair, N/m.
Eigen::Matrix3d gravitation_block(const Gravitation& g, double mi, double mj,
                                  const Eigen::Vector3d& d);

/// −Σ_{i<j} G m_i m_j / s, J.
double gravitation_energy(const Gravitation& g, const Eigen::VectorXd& mass,
                          const Eigen::Matrix3Xd& x);

}  // namespace ressort::forces
