#include <cmath>

#include "ressort/collider.hpp"

#include "proximity.hpp"

namespace ressort {

Plane incline(double angle) {
  return Plane{Eigen::Vector3d(std::sin(angle), std::cos(angle), 0.0), 0.0};
}

SurfaceDistance surface_distance(const Collider& c, const Eigen::Vector3d& x) {
  const contacts::Proximity p =
      std::visit([&](const auto& shape) { return contacts::proximity(shape, x); }, c.shape);
  return {p.distance, p.normal};
}

}  // namespace ressort
