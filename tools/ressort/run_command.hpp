#pragma once
/// \file
/// `ressort run SCENE`: load a scene, step it, write trajectory.csv and energy.csv.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ressort::cli {

/// Exit codes of the command.
enum ExitCode : int {
  exit_ok = 0,  ///< the run finished
  /// the outputs could not be written (permissions, disk full: one line naming the file and the
  /// cause); the previous outputs are left as they were
  exit_io_error = 1,
  exit_bad_input = 2,  ///< bad command line or scene; nothing was written
  exit_blow_up = 3,    ///< the guard stopped the run; the frames before it were kept
  /// SIGINT (128 + 2) or SIGTERM (128 + 15) stopped the command: `run` and `stability` wrote
  /// complete outputs up to the last frame (integrator) and said so; `compare` and `sweep`,
  /// stopped during their runs, wrote nothing (interrupt.hpp)
  exit_sigint = 130,
  exit_sigterm = 143,
};

/// The options of `ressort run`, as typed on the command line.
struct RunOptions {
  std::string scene;               ///< the scene file
  std::string integrator;          ///< --integrator: sugar for --set /integrator=NAME
  std::string dt;                  ///< --dt: sugar for --set /dt=H (s)
  std::string duration;            ///< --duration: sugar for --set /duration=T (s)
  std::string frame_rate;          ///< --frame-rate: sugar for --set /frame_rate=F (1/s)
  std::vector<std::string> sets;   ///< --set POINTER=VALUE, in order
  std::string out;                 ///< --out: output directory, default out/<scene stem>
  int threads = 0;                 ///< --threads: force-pass threads per body (0: all)
  bool list_integrators = false;   ///< --list-integrators: print the names and exit
  bool until_equilibrium = false;  ///< --until-equilibrium: stop once the network is at rest
  double tolerance = 1e-3;         ///< --tolerance: equilibrium tolerance (dimensionless, > 0)
  std::string export_frames;       ///< --export-frames: directory for the mesh surface per frame
  /// --export-format: obj, ply or glb (glTF binary)
  std::string export_format = "obj";
  /// --checkpoint-every: simulated time between checkpoints, s (0: none)
  double checkpoint_every = 0.0;
};

/// The options of `ressort resume DIR`.
struct ResumeOptions {
  std::string dir;  ///< the output directory of the stopped run
};

/// Adds the `run` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_run_command(CLI::App& app, RunOptions& options);

/// Runs the command and returns its ExitCode; messages go to stdout and stderr.
int run_command(const RunOptions& options);

/// Adds the `resume` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_resume_command(CLI::App& app, ResumeOptions& options);

/// Continues the run whose checkpoint is in DIR's staging directory to its end, with the
/// outputs an uninterrupted run would have written; returns its ExitCode.
int resume_command(const ResumeOptions& options);

/// The overrides a run applies: every --set in order, then the named options (so a named
/// option wins over a --set of the same key).
std::vector<std::string> run_overrides(const RunOptions& options);

}  // namespace ressort::cli
