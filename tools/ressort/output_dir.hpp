#pragma once
/// \file
/// The output directory of a command: --out, or out/<scene stem> by default.

#include <filesystem>
#include <optional>
#include <string>

namespace ressort::cli {

/// `out` if given, else out/<stem of `scene`>. Returns nothing (and the caller reports bad input,
/// exit 2) when the path exists and is not a directory; writes the one-line reason to `why`.
std::optional<std::filesystem::path> output_directory(const std::string& out,
                                                      const std::filesystem::path& scene,
                                                      std::string& why);

}  // namespace ressort::cli
