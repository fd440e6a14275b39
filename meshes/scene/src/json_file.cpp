#include "json_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "ressort/meshes/memory_limit.hpp"

namespace ressort::scene::detail {

TextPosition text_position(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, std::min(offset, text.size()));
  const std::size_t last_newline = before.rfind('\n');
  TextPosition position;
  position.line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  position.column = offset - (last_newline == std::string_view::npos ? 0 : last_newline + 1) + 1;
  return position;
}

namespace {

/// The text of nlohmann's parse error after its "[json.exception...] parse error at line L,
/// column C: " prefix, which we replace by our own "<file>:<line>:<column>:".
std::string parse_error_detail(const std::string& what) {
  const std::size_t column = what.find(", column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

/// nlohmann's message without its "[json.exception.<kind>.<id>] " prefix.
std::string without_exception_id(const std::string& what) {
  const std::size_t end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace

void check_json_depth(std::string_view text, std::string_view name) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_json_depth) {
        const TextPosition at = text_position(text, i);
        fail(std::string(name) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column),
             "",
             "arrays and objects nested deeper than " + std::to_string(max_json_depth) + " levels",
             nullptr, "a scene nests at most a few levels; check the generator");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

Json read_json_file(const std::filesystem::path& file, std::string_view name) {
  const Json path = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  // A directory on the way that we may not search is not a missing file.
  if (error && error != std::errc::no_such_file_or_directory) {
    fail(name, "", "cannot open: " + error.message(), &path, "check the file's permissions");
  }
  if (!std::filesystem::exists(status)) {
    fail(name, "", "no such file", &path,
         "check the path; the shipped scenes are in compare/scenes/");
  }
  if (std::filesystem::is_directory(status)) {
    fail(name, "", "is a directory, not a scene file", &path, "give the path of a .json file");
  }

  // C stdio rather than iostreams: ferror() and errno tell a failed read apart from the end.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"),
                                                           &std::fclose);
  if (!in) {
    fail(name, "", std::string("cannot open: ") + std::strerror(errno), &path,
         "check the file's permissions");
  }
  std::error_code size_error;
  const auto size = std::filesystem::file_size(file, size_error);
  if (!size_error && size > max_scene_file_bytes) {
    fail(name, "",
         "is " + std::to_string(size >> 20) + " MiB, larger than the " +
             std::to_string(max_scene_file_bytes >> 20) + " MiB a scene file may be",
         nullptr, "give large networks as a mesh file (the \"mesh\" section)");
  }
  // A parsed JSON number takes 16 bytes and a list's slots more: 40 bytes per byte of text bounds
  // the document and the scene built from it.
  if (!size_error) {
    const std::string memory =
        meshes::memory_problem(40.0 * static_cast<double>(size), "reading it");
    if (!memory.empty()) fail(name, "", memory, nullptr, meshes::memory_fix);
  }
  std::string text;
  char chunk[65536];
  std::size_t count = 0;
  while ((count = std::fread(chunk, 1, sizeof chunk, in.get())) > 0) text.append(chunk, count);
  if (std::ferror(in.get())) {
    fail(name, "", std::string("cannot read: ") + std::strerror(errno), &path,
         "check the file and the disk");
  }

  check_json_depth(text, name);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's byte is 1-based: the offending character is at offset byte - 1.
    const TextPosition at = text_position(text, e.byte == 0 ? 0 : e.byte - 1);
    fail(std::string(name) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column), "",
         "malformed JSON: " + parse_error_detail(e.what()), nullptr,
         "keys in double quotes, commas between items, no trailing comma, no comments");
  } catch (const Json::exception& e) {
    // A number too large for a double (e.g. 1e999) is reported without a position.
    fail(name, "", "malformed JSON: " + without_exception_id(e.what()), nullptr,
         "numbers must be finite, with magnitude below 1.8e308");
  }
}

}  // namespace ressort::scene::detail
