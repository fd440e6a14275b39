#pragma once
/// \file
/// Writing the simulated surface, one file per output frame, through assimp's exporter.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ressort::meshes {

/// File format of exported frames.
enum class ExportFormat {
  obj,  ///< Wavefront OBJ without material file (Blender, MeshLab, ParaView)
  ply,  ///< Stanford PLY, binary
  glb,  ///< glTF 2.0 binary (one self-contained file per frame)
};

/// The format called "obj", "ply" or "glb" (also "gltf"); nothing otherwise.
std::optional<ExportFormat> export_format_from_name(std::string_view name);

/// The file extension of a format, with its dot: ".obj", ".ply", ".glb".
std::string_view export_extension(ExportFormat format);

/// Writes `<dir>/<stem>_<frame:06>.<ext>` files for one surface whose triangles do not change.
/// Each file is written as `<name>.partial` and renamed once complete, so an interrupted run
/// never leaves a half-written frame under its final name.
class FrameExporter {
 public:
  /// An exporter into the existing directory `dir`, for `triangles` over surface vertices,
  /// whose next frame is `first_frame`. Frames from `first_frame` on that `dir` already holds
  /// (written by a run killed after the checkpoint that a resumed run continues) are removed.
  FrameExporter(std::filesystem::path dir, std::string stem, ExportFormat format,
                std::vector<std::array<int, 3>> triangles, int first_frame = 0);

  /// Writes the next frame with surface vertex positions `positions` (m, 3×S) and returns its
  /// path. Throws std::runtime_error if assimp cannot write it.
  std::filesystem::path write(const Eigen::Matrix3Xd& positions);

  /// The file of frame `frame`: `<dir>/<stem>_<frame:06>.<ext>`.
  std::filesystem::path path(int frame) const;

  /// Number of frames written.
  int frames() const { return frames_; }

 private:
  std::filesystem::path dir_;
  std::string stem_;
  ExportFormat format_;
  std::vector<std::array<int, 3>> triangles_;
  int frames_ = 0;
};

}  // namespace ressort::meshes
