#pragma once
/// \file
/// A recording of inputs, one line of text each, in order, with every double as a hexadecimal
/// float, so a replay makes the same calls with the same bits and ends in the same state bit for
/// bit (engine/README.md §11). The first line names the format (each tool has its own header and
/// input lines: tools/playground/input_log.hpp, tools/game/game_log.hpp); the last line of a
/// finished recording is `end <frames> <hash>`: the frames played and state_hash() of the final
/// world. Lines `frame ...` and `step` are the frames. Needs only the engine (no GL): the jelly
/// game's logic test replays through it.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ressort/world.hpp"

namespace ressort::playground {

/// A recording that cannot be read or has a malformed line (bad input: exit 2); what() names the
/// file or the line.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// FNV-1a (64 bits) over every body's positions and velocities (their bytes) and the step count:
/// equal hashes mean, in practice, bit-identical states.
std::uint64_t state_hash(const World& world);

/// Writes the lines of a recording.
class InputRecorder {
 public:
  /// Writes `header` as the first line; throws std::runtime_error if the file cannot be written.
  InputRecorder(const std::filesystem::path& file, const std::string& header);
  void line(const std::string& text);
  /// Writes the end line and closes the file; throws std::runtime_error on a write error.
  void finish(std::int64_t frames, std::uint64_t hash);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

/// A recording read back.
struct Recording {
  std::vector<std::string> lines;  ///< the input lines, in order (header and end excluded)
  std::int64_t frames = 0;         ///< frame and step lines
  bool finished = false;           ///< it has an end line
  std::uint64_t hash = 0;          ///< the end line's hash
};

/// Reads a recording whose first line must be `header`; throws RecordingError (one line, naming
/// the file and line) if it cannot be read or a line is malformed.
Recording read_recording(const std::filesystem::path& file, const std::string& header);

/// A double as a hexadecimal float (exact).
std::string hex(double value);
/// The next number of a line (hexadecimal or decimal, as strtod reads it); throws
/// std::runtime_error naming the token if it is not one.
double read_double(std::istringstream& in);
/// The next three numbers of a line.
Eigen::Vector3d read_vector(std::istringstream& in);

}  // namespace ressort::playground
