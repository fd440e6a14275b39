#include "output_dir.hpp"

namespace ressort::cli {

std::optional<std::filesystem::path> output_directory(const std::string& out,
                                                      const std::filesystem::path& scene,
                                                      std::string& why) {
  const std::filesystem::path dir =
      out.empty() ? std::filesystem::path("out") / scene.stem() : std::filesystem::path(out);
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    why = "--out " + dir.string() + ": exists and is not a directory";
    return std::nullopt;
  }
  return dir;
}

}  // namespace ressort::cli
