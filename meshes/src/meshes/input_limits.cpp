#include "meshes/input_limits.hpp"

#include "meshes/mesh_file.hpp"

namespace ressort::meshes::detail {

std::string excerpt(std::string_view token) {
  if (token.size() <= max_quoted_chars) return std::string(token);
  // Stop short of a UTF-8 continuation byte, so the excerpt stays valid text.
  std::size_t cut = max_quoted_chars - 8;
  while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;
  return std::string(token.substr(0, cut)) + "... (" + std::to_string(token.size()) +
         " characters)";
}

void check_file_size(std::string_view name, std::size_t bytes) {
  if (bytes > max_mesh_file_bytes) {
    fail(name, 0,
         "is " + std::to_string(bytes >> 20) + " MiB, larger than the 1024 MiB a mesh file may be",
         "simplify the mesh or split it into bodies");
  }
}

}  // namespace ressort::meshes::detail
