#pragma once
/// \file
/// Triangles for drawing a collider at its t = 0 pose: a plane as a square around the scene, a
/// sphere, an oriented box, a capsule.

#include <Eigen/Geometry>
#include <vector>

#include "ressort/collider.hpp"

namespace ressort::playground {

/// Unindexed triangles: 3 floats of position (m) and 3 of unit normal per vertex.
struct TriangleMesh {
  std::vector<float> positions;
  std::vector<float> normals;

  void add(const Eigen::Vector3d& p, const Eigen::Vector3d& n);
  int vertex_count() const { return static_cast<int>(positions.size() / 3); }
};

/// The collider's surface. A plane, being infinite, is drawn as a square of side
/// max(4 m, 4 × the diagonal of `scene_bounds`) centred under the scene.
TriangleMesh collider_mesh(const Collider& collider, const Eigen::AlignedBox3d& scene_bounds);

}  // namespace ressort::playground
