#pragma once
// The network linearized at one state (engine/README.md §6.1): the acceleration of a small
// perturbation (y, w) of positions and velocities, a = M⁻¹ [(∂F/∂x) y + (∂F/∂v) w], with the
// stiffness, the springs' dashpots along their axis and the viscous drag together. The damped
// stable-step predictor steps each explicit integrator on this linear system.

#include <Eigen/Core>
#include <vector>
#include "ressort/model.hpp"

namespace ressort::stability {

class LinearNetwork {
 public:
  /// `model` linearized at positions `x` (3×N, m); both must outlive this object.
  LinearNetwork(const Model& model, const Eigen::Matrix3Xd& x);

  /// a = M⁻¹ [(∂F/∂x) y + (∂F/∂v) w], m/s², into out (3×N, overwritten); zero on pinned
  /// particles. y in m, w in m/s.
  void acceleration(const Eigen::Matrix3Xd& y, const Eigen::Matrix3Xd& w,
                    Eigen::Matrix3Xd& out) const;

  /// 1/m_i, 1/kg; 0 for pinned particles.
  const Eigen::VectorXd& inverse_mass() const { return inverse_mass_; }
  /// True if the network has any damping (a spring's c > 0 or drag ν > 0).
  bool damped() const { return damped_; }

 private:
  // One spring's blocks (the spring's k and c are read from the model): ∂F_i/∂x_j = k u uᵀ +
  // transverse (I − u uᵀ). In single precision, 16 bytes a spring instead of 56 with indices and
  // coefficients in double (15 MB at 256²): the predictor resolves the step to 0.5%, and a
  // relative change of 1e-7 in the blocks moves the spectrum by as little.
  struct Link {
    float u[3];        // unit direction at x
    float transverse;  // N/m, k (1 − L0/ℓ)₊
  };
  const Model& model_;
  const Eigen::Matrix3Xd& x_;
  Eigen::VectorXd inverse_mass_;
  std::vector<Link> links_;
  bool damped_ = false;
  mutable Eigen::Matrix3Xd tidal_;  // gravitation's Jacobian product, sized once
};

}  // namespace ressort::stability
