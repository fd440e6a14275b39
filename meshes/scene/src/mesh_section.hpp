#pragma once
/// \file
/// The "mesh" section of a scene: a mesh file made into the scene's network by ressort::meshes
/// (format: meshes/scene/README.md, "mesh").

#include <filesystem>
#include <memory>
#include <string_view>

#include "json_node.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::scene::detail {

/// The network a "mesh" section becomes and the body's initial state (the mesh's rest shape,
/// moved out of the network, and "velocity" on every particle).
struct MeshBody {
  /// Never null; not yet shared, so read_body can move its masses and springs into the body
  /// definition. Its `rest` is empty: moved into `initial`.
  std::shared_ptr<meshes::Network> network;
  State initial;                             ///< x m, v m/s, 3×N
  std::vector<std::filesystem::path> files;  ///< the files read (meshes::mesh_input_files)
};

/// Builds a body's particles, masses, pins and springs from its "mesh" section `mesh`: the file
/// (relative to the folder of `scene_file`) becomes a cloth or a jelly, whose surface the
/// network keeps for export and contact. `body` is the object holding the section (the scene, or
/// an element of "bodies", named `holder` in messages: "a scene", "a body"), which then has no
/// "particles", "pins" or "springs" of its own. Throws SceneError naming the JSON pointer, with
/// the mesh library's message for a mesh file or option it cannot use.
MeshBody read_mesh(const JsonNode& body, const JsonNode& mesh,
                   const std::filesystem::path& scene_file, std::string_view holder);

}  // namespace ressort::scene::detail
