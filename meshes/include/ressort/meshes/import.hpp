#pragma once
/// \file
/// Reading a surface mesh file through assimp (OBJ, PLY, STL, OFF, glTF, FBX, Collada and every
/// other format assimp reads) into one welded triangle Surface.

#include <filesystem>

#include "ressort/meshes/placement.hpp"
#include "ressort/meshes/surface.hpp"

namespace ressort::meshes {

/// How a surface file is read.
struct ImportOptions {
  Placement placement;  ///< up axis, units, scale, rotation, translation
  /// Weld tolerance relative to the bounding-box diagonal D (dimensionless, ≥ 0): two vertices
  /// closer than weld_tolerance · D become one particle, so UV and normal seams do not tear a
  /// cloth. 0 still merges vertices at exactly the same position.
  double weld_tolerance = 1e-6;
  /// Drop degenerate triangles (a zero-length edge after welding, or zero area) and duplicate
  /// triangles instead of refusing the file, and count them in the report.
  bool drop_degenerate = false;
};

/// Reads `file` into one surface: every sub-mesh and group merged (with its node transforms),
/// polygons triangulated (quads remembered), line and point primitives dropped, vertices welded,
/// then placed by options.placement. Throws MeshError naming the file (and the line, for OBJ)
/// if it is missing, empty, unreadable, has no faces (a point cloud), has out-of-range indices,
/// non-finite coordinates, degenerate or duplicate triangles (unless drop_degenerate), or an
/// absurd size (bounding-box diagonal under 1 µm or a coordinate beyond 10⁶ m).
Surface import_surface(const std::filesystem::path& file, const ImportOptions& options = {});

}  // namespace ressort::meshes
