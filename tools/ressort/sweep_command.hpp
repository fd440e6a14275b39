#pragma once
/// \file
/// `ressort sweep SCENE`: the work-precision study (compare/README.md §11) — every scheme at
/// h = dt-max, dt-max / 2, …, timed and scored against the reference, written as
/// work_precision.csv, orders.csv, run_info.json and work_precision.png/.svg; `--shard I/N` runs
/// one slice of it and `--merge DIR...` joins the slices; `--submit slurm --shards N` submits it
/// as a job array of N shards and a merge job (slurm_submit.hpp).

#include <string>
#include <vector>

#include "slurm_submit.hpp"

namespace CLI {
class App;
}

namespace ressort::cli {

/// The options of `ressort sweep`, as typed on the command line.
struct SweepCommandOptions {
  std::string scene;                ///< the scene file (not with --merge)
  std::string integrators = "all";  ///< --integrators: comma-separated names, or all
  bool bullet = false;              ///< --bullet: add Bullet's runs
  /// --bullet-modes: Bullet's runs with --bullet, comma-separated modes
  std::string bullet_modes = "deformable-implicit,deformable-explicit";
  std::string dt_max;                  ///< --dt-max: largest step, s (default: the scene's dt)
  int halvings = 5;                    ///< --halvings: steps dt-max / 2^k, k = 0..N
  int repeats = 5;                     ///< --repeats: timing repeats after the warm-up
  int threads = 0;                     ///< --threads: parallel runs (0: one per hardware thread)
  std::string shard;                   ///< --shard I/N: run the I-th of N slices
  double reference_tolerance = 1e-10;  ///< --reference-tolerance (RMS / D)
  /// --contact-reference: extrapolated or rk4 (the reference of a scene with contacts)
  std::string contact_reference = "extrapolated";
  std::vector<std::string> sets;   ///< --set POINTER=VALUE scene overrides
  std::vector<std::string> merge;  ///< --merge DIR...: shard directories to join
  std::string out;                 ///< --out: output directory, default out/<stem>_sweep
  SubmitOptions submit;            ///< --submit, --shards, --slurm-option
};

/// Adds the `sweep` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions& options);

/// Runs the command: 0 when the outputs are written (unstable runs are results), 1 if they
/// cannot be written, 2 for bad input (one line on stderr, nothing written).
int sweep_command(const SweepCommandOptions& options);

}  // namespace ressort::cli
