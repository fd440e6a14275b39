#include "linear_network.hpp"

#include <algorithm>

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"

namespace ressort::stability {

// The blocks of engine/README.md §2.1 at the state x, in the clamped form of the implicit solver
// (§2.1): the transverse term k (1 − L0/ℓ) is kept for stretched springs only, since a compressed
// spring's negative term is buckling, which no step size cures. The damping force's dependence on
// the direction, (c/ℓ)[u wᵀ P + (w·u) P], is proportional to the relative velocity w and vanishes
// for a network at rest or moving rigidly, as scenes start; it is left out.
LinearNetwork::LinearNetwork(const Model& model, const Eigen::Matrix3Xd& x)
    : model_(model), x_(x), inverse_mass_(model.size()) {
  for (int i = 0; i < model.size(); ++i)
    inverse_mass_[i] = model.is_pinned(i) ? 0.0 : 1.0 / model.mass[i];
  links_.reserve(model.springs.size());
  for (const Spring& s : model.springs) {
    const forces::SpringFrame f = forces::spring_frame(x.col(s.i), x.col(s.j), s.rest_length);
    Eigen::Vector3d u = f.u;
    double transverse = 0.0;
    if (s.rest_length == 0.0) {
      // F = k d is smooth through ℓ = 0: the Jacobian is k I whatever the direction.
      u = Eigen::Vector3d::UnitX();
      transverse = s.stiffness;
    } else if (!f.degenerate) {
      transverse = s.stiffness * std::max(0.0, 1.0 - s.rest_length / f.length);
    }
    // A degenerate spring (no direction) has no force and no Jacobian (§2.1): u = 0 and
    // transverse = 0 make both of its blocks zero.
    links_.push_back(
        {{static_cast<float>(u.x()), static_cast<float>(u.y()), static_cast<float>(u.z())},
         static_cast<float>(transverse)});
    if (s.rest_length == 0.0 || !f.degenerate) damped_ = damped_ || s.damping > 0.0;
  }
  damped_ = damped_ || model.viscous_drag > 0.0;
  if (model.gravitation) tidal_.resize(3, model.size());
}

void LinearNetwork::acceleration(const Eigen::Matrix3Xd& y, const Eigen::Matrix3Xd& w,
                                 Eigen::Matrix3Xd& out) const {
  out.setZero(3, y.cols());
  const std::size_t n = links_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Spring& s = model_.springs[k];
    const Link& l = links_[k];
    const Eigen::Vector3d u(l.u[0], l.u[1], l.u[2]);
    const double transverse = l.transverse;
    const Eigen::Vector3d dy = y.col(s.j) - y.col(s.i);
    const double along = u.dot(dy);
    // A degenerate spring has u = 0: its axial and damping terms vanish with u.
    const Eigen::Vector3d fi = (s.stiffness - transverse) * along * u + transverse * dy +
                               s.damping * u.dot(w.col(s.j) - w.col(s.i)) * u;
    out.col(s.i) += fi;
    out.col(s.j) -= fi;
  }
  if (model_.viscous_drag > 0.0) out -= model_.viscous_drag * w;
  if (model_.gravitation) {
    tidal_.setZero();
    forces::add_gravitation_jacobian_product(*model_.gravitation, model_.mass, x_, y, tidal_);
    out += tidal_;
  }
  out.array().rowwise() *= inverse_mass_.transpose().array();
}

}  // namespace ressort::stability
