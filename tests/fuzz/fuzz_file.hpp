#pragma once
// The fuzz targets hand their input to the loaders as a file, since every loader reads a path:
// a scratch file per process, rewritten for each input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace ressort_fuzz {

/// `bytes` written to `<temp dir>/ressort_fuzz_<pid>/<name>`; returns the path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* bytes,
                                         std::size_t size) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ressort_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bytes), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace ressort_fuzz
