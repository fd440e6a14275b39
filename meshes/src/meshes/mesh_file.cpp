#include "meshes/mesh_file.hpp"

#include <cstdio>
#include <fstream>

#include "ressort/meshes/mesh_error.hpp"

namespace ressort::meshes::detail {

void fail(std::string_view name, std::size_t line, std::string_view problem, std::string_view fix) {
  std::string message(name);
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  message += problem;
  if (!fix.empty()) {
    message += " (";
    message += fix;
    message += ")";
  }
  throw MeshError(message);
}

std::string display_name(const std::filesystem::path& file) { return file.filename().string(); }

void check_readable(const std::filesystem::path& file) {
  const std::string name = display_name(file);
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    fail(name, 0, "no such file", "check the path: " + file.string());
  }
  if (std::filesystem::is_directory(status)) {
    fail(name, 0, "is a directory, not a mesh file", "give the path of a mesh file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    fail(name, 0, "is not a regular file", "give the path of a mesh file");
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size == 0) fail(name, 0, "is empty (0 bytes)", "give a mesh file with faces");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(name, 0, "cannot be read", "check its permissions");
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace ressort::meshes::detail
