// libFuzzer target: the tet-mesh readers and the tet jelly built from them. The input's first
// byte picks the format; for TetGen the rest is split at its first NUL byte into the .node and
// the .ele file. Any input must give a Network or a MeshError, never a crash, a hang or a
// sanitizer report.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fuzz_file.hpp"
#include "ressort/meshes/load_network.hpp"
#include "ressort/meshes/mesh_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t* body = data + 1;
  const std::size_t length = size - 1;
  std::filesystem::path file;
  switch (data[0] % 4) {
    case 0: {
      const std::uint8_t* nul = std::find(body, body + length, std::uint8_t{0});
      file = ressort_fuzz::write_input("tets.node", body, static_cast<std::size_t>(nul - body));
      const std::uint8_t* ele = nul == body + length ? nul : nul + 1;
      ressort_fuzz::write_input("tets.ele", ele, static_cast<std::size_t>(body + length - ele));
      break;
    }
    case 1:
      file = ressort_fuzz::write_input("tets.msh", body, length);
      break;
    case 2:
      file = ressort_fuzz::write_input("tets.vtk", body, length);
      break;
    default:
      file = ressort_fuzz::write_input("tets.mesh", body, length);
      break;
  }
  ressort::meshes::NetworkOptions options;
  options.body = ressort::meshes::BodyKind::jelly;
  options.structural = ressort::meshes::SpringKindOptions{100.0, 0.0, 0.0};
  try {
    ressort::meshes::load_network(file, options);
  } catch (const ressort::meshes::MeshError&) {
  }
  return 0;
}
