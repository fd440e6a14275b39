#pragma once
/// \file
/// The CSV outputs of a run: trajectory.csv (one row per particle per frame) and energy.csv.

#include <cstdint>
#include <filesystem>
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
  /// Creates the two files in the existing directory `dir` and writes their headers.
  explicit FrameWriter(const std::filesystem::path& dir);

  /// Appends one frame: every particle of `state` and its energy.
  void write(const State& state, const Energy& energy);
  /// Renames both files to their final names.
  void commit();

  /// Number of frames written.
  std::int64_t frames() const { return frames_; }
  /// The final paths of the outputs.
  std::vector<std::filesystem::path> paths() const { return {trajectory_.path(), energy_.path()}; }

 private:
  PartialFile trajectory_;
  PartialFile energy_;
  std::int64_t frames_ = 0;
};

}  // namespace ressort::cli
