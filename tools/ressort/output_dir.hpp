#pragma once
/// \file
/// The output directory of a command: --out, or out/<scene stem> by default.

#include <filesystem>
#include <optional>
#include <string>

namespace ressort::cli {

/// `out` if given, else out/<stem of `scene`>. Returns nothing (and the caller reports bad input,
/// exit 2) when the path cannot receive an output set (replaceable_output_dir(): it is a file,
/// or a directory holding files ressort did not write); writes the one-line reason to `why`.
std::optional<std::filesystem::path> output_directory(const std::string& out,
                                                      const std::filesystem::path& scene,
                                                      std::string& why);

}  // namespace ressort::cli
