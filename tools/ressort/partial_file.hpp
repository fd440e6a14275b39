#pragma once
/// \file
/// An output file that only appears under its final name once it is complete, and whose write
/// errors are reported at once with their cause.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ressort::cli {

/// Writes to "<path>.partial" and renames it to <path> in commit(). A run that is interrupted, or
/// fails to write, leaves at most the .partial file: never a half-written file under the final
/// name (README.md, "Conventions" 6: nothing half-written). The commands write these inside the
/// staging directory of an OutputSet (output_set.hpp), so even the .partial files never sit
/// beside the final outputs.
///
/// Data goes through a 64 KiB buffer to write(2): a full disk (ENOSPC), a file size limit
/// (EFBIG) or an I/O error throws at the write that meets it, at most 64 KiB after the failure,
/// with the file and strerror (e.g. "cannot write out/x/trajectory.csv: No space left on
/// device"), not when the run ends.
class PartialFile {
 public:
  /// Creates (or truncates) "<path>.partial". Throws std::runtime_error with the cause if it
  /// cannot be opened. `shown` is the name used in messages (default: `path`), so that a file
  /// written in a staging directory is named as the user will find it.
  explicit PartialFile(std::filesystem::path path, std::filesystem::path shown = {});
  /// Continues an existing "<path>.partial" (`ressort resume`) from its first `bytes` bytes,
  /// cutting what a killed run wrote after them. Throws std::runtime_error if it is missing or
  /// shorter.
  struct Continue {
    std::uint64_t bytes = 0;  ///< the length to keep
  };
  PartialFile(std::filesystem::path path, std::filesystem::path shown, Continue from);
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  PartialFile(PartialFile&& other) noexcept;
  PartialFile& operator=(PartialFile&&) = delete;

  /// Appends `text`. Throws std::runtime_error with the file and the cause when writing fails.
  void write(std::string_view text);
  /// Writes what is buffered, closes the file and renames it to its final path. Throws
  /// std::runtime_error naming the file and the cause if a write, the close or the rename fails.
  void commit();
  /// Writes what is buffered and waits until it is on disk (fsync, for a checkpoint that will
  /// record its length). Returns the file's length in bytes. Throws as write().
  std::uint64_t sync();
  /// The final path.
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();
  void write_through(std::string_view text);  // to the file now, bypassing the buffer
  [[noreturn]] void fail(const char* what, int error);

  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::filesystem::path shown_;
  int fd_ = -1;
  std::string buffer_;
  std::uint64_t written_ = 0;  // bytes handed to write(2)
};

}  // namespace ressort::cli
