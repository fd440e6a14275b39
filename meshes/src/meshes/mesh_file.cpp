#include "meshes/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>

#include "meshes/input_limits.hpp"
#include "ressort/meshes/memory_limit.hpp"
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

std::string display_name(const std::filesystem::path& file) {
  // "dir/" has an empty file name: name the directory itself.
  const std::filesystem::path named = file.has_filename() ? file : file.parent_path();
  return named.has_filename() ? named.filename().string() : file.string();
}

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
  if (!ec) {
    check_file_size(name, static_cast<std::size_t>(size));
    // Measured: reading a 247 KB OBJ cloth and building its network takes 20 MB more than an
    // empty run (80 bytes per byte of file); 100 leaves room for the denser formats.
    const std::string memory = memory_problem(100.0 * static_cast<double>(size), "reading it");
    if (!memory.empty()) fail(name, 0, memory, memory_fix);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(name, 0, "cannot be read", "check its permissions");
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace ressort::meshes::detail
