#pragma once
/// \file
/// The outputs of `ressort compare`: frames.csv, summary.csv, tracked.csv, report.md and its
/// PNG plots (gnuplot), and contacts.csv for a scene whose bodies collide.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ressort/compare/comparison.hpp"

namespace ressort::compare {

/// Header of frames.csv: one row per run per frame (the reference's rows have run "reference").
/// rms_error and max_error are relative to the bounding-box diagonal (dimensionless; empty
/// when there is no reference, ReferenceKind::none), t in s, com in m, energy in J.
inline constexpr std::string_view kFramesHeader =
    "run,engine,integrator,frame,t,rms_error,max_error,com_x,com_y,com_z,energy";
/// Header of summary.csv: one row per run; dt and wall_s_per_step in s, errors dimensionless
/// (empty without a reference).
inline constexpr std::string_view kSummaryHeader =
    "run,engine,integrator,dt,steps,wall_s_per_step,final_rms_error,max_rms_error,status";
/// Header of tracked.csv: the tracked particle's position per run per frame, m.
inline constexpr std::string_view kTrackedHeader = "run,frame,t,particle,x,y,z";

/// Header of contacts.csv, written for a scene whose bodies collide: one row per run per frame,
/// the intersecting pairs of the bodies' drawn triangles (intersections.hpp), t in s.
inline constexpr std::string_view kContactsHeader = "run,frame,t,intersecting_pairs";

/// The RMS distance between two runs of a comparison (max and final over their common frames,
/// relative to the bounding-box diagonal): how closely two engines agree on the same network.
struct Agreement {
  std::string a, b;           ///< run ids
  std::string what;           ///< what the pair compares
  double max_distance = 0;    ///< max over frames
  double final_distance = 0;  ///< at the last common frame
  std::size_t frames = 0;     ///< common frames
};

/// The pairs that test the mapping, where both runs are present: ressort's implicit Euler
/// linearized at x + h v and Bullet's deformable implicit (the same equation), the default
/// Baraff–Witkin against it, and semi-implicit Euler against Bullet's deformable explicit.
std::vector<Agreement> agreements(const Comparison& comparison);

/// What write_report() wrote.
struct ReportFiles {
  std::filesystem::path frames, summary, tracked, report;  ///< the CSV files and report.md
  std::filesystem::path contacts;  ///< contacts.csv, or empty (no collision between bodies)
  std::vector<std::filesystem::path> plots;  ///< PNGs made
  std::vector<std::string> warnings;         ///< plots that could not be made, one line each
};

/// Writes the outputs into `dir` (created if needed). Each file is written as "<name>.partial"
/// and renamed when complete. Plots are made by gnuplot with the scripts of `plots_dir`
/// (tools/plots/); if gnuplot is missing or fails, report.md says so instead of showing the
/// plot. Throws std::runtime_error if a file cannot be written.
ReportFiles write_report(const Comparison& comparison, const std::filesystem::path& dir,
                         const std::filesystem::path& plots_dir);

}  // namespace ressort::compare
