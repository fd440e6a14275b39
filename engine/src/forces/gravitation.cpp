#include "forces/gravitation.hpp"

#include <cmath>

namespace ressort::forces {

namespace {
double softened_distance_squared(const Gravitation& g, const Eigen::Vector3d& d) {
  return d.squaredNorm() + g.softening * g.softening;
}
}  // namespace

void add_gravitation_forces(const Gravitation& g, const Eigen::VectorXd& mass,
                            const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& F) {
  const Eigen::Index n = x.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector3d d = x.col(j) - x.col(i);
      const double s2 = softened_distance_squared(g, d);
      if (s2 == 0.0) continue;
      const Eigen::Vector3d fi = (g.constant * mass[i] * mass[j] / (s2 * std::sqrt(s2))) * d;
      F.col(i) += fi;
      F.col(j) -= fi;
    }
  }
}

Eigen::Matrix3d gravitation_block(const Gravitation& g, double mi, double mj,
                                  const Eigen::Vector3d& d) {
  const double s2 = softened_distance_squared(g, d);
  if (s2 == 0.0) return Eigen::Matrix3d::Zero();
  const double s3 = s2 * std::sqrt(s2);
  return g.constant * mi * mj / s3 * (Eigen::Matrix3d::Identity() - (3.0 / s2) * d * d.transpose());
}

void add_gravitation_jacobian_product(const Gravitation& g, const Eigen::VectorXd& mass,
                                      const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& dx,
                                      Eigen::Matrix3Xd& out) {
  const Eigen::Index n = x.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector3d d = x.col(j) - x.col(i);
      const double s2 = softened_distance_squared(g, d);
      if (s2 == 0.0) continue;
      const Eigen::Vector3d delta = dx.col(j) - dx.col(i);
      const double s3 = s2 * std::sqrt(s2);
      const Eigen::Vector3d di =
          g.constant * mass[i] * mass[j] / s3 * (delta - (3.0 * d.dot(delta) / s2) * d);
      out.col(i) += di;
      out.col(j) -= di;
    }
  }
}

double gravitation_energy(const Gravitation& g, const Eigen::VectorXd& mass,
                          const Eigen::Matrix3Xd& x) {
  double e = 0.0;
  const Eigen::Index n = x.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double s2 = softened_distance_squared(g, x.col(j) - x.col(i));
      if (s2 > 0.0) e -= g.constant * mass[i] * mass[j] / std::sqrt(s2);
    }
  }
  return e;
}

}  // namespace ressort::forces
