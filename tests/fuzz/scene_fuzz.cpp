// libFuzzer target: the scene loader (JSON parsing, --set overrides, every section's checks and
// the network it builds). Any input must give a Scene or a SceneError/MeshError, never a crash,
// a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>

#include "fuzz_file.hpp"
#include "ressort/meshes/mesh_error.hpp"
#include "ressort/scene/scene_error.hpp"
#include "ressort/scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ressort_fuzz::write_input("scene.json", data, size);
  try {
    ressort::scene::load_scene(file);
  } catch (const ressort::scene::SceneError&) {
  } catch (const ressort::meshes::MeshError&) {
  }
  return 0;
}
