#include "meshes/mesh_file.hpp"
#include "meshes/polygon_mesh.hpp"

namespace ressort::meshes::detail {

bool is_polygon_file(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  return ext == ".ply" || ext == ".off";
}

PolygonMesh read_polygon_file(const std::filesystem::path& file) {
  return lower_extension(file) == ".ply" ? read_ply(file) : read_off(file);
}

}  // namespace ressort::meshes::detail
