#pragma once
/// \file
/// Edge topology of a triangle surface: boundary, non-manifold and badly oriented edges,
/// connected components, closedness.

#include <array>
#include <vector>

namespace ressort::meshes {

/// The edge counts of a triangle surface.
struct Topology {
  int vertices = 0;            ///< vertices used by at least one triangle
  int edges = 0;               ///< unique undirected edges
  int boundary_edges = 0;      ///< edges used by exactly one triangle
  int non_manifold_edges = 0;  ///< edges used by three or more triangles
  /// Interior edges whose two triangles traverse them in the same direction (the triangles
  /// disagree on which side is outside).
  int misoriented_edges = 0;
  int components = 0;  ///< connected components of the used vertices through edges
  /// No boundary and no non-manifold edge: a surface that encloses a volume.
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
};

/// The topology of `triangles` over `vertex_count` vertices (indices in [0, vertex_count)).
Topology analyze_topology(const std::vector<std::array<int, 3>>& triangles, int vertex_count);

}  // namespace ressort::meshes
