#pragma once
/// \file
/// The three tet-mesh readers behind read_tet_mesh(); each checks node indices as it reads.

#include <filesystem>

#include "ressort/meshes/tet_mesh.hpp"

namespace ressort::meshes::detail {

/// TetGen: `<stem>.node` (points) and `<stem>.ele` (tets); either path may be given.
TetMesh read_tetgen(const std::filesystem::path& file);
/// Gmsh MSH ASCII 2.2 or 4.1; unknown sections are skipped.
TetMesh read_gmsh(const std::filesystem::path& file);
/// Legacy VTK ASCII UNSTRUCTURED_GRID (classic CELLS layout or the 5.x OFFSETS/CONNECTIVITY).
TetMesh read_vtk(const std::filesystem::path& file);
/// Medit / INRIA ".mesh" ASCII: Vertices and Tetrahedra (1-based); other sections skipped.
TetMesh read_medit(const std::filesystem::path& file);

}  // namespace ressort::meshes::detail
