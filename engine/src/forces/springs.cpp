#include "forces/springs.hpp"

namespace ressort::forces {

Eigen::Matrix3d spring_stiffness_block(const SpringFrame& f, const Spring& s) {
  if (f.degenerate) {
    return s.rest_length == 0.0 ? Eigen::Matrix3d(s.stiffness * Eigen::Matrix3d::Identity())
                                : Eigen::Matrix3d::Zero();
  }
  const Eigen::Matrix3d uu = f.u * f.u.transpose();
  const double geometric = std::max(0.0, 1.0 - s.rest_length / f.length);
  return s.stiffness * (uu + geometric * (Eigen::Matrix3d::Identity() - uu));
}

Eigen::Vector3d spring_jacobian_product(const Spring& s, const Eigen::Matrix3Xd& x,
                                        const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& dx,
                                        const Eigen::Matrix3Xd& dv) {
  const SpringFrame f = spring_frame(x.col(s.i), x.col(s.j), s.rest_length);
  const Eigen::Vector3d w = v.col(s.j) - v.col(s.i);
  // Translation invariance: ∂F_i/∂x_i = −∂F_i/∂x_j, so only differences enter.
  Eigen::Vector3d di = spring_dfdx_times(f, s, w, dx.col(s.j) - dx.col(s.i), /*exact=*/true);
  if (!f.degenerate) di += s.damping * f.u.dot(dv.col(s.j) - dv.col(s.i)) * f.u;
  return di;
}

double springs_energy(std::span<const Spring> springs, const Eigen::Matrix3Xd& x) {
  double e = 0.0;
  for (const Spring& s : springs) e += spring_energy(s, x.col(s.i), x.col(s.j));
  return e;
}

}  // namespace ressort::forces
