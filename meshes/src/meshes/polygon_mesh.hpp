#pragma once
/// \file
/// The project's own readers of the polygon formats that assimp 5.2 mishandles (PLY, OFF): it
/// crashes or hangs on truncated files and on counts larger than the data (issue 17), so these
/// formats never reach it. Every count and index is checked against the bytes actually present.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace ressort::meshes::detail {

/// Polygons over a list of vertices, as a file stores them (file units, double precision).
struct PolygonMesh {
  std::vector<Eigen::Vector3d> positions;  ///< one per vertex, file units
  std::vector<unsigned> arity;             ///< corners of each face (1 and 2: point and line)
  std::vector<unsigned> corners;           ///< the faces' vertex indices, flat, in range
};

/// True for the extensions read by read_polygon_file (.ply, .off, any case).
bool is_polygon_file(const std::filesystem::path& file);

/// Reads a PLY (ASCII, binary little or big endian) or OFF (ASCII) file. Throws MeshError
/// "<file>[:<line>]: <problem> (<fix>)" for anything it cannot use.
PolygonMesh read_polygon_file(const std::filesystem::path& file);

/// PLY: the `vertex` element's x, y, z and the `face` element's vertex_indices (or
/// vertex_index) list; other elements and properties are skipped.
PolygonMesh read_ply(const std::filesystem::path& file);
/// OFF (Princeton shape benchmark): "OFF", counts, vertices, faces "n i1 ... in"; the optional
/// C/N/ST prefixes' extra per-vertex values and per-face colours are skipped.
PolygonMesh read_off(const std::filesystem::path& file);

}  // namespace ressort::meshes::detail
