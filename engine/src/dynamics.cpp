#include "dynamics.hpp"

#include <algorithm>

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"
#include "parallel.hpp"

namespace ressort {

Dynamics::Dynamics(const Model& model, const Loads* loads, int threads)
    : model_(model), loads_(loads), threads_(threads) {
  refresh();
}

void Dynamics::refresh() {
  const Model& model = model_;
  ++generation_;
  springs_.prepare(model.springs, model.size(), threads_);
  inverse_mass_.resize(model.size());
  for (int i = 0; i < model.size(); ++i) {
    inverse_mass_[i] = model.is_pinned(i) ? 0.0 : 1.0 / model.mass[i];
  }
  // Weight, loads and input forces do not depend on the state: precompute their sum once, so a
  // step pays one copy for all of them instead of a pass per term.
  state_independent_force_ = Eigen::Matrix3Xd::Zero(3, model.size());
  if (model.gravity) state_independent_force_ = *model.gravity * model.mass.transpose();
  for (const ConstantForce& c : model.constant_forces) {
    state_independent_force_.col(c.particle) += c.force;
  }
  if (loads_) {
    if (loads_->persistent.cols() > 0) state_independent_force_ += loads_->persistent;
    if (loads_->one_shot.cols() > 0) state_independent_force_ += loads_->one_shot;
    if (loads_->wind && xs_.cols() != model.size()) {
      xs_.resize(3, model.size());
      vs_.resize(3, model.size());
      fs_.resize(3, model.size());
    }
  }
}

void Dynamics::forces(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F,
                      double* elastic) const {
  ++evaluations_;
  F.resize(3, state_independent_force_.cols());
  // Column by column, split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(F.cols(), threads(), [&](Eigen::Index b, Eigen::Index k) {
    if (model_.viscous_drag != 0.0) {  // course: frottement visqueux
      F.middleCols(b, k) =
          state_independent_force_.middleCols(b, k) - model_.viscous_drag * v.middleCols(b, k);
    } else {
      F.middleCols(b, k) = state_independent_force_.middleCols(b, k);
    }
  });
  springs_.add(model_.springs, x, v, F, elastic);
  if (model_.gravitation) forces::add_gravitation_forces(*model_.gravitation, model_.mass, x, F);
  if (loads_) {
    if (loads_->wind) add_wind(x, v, F);
    if (loads_->grab) add_grab(x, v, F);
  }
}

// One third of each triangle's aerodynamic force on each corner (a lumped load, as the masses).
void Dynamics::add_wind(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                        Eigen::Matrix3Xd& F) const {
  const SurfaceMap& s = *loads_->surface;
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d vt = (s.at(v, t[0]) + s.at(v, t[1]) + s.at(v, t[2])) / 3.0;
    const Eigen::Vector3d f = wind_force(s.at(x, t[0]), s.at(x, t[1]), s.at(x, t[2]), vt,
                                         *loads_->wind, loads_->aerodynamics) /
                              3.0;
    for (int c = 0; c < 3; ++c) s.spread(t[static_cast<std::size_t>(c)], f, F);
  }
}

void Dynamics::add_grab(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                        Eigen::Matrix3Xd& F) const {
  const SurfaceMap& s = *loads_->surface;
  const GrabSpring& g = *loads_->grab;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), pv = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    p += g.weights[c] * s.at(x, g.corners[static_cast<std::size_t>(c)]);
    pv += g.weights[c] * s.at(v, g.corners[static_cast<std::size_t>(c)]);
  }
  const Eigen::Vector3d f = g.stiffness * (g.target - p) - g.damping * pv;
  for (int c = 0; c < 3; ++c) s.spread(g.corners[static_cast<std::size_t>(c)], g.weights[c] * f, F);
}

void Dynamics::acceleration(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                            Eigen::Matrix3Xd& a, double* elastic) const {
  forces(x, v, a, elastic);
  scale_by_inverse_mass(a);
}

void Dynamics::acceleration_derivative(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                                       const Eigen::Matrix3Xd& dx, const Eigen::Matrix3Xd& dv,
                                       Eigen::Matrix3Xd& out) const {
  // Column by column, split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(out.cols(), threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.middleCols(b, k).setZero();
    if (model_.viscous_drag != 0.0)
      out.middleCols(b, k) -= model_.viscous_drag * dv.middleCols(b, k);
  });
  springs_.add_jacobian_product(model_.springs, x, v, dx, dv, out);
  if (model_.gravitation) {
    forces::add_gravitation_jacobian_product(*model_.gravitation, model_.mass, x, dx, out);
  }
  if (loads_ && loads_->grab) {
    // The grab force is linear: dF = −k dp − c dṗ at the point, carried by its corners.
    const SurfaceMap& s = *loads_->surface;
    const GrabSpring& g = *loads_->grab;
    Eigen::Vector3d dp = Eigen::Vector3d::Zero(), dpv = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c) {
      dp += g.weights[c] * s.at(dx, g.corners[static_cast<std::size_t>(c)]);
      dpv += g.weights[c] * s.at(dv, g.corners[static_cast<std::size_t>(c)]);
    }
    const Eigen::Vector3d df = -g.stiffness * dp - g.damping * dpv;
    for (int c = 0; c < 3; ++c)
      s.spread(g.corners[static_cast<std::size_t>(c)], g.weights[c] * df, out);
  }
  if (loads_ && loads_->wind) {
    // Forward difference of the wind force along (dx, dv), step ε scaled to the state so the
    // truncation (O(ε)) and the cancellation (O(eps/ε)) errors balance near 1e-7.
    const double size = std::max(dx.cwiseAbs().maxCoeff(), dv.cwiseAbs().maxCoeff());
    if (size > 0.0) {
      const double scale = std::max({1.0, x.cwiseAbs().maxCoeff(), v.cwiseAbs().maxCoeff()});
      const double eps = 1e-7 * scale / size;
      xs_ = x + eps * dx;
      vs_ = v + eps * dv;
      fs_.setZero();
      add_wind(xs_, vs_, fs_);
      out += fs_ / eps;
      fs_.setZero();
      add_wind(x, v, fs_);
      out -= fs_ / eps;
    }
  }
  scale_by_inverse_mass(out);
}

}  // namespace ressort
