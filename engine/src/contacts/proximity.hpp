#pragma once
// Signed distance from a point to each collider shape, with the outward unit normal of the
// nearest surface point. Negative distance: the point is inside the solid.

#include <Eigen/Core>

#include "ressort/collider.hpp"

namespace ressort::contacts {

/// Signed distance (m) and outward unit normal at the closest surface point.
struct Proximity {
  double distance;
  Eigen::Vector3d normal;
};

Proximity proximity(const Plane& s, const Eigen::Vector3d& x);
Proximity proximity(const Sphere& s, const Eigen::Vector3d& x);
Proximity proximity(const Box& s, const Eigen::Vector3d& x);
Proximity proximity(const Capsule& s, const Eigen::Vector3d& x);

/// Proximity to `c` at time t, s (a moving collider is translated by velocity · t).
inline Proximity proximity(const Collider& c, const Eigen::Vector3d& x, double t) {
  const Eigen::Vector3d local = x - c.velocity * t;
  return std::visit([&](const auto& shape) { return proximity(shape, local); }, c.shape);
}

}  // namespace ressort::contacts
