// libFuzzer target: the mesh import path for every surface format the loader accepts, through
// welding and the cloth or lattice-jelly network. The input's first byte picks the format (its
// file extension) and the body; the rest is the file. Any input must give a Network or a
// MeshError, never a crash, a hang or a sanitizer report.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_file.hpp"
#include "ressort/meshes/load_network.hpp"
#include "ressort/meshes/mesh_error.hpp"

namespace {

/// The formats of meshes/README.md "Import": the project's own readers (PLY, OFF) and the
/// assimp ones a user is most likely to give.
constexpr std::array<const char*, 8> extensions = {".obj",  ".ply", ".off", ".stl",
                                                   ".gltf", ".glb", ".dae", ".fbx"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t selector = data[0];
  const auto file = ressort_fuzz::write_input(
      std::string("mesh") + extensions[selector % extensions.size()], data + 1, size - 1);
  ressort::meshes::NetworkOptions options;
  options.body =
      (selector & 0x80) ? ressort::meshes::BodyKind::jelly : ressort::meshes::BodyKind::cloth;
  options.lattice_resolution = 4;  // small lattices: many executions per second
  options.import.drop_degenerate = (selector & 0x40) != 0;
  // Every spring kind, so the cloth and lattice builders run in full.
  options.structural = ressort::meshes::SpringKindOptions{100.0, 0.0, 0.0};
  options.shear = options.structural;
  options.bending = options.structural;
  try {
    ressort::meshes::load_network(file, options);
  } catch (const ressort::meshes::MeshError&) {
  }
  return 0;
}
