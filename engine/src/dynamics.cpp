#include "dynamics.hpp"

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"

namespace ressort {

Dynamics::Dynamics(const Model& model) : model_(model), inverse_mass_(model.size()) {
  for (int i = 0; i < model.size(); ++i) {
    inverse_mass_[i] = model.is_pinned(i) ? 0.0 : 1.0 / model.mass[i];
  }
  // Weight and loads do not depend on the state: precompute their sum once, so a step pays one
  // copy for both instead of a pass per term.
  state_independent_force_ = Eigen::Matrix3Xd::Zero(3, model.size());
  if (model.gravity) state_independent_force_ = *model.gravity * model.mass.transpose();
  for (const ConstantForce& c : model.constant_forces) {
    state_independent_force_.col(c.particle) += c.force;
  }
}

void Dynamics::forces(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                      Eigen::Matrix3Xd& F) const {
  ++evaluations_;
  F = state_independent_force_;
  if (model_.viscous_drag != 0.0) F -= model_.viscous_drag * v;  // course: frottement visqueux
  forces::add_spring_forces(model_.springs, x, v, F);
  if (model_.gravitation) forces::add_gravitation_forces(*model_.gravitation, model_.mass, x, F);
}

void Dynamics::acceleration(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                            Eigen::Matrix3Xd& a) const {
  forces(x, v, a);
  scale_by_inverse_mass(a);
}

void Dynamics::acceleration_derivative(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                                       const Eigen::Matrix3Xd& dx, const Eigen::Matrix3Xd& dv,
                                       Eigen::Matrix3Xd& out) const {
  out.setZero();
  if (model_.viscous_drag != 0.0) out -= model_.viscous_drag * dv;
  forces::add_spring_jacobian_product(model_.springs, x, v, dx, dv, out);
  if (model_.gravitation) {
    forces::add_gravitation_jacobian_product(*model_.gravitation, model_.mass, x, dx, out);
  }
  scale_by_inverse_mass(out);
}

}  // namespace ressort
