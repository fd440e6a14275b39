#include "ressort/meshes/surface.hpp"

#include <Eigen/Geometry>

namespace ressort::meshes {

double surface_area(const Eigen::Matrix3Xd& positions,
                    const std::vector<std::array<int, 3>>& triangles) {
  double area = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = positions.col(t[0]);
    area += 0.5 * (positions.col(t[1]) - a).cross(positions.col(t[2]) - a).norm();
  }
  return area;
}

double enclosed_volume(const Eigen::Matrix3Xd& positions,
                       const std::vector<std::array<int, 3>>& triangles) {
  // Divergence theorem: the signed volumes of the tets (origin, a, b, c) sum to the volume.
  // Centring on the first vertex keeps the terms small for a body far from the origin.
  if (positions.cols() == 0) return 0.0;
  const Eigen::Vector3d o = positions.col(0);
  double six_volume = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = positions.col(t[0]) - o;
    const Eigen::Vector3d b = positions.col(t[1]) - o;
    const Eigen::Vector3d c = positions.col(t[2]) - o;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace ressort::meshes
