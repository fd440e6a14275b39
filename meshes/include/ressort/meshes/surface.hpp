#pragma once
/// \file
/// A triangle surface as the importer delivers it: welded positions, triangles, the quads they
/// came from, named groups, and a report of what was merged and dropped.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace ressort::meshes {

/// One named group of the file (an OBJ `g`/`o` name, a node or mesh name in other formats).
struct Group {
  std::string name;           ///< the name as written in the file
  std::vector<int> vertices;  ///< the surface vertices its faces use, ascending
};

/// What the importer merged and dropped on the way from the file to the surface.
struct ImportReport {
  int meshes = 0;              ///< sub-meshes merged into the body (one per mesh instance)
  int input_vertices = 0;      ///< vertices as assimp delivers them (OBJ: one per face corner)
  int welded = 0;              ///< vertices merged into another within the weld tolerance
  int unreferenced = 0;        ///< input vertices no kept triangle uses (dropped)
  int dropped_points = 0;      ///< point primitives dropped
  int dropped_lines = 0;       ///< line primitives dropped
  int dropped_degenerate = 0;  ///< triangles with a zero-length edge or zero area dropped
  int dropped_duplicate = 0;   ///< triangles on the same three vertices as an earlier one dropped
  double weld_distance = 0.0;  ///< the absolute weld tolerance used, m
};

/// A welded triangle surface, in scene coordinates.
/// Vertices of an OBJ file are numbered in the order of its `v` lines (from 0; welded and unused
/// vertices close up the numbering); those of other formats in the order the faces first use
/// them (meshes in node order, faces in order, corners in order).
struct Surface {
  Eigen::Matrix3Xd positions;                 ///< vertex positions, m, 3×V
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, counter-clockwise as in the file
  /// Quads of the file, as four vertex indices in order around the quad (diagonals 0–2 and 1–3).
  /// Each quad is also present as two triangles in `triangles`.
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 2>> quad_triangles;  ///< the two triangles of each quad
  std::vector<Group> groups;                       ///< named groups, in file order
  ImportReport report;                             ///< what the import merged and dropped
};

/// Σ triangle areas, m².
double surface_area(const Eigen::Matrix3Xd& positions,
                    const std::vector<std::array<int, 3>>& triangles);

/// Signed volume enclosed by a closed, consistently oriented surface, m³ (divergence theorem:
/// Σ x_a · (x_b × x_c) / 6); positive when the triangles wind counter-clockwise seen from outside.
double enclosed_volume(const Eigen::Matrix3Xd& positions,
                       const std::vector<std::array<int, 3>>& triangles);

}  // namespace ressort::meshes
