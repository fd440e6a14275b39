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
    Link l{s.i, s.j, f.u, s.stiffness, 0.0, s.damping};
    if (s.rest_length == 0.0) {
      // F = k d is smooth through ℓ = 0: the Jacobian is k I whatever the direction.
      l.u = Eigen::Vector3d::UnitX();
      l.transverse = s.stiffness;
    } else if (f.degenerate) {
      l.axial = 0.0;  // no direction: no force, no Jacobian (§2.1)
      l.damping = 0.0;
    } else {
      l.transverse = s.stiffness * std::max(0.0, 1.0 - s.rest_length / f.length);
    }
    damped_ = damped_ || l.damping > 0.0;
    links_.push_back(l);
  }
  damped_ = damped_ || model.viscous_drag > 0.0;
  if (model.gravitation) tidal_.resize(3, model.size());
}

void LinearNetwork::acceleration(const Eigen::Matrix3Xd& y, const Eigen::Matrix3Xd& w,
                                 Eigen::Matrix3Xd& out) const {
  out.setZero(3, y.cols());
  for (const Link& l : links_) {
    const Eigen::Vector3d dy = y.col(l.j) - y.col(l.i);
    const double along = l.u.dot(dy);
    const Eigen::Vector3d fi = (l.axial - l.transverse) * along * l.u + l.transverse * dy +
                               l.damping * l.u.dot(w.col(l.j) - w.col(l.i)) * l.u;
    out.col(l.i) += fi;
    out.col(l.j) -= fi;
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
