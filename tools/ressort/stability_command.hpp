#pragma once
/// \file
/// `ressort stability SCENE`: the largest stable step of each integrator, measured by bisection,
/// next to the limit predicted from ω_max (compare/README.md §12, engine/README.md §6).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ressort::cli {

/// The options of `ressort stability`.
struct StabilityOptions {
  std::string scene;        ///< the scene file
  std::string integrators;  ///< --integrators LIST (default: all)
  std::string out;          ///< --out DIR (default: out/<scene stem>_stability)
  int threads = 0;          ///< --threads: force-pass threads per body (0: all)
  int periods = 100;        ///< --periods: a trial lasts this many periods of the fastest mode
  std::vector<std::string> sets;  ///< --set POINTER=VALUE overrides, as for `ressort run`
};

/// Adds the `stability` subcommand to `app`.
CLI::App* add_stability_command(CLI::App& app, StabilityOptions& options);

/// Runs the study and returns an exit code (0, 1 for unwritable outputs, 2 for bad input).
int stability_command(const StabilityOptions& options);

}  // namespace ressort::cli
