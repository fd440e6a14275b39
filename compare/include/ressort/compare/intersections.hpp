#pragma once
/// \file
/// The independent check of collision handling (compare/README.md, "Intersections"): how many
/// pairs of surface triangles intersect, decided by exact predicates (CGAL's
/// Exact_predicates_inexact_constructions_kernel, with its box-intersection broad phase), so the
/// count owes nothing to the engine's own collision code or to Bullet's.

#include <Eigen/Core>
#include <algorithm>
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

/// A run's counts of intersecting pairs over its sampled frames, as the command and the report
/// print them.
struct IntersectionSummary {
  std::int64_t frames_with = 0;  ///< frames with at least one intersecting pair
  std::int64_t frames = 0;       ///< frames counted
  std::int64_t most = 0;         ///< most pairs in one frame
  std::int64_t last = 0;         ///< pairs at the last frame
};

/// The summary of per-frame counts (RunResult::intersections).
inline IntersectionSummary summarize(std::span<const std::int64_t> per_frame) {
  IntersectionSummary s;
  s.frames = static_cast<std::int64_t>(per_frame.size());
  s.frames_with = std::count_if(per_frame.begin(), per_frame.end(), [](auto k) { return k > 0; });
  if (!per_frame.empty()) {
    s.most = *std::max_element(per_frame.begin(), per_frame.end());
    s.last = per_frame.back();
  }
  return s;
}

}  // namespace ressort::compare
