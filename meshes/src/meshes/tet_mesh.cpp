#include "ressort/meshes/tet_mesh.hpp"

#include <algorithm>
#include <cctype>

#include "meshes/mesh_file.hpp"
#include "meshes/tet_readers.hpp"

namespace ressort::meshes {

bool is_tet_mesh_file(const std::filesystem::path& file) {
  const std::string ext = detail::lower_extension(file);
  return ext == ".node" || ext == ".ele" || ext == ".msh" || ext == ".vtk" || ext == ".mesh";
}

std::vector<std::filesystem::path> mesh_input_files(const std::filesystem::path& file) {
  const std::string ext = detail::lower_extension(file);
  if (ext != ".node" && ext != ".ele") return {file};
  std::filesystem::path node = file, ele = file;
  return {node.replace_extension(".node"), ele.replace_extension(".ele")};
}

TetMesh read_tet_mesh(const std::filesystem::path& file) {
  const std::string ext = detail::lower_extension(file);
  TetMesh mesh;
  if (ext == ".node" || ext == ".ele") {
    mesh = detail::read_tetgen(file);
  } else if (ext == ".msh") {
    mesh = detail::read_gmsh(file);
  } else if (ext == ".vtk") {
    mesh = detail::read_vtk(file);
  } else if (ext == ".mesh") {
    mesh = detail::read_medit(file);
  } else {
    detail::fail(
        detail::display_name(file), 0, "is not a tet-mesh file",
        "tet meshes are .node/.ele (TetGen), .msh (Gmsh), .vtk (legacy VTK) or .mesh (Medit)");
  }
  if (mesh.tets.empty()) {
    detail::fail(
        detail::display_name(file), 0,
        "has no tetrahedra (" + std::to_string(mesh.dropped_elements) + " elements of other types)",
        "a jelly needs a volume mesh of 4- or 10-node tetrahedra");
  }
  return mesh;
}

}  // namespace ressort::meshes
