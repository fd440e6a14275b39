#pragma once
/// \file
/// The independent check of collision handling (compare/README.md, "Intersections"): how many
/// pairs of surface triangles intersect, decided by exact predicates (CGAL's
/// Exact_predicates_inexact_constructions_kernel, with its box-intersection broad phase), so the
/// count owes nothing to the engine's own collision code or to Bullet's.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace ressort::compare {

/// One body's surface: vertex positions (m, 3×V) and triangles over them.
struct SurfaceMesh {
  Eigen::Matrix3Xd vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Pairs of triangles that intersect (touching counts): every pair from two different meshes,
/// and pairs within one mesh that share no vertex (neighbours always touch where they meet).
std::int64_t intersecting_triangle_pairs(std::span<const SurfaceMesh> meshes);

}  // namespace ressort::compare
