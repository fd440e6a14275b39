#pragma once
/// \file
/// 8-bit RGB PNG files through libpng.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace ressort::playground {

/// An RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

/// Writes `image`; throws std::runtime_error naming the file on failure.
void write_png(const std::filesystem::path& file, const Image& image);

}  // namespace ressort::playground
