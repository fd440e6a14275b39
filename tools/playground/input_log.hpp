#pragma once
/// \file
/// Input recording and replay: every call that changes the world (grab, drag, release, panel
/// values, reset, a frame of dt, a single step) as one line of text, in order, with every double
/// as a hexadecimal float, so a replay makes the same calls with the same bits and ends in the
/// same state bit for bit (engine/README.md §11). The last line of a finished recording is
/// `end <frames> <hash>`: the frames played and state_hash() of the final world.
///
/// Lines (numbers as hexadecimal floats, flags 0 or 1):
/// - `ressort-playground-input 1`: the header;
/// - `grab ox oy oz dx dy dz k c`: World::grab of the ray (m; any length) with the spring's
///   stiffness (N/m) and damping (N·s/m);
/// - `move x y z`: World::move_grab to the target (m); `release`: World::release;
/// - `params integrator dt substeps k× c× drag g_on gx gy gz wind_on wx wy wz ρ reset_on_blow_up`:
///   the panel's values (Params);
/// - `reset`: the world rebuilt from the scene;
/// - `frame dt`: World::step(dt), one frame; `step`: World::step(), one internal step;
/// - `end frames hash`: the last line of a finished recording.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ressort/world.hpp"

namespace ressort::playground {

class Simulation;

/// A recording that cannot be read or has a malformed line (bad input: exit 2); what() names the
/// file or the line.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// FNV-1a (64 bits) over every body's positions and velocities (their bytes) and the step count:
/// equal hashes mean, in practice, bit-identical states.
std::uint64_t state_hash(const World& world);

/// Writes the lines; Simulation calls it for every input it applies.
class InputRecorder {
 public:
  /// Throws std::runtime_error if the file cannot be written.
  explicit InputRecorder(const std::filesystem::path& file);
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

/// Reads a recording; throws RecordingError (one line, naming the file and line) if it
/// cannot be read or a line is malformed.
Recording read_recording(const std::filesystem::path& file);

/// Applies lines from `next` up to and including the next frame or step line (one drawn frame).
/// Returns the index after it. Throws RecordingError for a malformed line.
std::size_t replay_frame(Simulation& sim, const Recording& recording, std::size_t next);

/// A double as a hexadecimal float (exact).
std::string hex(double value);

struct Params;
/// The `params` line of `params`, and the Params of a params line after its first word.
std::string params_line(const Params& params);
Params params_from_line(std::istringstream& in);

}  // namespace ressort::playground
