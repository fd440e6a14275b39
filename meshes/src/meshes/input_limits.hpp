#pragma once
/// \file
/// Limits on what an input file may ask of the process, so that no file makes it crash, hang or
/// run out of memory (issue 17). Each is far beyond any real mesh or scene and comes with its
/// own message naming the file, the line and the fix.

#include <cstddef>
#include <string>
#include <string_view>

namespace ressort::meshes::detail {

/// Largest mesh file read (bytes): 1 GiB, about 20 million triangles of text.
constexpr std::size_t max_mesh_file_bytes = std::size_t{1} << 30;
/// Longest OBJ line handed to assimp (bytes): assimp 5.2 takes minutes on a line of a million
/// spaces or digits; the longest line of the reference meshes is 1874 bytes.
constexpr std::size_t max_line_bytes = 65536;
/// Longest number (characters): a double needs at most 17 significant digits and an exponent;
/// longer numbers are typing or generator errors (assimp reads a million digits as 0.1).
constexpr std::size_t max_number_chars = 64;
/// Most corners of one polygon: assimp's ear clipping is quadratic in them (500,000 corners
/// hang it); a measured 4096-corner polygon takes 0.1 s.
constexpr std::size_t max_face_corners = 4096;
/// How much of a bad token a message quotes (characters).
constexpr std::size_t max_quoted_chars = 40;

/// `token` as a message quotes it: whole if short, else its start and its length.
std::string excerpt(std::string_view token);

/// Throws MeshError if `bytes` (the size of `file`, named `name`) exceeds max_mesh_file_bytes.
void check_file_size(std::string_view name, std::size_t bytes);

}  // namespace ressort::meshes::detail
