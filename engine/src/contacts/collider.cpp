#include <cmath>

#include "ressort/collider.hpp"

namespace ressort {

Plane incline(double angle) {
  return Plane{Eigen::Vector3d(std::sin(angle), std::cos(angle), 0.0), 0.0};
}

}  // namespace ressort
