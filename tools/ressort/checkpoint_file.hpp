#pragma once
/// \file
/// The checkpoint file of `ressort run --checkpoint-every`: the world's Checkpoint plus the run's
/// own progress, in a binary file written atomically (README.md, "Checkpoints and resume").

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "ressort/checkpoint.hpp"

namespace ressort::cli {

/// The checkpoint's name in the run's staging directory (output_set.hpp).
inline constexpr const char* checkpoint_name = ".ressort-checkpoint";

/// Where the run loop was when the checkpoint was taken.
struct RunProgress {
  std::int64_t steps = 0;        ///< steps taken
  double last_frame = 0.0;       ///< the largest k whose frame time k / frame_rate was reached
  std::int64_t frames = 0;       ///< frames written
  double initial_energy = 0.0;   ///< total energy at t = 0, J (for the summary)
  double wall_seconds = 0.0;     ///< stepping time so far, s (for the summary)
  std::int64_t checkpoints = 0;  ///< checkpoints taken, this one included
  std::uint64_t trajectory_bytes = 0;  ///< bytes of trajectory.csv written up to here
  std::uint64_t energy_bytes = 0;      ///< bytes of energy.csv written up to here
};

/// Everything `ressort resume` needs to continue a run as if it had never stopped.
struct RunCheckpoint {
  std::string scene;             ///< the scene file, absolute path
  std::uint64_t scene_hash = 0;  ///< inputs_hash() of the scene and its meshes when it started
  std::vector<std::string> overrides;  ///< run_overrides() of the run (--set and the sugar)
  int threads = 0;                     ///< --threads as given (0: all)
  bool until_equilibrium = false;      ///< --until-equilibrium
  double tolerance = 0.0;              ///< --tolerance, dimensionless
  double checkpoint_every = 0.0;       ///< --checkpoint-every, s of simulated time
  /// --export-frames relative to the output directory (inside it), "" without
  std::string export_frames;
  std::string export_format;  ///< --export-format
  std::string run_id;         ///< the output set's run id
  RunProgress progress;
  Checkpoint world;
};

/// A checkpoint file that cannot be used; what() says why, to follow "<file>: ".
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `checkpoint` to `path` atomically: into "<path>.tmp", fsync, rename over `path`, fsync
/// of the directory. A kill at any moment leaves the previous checkpoint or this one. Throws
/// std::runtime_error naming the file and the cause.
void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint);

/// Reads a checkpoint; throws CheckpointError when the file is not one, is truncated or
/// corrupted, or is of another format version.
RunCheckpoint read_checkpoint(const std::filesystem::path& path);

/// FNV-1a (64 bits) of the files' bytes, each hashed in turn (Scene::inputs: the scene file and
/// the mesh files it names); throws std::runtime_error naming a file that cannot be read.
std::uint64_t inputs_hash(const std::vector<std::filesystem::path>& files);

}  // namespace ressort::cli
