#pragma once
/// \file
/// Reading a JSON file into a document, with errors that name the file and the line and column.

#include <filesystem>
#include <string>
#include <string_view>

#include "json_node.hpp"

namespace ressort::scene::detail {

/// Line and column (both from 1) of the byte at 0-based `offset` in `text`.
struct TextPosition {
  std::size_t line = 1;    ///< line number, from 1
  std::size_t column = 1;  ///< column number in bytes, from 1
};

/// Converts a 0-based byte offset into a line and column; an offset past the end points just
/// after the last character.
TextPosition text_position(std::string_view text, std::size_t offset);

/// Deepest nesting of arrays and objects a scene may have: the format needs 6 levels; deeper
/// documents are refused before parsing (50,000 levels overflowed the stack in the code that
/// renders a value into a message).
constexpr std::size_t max_json_depth = 64;
/// Largest scene file (bytes): 256 MiB, about 5 million listed particles.
constexpr std::size_t max_scene_file_bytes = std::size_t{256} << 20;

/// Throws SceneError "<name>:<line>:<column>: nesting deeper than 64 levels ..." if `text`
/// nests arrays and objects deeper than max_json_depth (brackets inside strings do not count).
void check_json_depth(std::string_view text, std::string_view name);

/// Reads and parses `file`; `name` is how messages call it. Throws SceneError if the file is
/// missing, is a directory, cannot be read or is not valid JSON (then with line and column).
Json read_json_file(const std::filesystem::path& file, std::string_view name);

}  // namespace ressort::scene::detail
