#pragma once
/// \file
/// `ressort compare SCENE`: the scene in ressort (each listed integrator) and in Bullet's soft
/// bodies (each listed mode), trajectories compared frame by frame against a reference, written
/// as frames.csv, summary.csv, tracked.csv and report.md with plots.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ressort::cli {

/// The options of `ressort compare`, as typed on the command line.
struct CompareOptions {
  std::string scene;  ///< the scene file
  /// --integrators: ressort's runs, comma-separated integrator names plus
  /// "implicit-euler-predicted" (implicit Euler linearized at x + h v, Bullet's variant)
  std::string integrators = "semi-implicit-euler,implicit-euler,implicit-euler-predicted";
  /// --bullet: Bullet's runs, comma-separated modes, or "none"
  std::string bullet = "deformable-implicit,deformable-explicit,classic";
  std::string dt;                 ///< --dt: step of every run, s (sugar for --set /dt=H)
  std::vector<std::string> sets;  ///< --set POINTER=VALUE scene overrides, in order
  std::string out;                ///< --out: output directory, default out/<scene stem>
  int threads = 1;                ///< --threads: force-pass threads of ressort's runs
  int repeats = 3;                ///< --repeats: timing repeats per run (median reported)
};

/// Adds the `compare` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_compare_command(CLI::App& app, CompareOptions& options);

/// Runs the command. Returns 0 when the outputs are written (runs that blew up are results,
/// listed in the report), 1 if they cannot be written, 2 for bad input (one line on stderr,
/// nothing written).
int compare_command(const CompareOptions& options);

}  // namespace ressort::cli
