#include "ressort/meshes/load_network.hpp"

#include <utility>

#include "meshes/mesh_file.hpp"
#include "ressort/meshes/cloth.hpp"
#include "ressort/meshes/import.hpp"
#include "ressort/meshes/jelly.hpp"
#include "ressort/meshes/tet_mesh.hpp"

namespace ressort::meshes {

Network load_network(const std::filesystem::path& file, const NetworkOptions& options) {
  const std::string name = detail::display_name(file);
  if (is_tet_mesh_file(file)) {
    if (options.body == BodyKind::cloth) {
      detail::fail(name, 0, "is a tetrahedral mesh, which makes a jelly, not a cloth",
                   "choose jelly, or give a surface mesh for a cloth");
    }
    return build_tet_jelly(read_tet_mesh(file), options, name);
  }
  Surface surface = import_surface(file, options.import);
  if (options.body == BodyKind::cloth) return build_cloth(std::move(surface), options, name);
  return build_lattice_jelly(surface, options, name);
}

}  // namespace ressort::meshes
