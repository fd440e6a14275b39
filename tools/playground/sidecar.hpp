#pragma once
/// \file
/// The headless run's sidecar: what the screenshot shows in numbers, so a test can check the
/// picture against the simulation (tests/playground/).
///
/// Text, one item a line:
///   viewport W H
///   background R G B                     (0–255, the clear colour)
///   view_projection m00 m01 … m33        (row-major; clip = M · [x, y, z, 1])
///   vertices N                           (surface vertices drawn, all bodies)
///   x y z                                (N lines, m, as drawn: interpolated, float)

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace ressort::playground {

/// Writes the sidecar; throws std::runtime_error naming the file on failure.
void write_sidecar(const std::filesystem::path& file, int width, int height,
                   const Eigen::Matrix4f& view_projection,
                   const std::vector<std::vector<float>>& positions);

}  // namespace ressort::playground
