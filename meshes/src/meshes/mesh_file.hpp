#pragma once
/// \file
/// Shared by the readers: one-line error messages and the checks every mesh file gets first.

#include <filesystem>
#include <string>
#include <string_view>

namespace ressort::meshes::detail {

/// Throws MeshError "<name>[:<line>]: <problem>[ (<fix>)]"; line 0 means no line.
[[noreturn]] void fail(std::string_view name, std::size_t line, std::string_view problem,
                       std::string_view fix = {});

/// How messages call `file`: its file name, as a user sees it in a listing.
std::string display_name(const std::filesystem::path& file);

/// Throws MeshError if `file` is missing, is not a regular file, is empty or cannot be opened.
void check_readable(const std::filesystem::path& file);

/// The extension of `file` in lower case, with its dot (".obj").
std::string lower_extension(const std::filesystem::path& file);

/// A double rendered with up to 6 significant digits, for messages.
std::string number(double value);

}  // namespace ressort::meshes::detail
