#include "output_dir.hpp"

#include "output_set.hpp"

namespace ressort::cli {

std::optional<std::filesystem::path> output_directory(const std::string& out,
                                                      const std::filesystem::path& scene,
                                                      std::string& why) {
  const std::filesystem::path dir =
      out.empty() ? std::filesystem::path("out") / scene.stem() : std::filesystem::path(out);
  if (const std::string reason = replaceable_output_dir(dir); !reason.empty()) {
    why = "--out " + dir.string() + ": " + reason;
    return std::nullopt;
  }
  return dir;
}

}  // namespace ressort::cli
