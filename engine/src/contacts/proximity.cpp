#include "contacts/proximity.hpp"

#include <cmath>

namespace ressort::contacts {

namespace {
// Distance to a round solid of radius r around its closest core point; at the core itself the
// normal is undefined and +y is used (any unit vector is a valid push-out direction).
Proximity round(const Eigen::Vector3d& x, const Eigen::Vector3d& core, double r) {
  const Eigen::Vector3d d = x - core;
  const double len = d.norm();
  if (len == 0.0) return {-r, Eigen::Vector3d::UnitY()};
  return {len - r, d / len};
}
}  // namespace

Proximity proximity(const Plane& s, const Eigen::Vector3d& x) {
  return {s.normal.dot(x) - s.offset, s.normal};
}

Proximity proximity(const Sphere& s, const Eigen::Vector3d& x) {
  return round(x, s.center, s.radius);
}

Proximity proximity(const Capsule& s, const Eigen::Vector3d& x) {
  const Eigen::Vector3d ab = s.b - s.a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return round(x, s.a + t * ab, s.radius);
}

// Box in its local frame: q = |p| − h per axis. Outside, the distance is the norm of the positive
// part of q; inside, it is the largest (least negative) q, along that face's axis.
Proximity proximity(const Box& s, const Eigen::Vector3d& x) {
  const Eigen::Vector3d p = s.rotation.transpose() * (x - s.center);
  const Eigen::Vector3d q = p.cwiseAbs() - s.half_extents;
  const Eigen::Vector3d sign = p.unaryExpr([](double v) { return v < 0.0 ? -1.0 : 1.0; });
  const Eigen::Vector3d outside = q.cwiseMax(0.0);
  if (outside.squaredNorm() > 0.0) {
    const double d = outside.norm();
    return {d, s.rotation * (sign.cwiseProduct(outside) / d)};
  }
  Eigen::Index axis = 0;
  const double d = q.maxCoeff(&axis);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = sign[axis];
  return {d, s.rotation * n};
}

}  // namespace ressort::contacts
