#pragma once
/// \file
/// The CSV outputs of a run: trajectory.csv (one row per particle per frame), energy.csv, and
/// bodies.csv (where each body's particles are in them, and how each body ended).

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "partial_file.hpp"
#include "ressort/energy.hpp"
#include "ressort/state.hpp"

namespace ressort::cli {

/// Writes DIR/trajectory.csv (`frame,t,particle,x,y,z,vx,vy,vz`; m, m/s) and DIR/energy.csv
/// (`t,kinetic,potential,total`; s, J), numbers with 17 significant digits so they read back
/// bit-exact. Both appear under their final names only on commit().
class FrameWriter {
 public:
  /// Creates the two files in the existing directory `dir` and writes their headers. `shown`:
  /// the directory named in messages and paths() (the output directory, when `dir` is its
  /// staging directory); default `dir`.
  explicit FrameWriter(const std::filesystem::path& dir, const std::filesystem::path& shown = {});
  /// Continues the files of a run stopped after `frames` frames, whose checkpoint recorded their
  /// lengths (`ressort resume`): what was written after those bytes is cut.
  FrameWriter(const std::filesystem::path& dir, const std::filesystem::path& shown,
              std::int64_t frames, std::uint64_t trajectory_bytes, std::uint64_t energy_bytes);

  /// Appends one frame: every particle of `state` and its energy.
  void write(const State& state, const Energy& energy);
  /// Puts what is written on disk (for a checkpoint) and returns the two files' lengths in
  /// bytes: trajectory.csv, energy.csv.
  std::pair<std::uint64_t, std::uint64_t> sync() { return {trajectory_.sync(), energy_.sync()}; }
  /// Renames both files to their final names.
  void commit();

  /// Number of frames written.
  std::int64_t frames() const { return frames_; }
  /// The paths of the outputs, in the shown directory.
  std::vector<std::filesystem::path> paths() const {
    return {shown_ / "trajectory.csv", shown_ / "energy.csv"};
  }

 private:
  std::filesystem::path shown_;
  PartialFile trajectory_;
  PartialFile energy_;
  std::int64_t frames_ = 0;
};

/// One body of a scene at the end of a run.
struct BodySummary {
  std::string name;        ///< its "name" (the scene's name for a scene of one body)
  int first_particle = 0;  ///< its particle 0 in trajectory.csv's numbering
  int particles = 0;       ///< its particles: first_particle … first_particle + particles − 1
  int springs = 0;         ///< its springs
  int triangles = 0;       ///< its surface triangles (0 without a surface)
  double mass = 0.0;       ///< kg
  double kinetic = 0.0;    ///< kinetic energy Σ ½ m |v|² at the last frame, J
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of mass at the last frame, m
};

/// Writes DIR/bodies.csv, one row per body in scene order
/// (`body,name,first_particle,particles,springs,triangles,mass,kinetic,x,y,z`; kg, J, m; the
/// name quoted), through a .partial file, and returns its path in `shown` (default `dir`).
std::filesystem::path write_bodies_csv(const std::filesystem::path& dir,
                                       const std::vector<BodySummary>& bodies,
                                       const std::filesystem::path& shown = {});

}  // namespace ressort::cli
