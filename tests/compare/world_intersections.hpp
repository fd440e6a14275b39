#pragma once
// The exact count of intersecting triangle pairs (compare/intersections.hpp) over the surfaces
// of a world's bodies, as they are drawn (World::surface_positions, not interpolated).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ressort/compare/intersections.hpp"
#include "ressort/world.hpp"

namespace ressort::test {

inline std::int64_t intersections(const World& world, const std::vector<BodyId>& ids) {
  std::vector<compare::SurfaceMesh> meshes;
  for (BodyId id : ids) {
    std::vector<float> x(3 * static_cast<std::size_t>(world.surface_vertex_count(id)));
    world.surface_positions(id, x, /*interpolate=*/false);
    compare::SurfaceMesh m;
    m.vertices =
        Eigen::Map<Eigen::Matrix3Xf>(x.data(), 3, world.surface_vertex_count(id)).cast<double>();
    m.triangles = world.triangles(id);
    meshes.push_back(std::move(m));
  }
  return compare::intersecting_triangle_pairs(meshes);
}

}  // namespace ressort::test
