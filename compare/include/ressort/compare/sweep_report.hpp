#pragma once
/// \file
/// The outputs of `ressort sweep`: work_precision.csv, orders.csv, run_info.json and the
/// work-precision plot (PNG and SVG, gnuplot); and the merge of shards' outputs.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ressort/compare/convergence.hpp"
#include "ressort/compare/sweep.hpp"

namespace ressort::compare {

/// Header of work_precision.csv: dt and wall_s in s, errors relative RMS (÷ D), energy_drift
/// (E − E_ref) / E_scale. Empty fields: not counted (force_evals of Bullet) or not measured
/// (errors of a failed run).
inline constexpr std::string_view kWorkPrecisionHeader =
    "scene,integrator,dt,steps,force_evals,wall_s,err_final,err_max,energy_drift,status";
/// Header of orders.csv: one row per scheme; dt_min and dt_max (s) bound the halvings averaged.
inline constexpr std::string_view kOrdersHeader =
    "scene,integrator,theory,order_err_final,order_err_max,halvings,dt_min,dt_max,note";

/// How the outputs came to be, for run_info.json.
struct SweepProvenance {
  std::string command;            ///< the command line
  std::filesystem::path scene;    ///< the scene file
  std::vector<std::string> runs;  ///< the schemes swept, in order
  double reference_tolerance = 0.0;
  double elapsed_s = 0.0;  ///< wall time of the whole sweep, s
  /// run_info.json of each merged shard, verbatim, in shard order (merge only)
  std::vector<std::string> merged;
  std::vector<std::filesystem::path> merged_dirs;  ///< their directories (merge only)
};

/// What write_sweep() wrote.
struct SweepFiles {
  std::filesystem::path csv, orders, run_info;    ///< the data files
  std::vector<std::filesystem::path> plots;       ///< PNG and SVG made
  std::vector<std::string> warnings;              ///< plots not made, one line each
  std::vector<ConvergenceOrder> measured_orders;  ///< what orders.csv holds
  std::vector<std::string> unplotted;             ///< one line per scheme with points left out
};

/// The rows of work_precision.csv, header included.
std::string work_precision_csv(const std::vector<SweepPoint>& points);

/// Reads a work_precision.csv. Throws std::invalid_argument naming the file and line when it is
/// missing, has another header or a malformed row.
std::vector<SweepPoint> read_work_precision_csv(const std::filesystem::path& file);

/// Writes the outputs into `dir` (created if needed), each file as "<name>.partial" renamed once
/// complete. A shard (sweep.shards > 1) writes work_precision.csv and run_info.json only: orders
/// and plots need every point and are made by the merge. Plots use the gnuplot scripts of
/// `plots_dir`; when gnuplot is missing or fails, a warning says so. Throws std::runtime_error
/// when a file cannot be written.
SweepFiles write_sweep(const Sweep& sweep, const SweepProvenance& provenance,
                       const std::filesystem::path& dir, const std::filesystem::path& plots_dir);

/// The shards' sweeps joined: reads work_precision.csv and run_info.json of each directory,
/// checks they are the slices 1..N of one sweep, each complete and with the same scene, and
/// returns the points in the order of an unsharded run (shard I holds jobs I − 1, I − 1 + N, …).
/// Throws std::invalid_argument naming the directory and what is wrong.
Sweep merge_sweeps(const std::vector<std::filesystem::path>& dirs, SweepProvenance& provenance);

}  // namespace ressort::compare
