#pragma once
/// \file
/// One body of a scene as the file describes it (format: meshes/scene/README.md, "Bodies"):
/// `particles`, `pins` and `springs`, or a `mesh` section; its own force terms; its `collision`
/// settings. The same reader serves a scene of one body (the keys at the top level) and each
/// element of a `bodies` list, so both forms accept exactly the same body.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "json_node.hpp"
#include "ressort/body_def.hpp"
#include "ressort/definition.hpp"
#include "ressort/meshes/network.hpp"

namespace ressort::scene::detail {

/// Throws the engine validator's finding as a SceneError, "<file>: <prefix><path>: <problem>,
/// got <value> (<fix>)": `prefix` is the JSON pointer of the object the definition was read
/// from ("" for the scene itself, "/bodies/1" for a body of the list), so the engine's
/// "/springs/3/stiffness" reads "/bodies/1/springs/3/stiffness".
[[noreturn]] void refuse(std::string_view file, const std::string& prefix,
                         const DefinitionIssue& issue);

/// Where a body is described.
enum class BodyForm {
  scene,    ///< the scene itself: a scene of one body ("forces" also holds the world's gravity)
  element,  ///< an element of "bodies" (gravity is the world's, at the top level)
};

/// A body read and checked.
struct BodyRead {
  /// Particles, springs, pins, loads, drag, gravitation and collision settings (local indices),
  /// accepted by check_body, rest lengths left out filled in with the initial distance, and a
  /// mesh body's embedding; a mesh body's triangles are mesh->triangles, not copied here.
  BodyDef def;
  /// Its "mesh" section's network, or null; its rest positions, masses and springs are moved
  /// into `def` (empty there).
  std::shared_ptr<const meshes::Network> mesh;
  std::vector<std::filesystem::path> mesh_files;  ///< the files its "mesh" section read
};

/// Reads the body described by `node` (its keys are checked by the caller). For
/// BodyForm::scene `gravity` receives "forces.gravity"; for BodyForm::element a "gravity" in
/// its "forces" is refused (it belongs to the world). Every value rule is the engine's
/// (check_body, and World::add_body's self-collision thickness), its paths prefixed with
/// node.pointer(). `file` is the scene file (mesh paths are relative to its folder).
BodyRead read_body(const JsonNode& node, BodyForm form, const std::filesystem::path& file,
                   std::string_view file_name, std::optional<Eigen::Vector3d>& gravity);

}  // namespace ressort::scene::detail
