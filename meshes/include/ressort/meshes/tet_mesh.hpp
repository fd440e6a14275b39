#pragma once
/// \file
/// Tetrahedral meshes read directly (assimp reads none of these formats): TetGen `.node`/`.ele`,
/// Gmsh `.msh` ASCII 2.2 and 4.1, legacy VTK ASCII unstructured grids.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <vector>

namespace ressort::meshes {

/// Nodes and four-node tetrahedra (higher-order tets keep their four corners).
struct TetMesh {
  Eigen::Matrix3Xd nodes;                ///< node positions in file units, 3×N, file order
  std::vector<std::array<int, 4>> tets;  ///< 0-based node indices
  int dropped_elements = 0;              ///< elements of other types (points, lines, triangles...)
};

/// True if `file` has a tet-mesh extension: .node, .ele, .msh, .vtk or .mesh (Medit).
bool is_tet_mesh_file(const std::filesystem::path& file);

/// The files reading `file` as a mesh opens: the TetGen pair (.node and .ele of the same stem)
/// for either of them, else `file` itself.
std::vector<std::filesystem::path> mesh_input_files(const std::filesystem::path& file);

/// Reads a tet mesh, choosing the reader by extension (.node or .ele: the TetGen pair with the
/// same stem; .msh: Gmsh; .vtk: legacy VTK). Unknown `$Sections` of Gmsh files are skipped.
/// Throws MeshError naming the file and line for a missing or truncated file, a bad number, an
/// out-of-range node index, a binary or unsupported version, or a file with no tetrahedra.
TetMesh read_tet_mesh(const std::filesystem::path& file);

}  // namespace ressort::meshes
