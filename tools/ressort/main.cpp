// The `ressort` command: subcommands over the engine and the scene files.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>

#include "compare_command.hpp"
#include "info_command.hpp"
#include "run_command.hpp"
#include "stability_command.hpp"
#include "sweep_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Ressort: particle/spring networks, stepped by the integrators of the course",
               "ressort"};
  app.require_subcommand(1);
  ressort::cli::RunOptions run_options;
  CLI::App* run = ressort::cli::add_run_command(app, run_options);
  ressort::cli::InfoOptions info_options;
  CLI::App* info = ressort::cli::add_info_command(app, info_options);
  ressort::cli::StabilityOptions stability_options;
  CLI::App* stability = ressort::cli::add_stability_command(app, stability_options);
  ressort::cli::CompareOptions compare_options;
  CLI::App* compare = ressort::cli::add_compare_command(app, compare_options);
  ressort::cli::SweepCommandOptions sweep_options;
  CLI::App* sweep = ressort::cli::add_sweep_command(app, sweep_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0: let CLI11 print them.
    if (e.get_exit_code() == 0) return app.exit(e);
    // Usage errors are bad input: one line, like scene errors.
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::cerr << "ressort: error: " << message << " (see ressort --help)\n";
    return ressort::cli::exit_bad_input;
  }
  if (run->parsed()) return ressort::cli::run_command(run_options);
  if (info->parsed()) return ressort::cli::info_command(info_options);
  if (stability->parsed()) return ressort::cli::stability_command(stability_options);
  if (compare->parsed()) return ressort::cli::compare_command(compare_options);
  if (sweep->parsed()) return ressort::cli::sweep_command(sweep_options);
  return ressort::cli::exit_bad_input;  // unreachable: require_subcommand(1)
}
