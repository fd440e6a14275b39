// The `ressort` command: subcommands over the engine and the scene files.
#include <malloc.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>

#include "compare_command.hpp"
#include "info_command.hpp"
#include "interrupt.hpp"
#include "run_command.hpp"
#include "stability_command.hpp"
#include "sweep_command.hpp"

namespace {

/// An allocation that fails anywhere (a vector, a JSON document, a mesh) ends the run with this
/// line and exit code 1, instead of a std::bad_alloc that a command's own handler might call
/// "cannot read it" or that escapes as "terminate called". Written with write(2): nothing may be
/// allocated now. Inputs that would need more than the memory limit are refused before, with
/// the amount (meshes/README.md, "Bad files").
[[noreturn]] void out_of_memory() {
  constexpr char message[] =
      "ressort: error: out of memory (the input needs more memory than this machine can give: "
      "use a smaller mesh, lattice or scene)\n";
  [[maybe_unused]] const auto written = ::write(2, message, sizeof message - 1);
  std::_Exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  std::set_new_handler(out_of_memory);
  // glibc raises its mmap threshold to the size of each large block freed (up to 32 MiB): from
  // then on a large body's arrays come from the heap, whose freed pages stay resident between
  // live blocks. A fixed 128 KiB threshold keeps every large array in its own mapping, returned
  // when freed: the peak of a 256² cloth's run 68 MB instead of 77 (engine/README.md §16).
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  CLI::App app{"Ressort: particle/spring networks, stepped by the integrators of the course",
               "ressort"};
  app.require_subcommand(1);
  ressort::cli::RunOptions run_options;
  CLI::App* run = ressort::cli::add_run_command(app, run_options);
  ressort::cli::ResumeOptions resume_options;
  CLI::App* resume = ressort::cli::add_resume_command(app, resume_options);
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
  // The commands that write outputs stop on SIGINT and SIGTERM after the current frame, with
  // complete outputs (README.md, "Outputs that survive a kill"); `info` keeps the default
  // action: it writes nothing and has nothing to finish.
  if (!info->parsed()) ressort::cli::install_interrupt_handlers();
  // A signal that came once the work was done, while the outputs were being written: they are
  // complete; the exit code still says the run was asked to stop.
  const auto checked = [](int code) {
    const int signal = ressort::cli::interrupt_signal();
    if (code != ressort::cli::exit_ok || signal == 0) return code;
    std::cerr << "ressort: " << ressort::cli::signal_name(signal)
              << " received while the outputs were written: they are complete\n";
    return ressort::cli::interrupted_exit_code(signal);
  };
  try {
    if (run->parsed()) return checked(ressort::cli::run_command(run_options));
    if (resume->parsed()) return checked(ressort::cli::resume_command(resume_options));
    if (info->parsed()) return ressort::cli::info_command(info_options);
    if (stability->parsed()) return checked(ressort::cli::stability_command(stability_options));
    if (compare->parsed()) return checked(ressort::cli::compare_command(compare_options));
    if (sweep->parsed()) return checked(ressort::cli::sweep_command(sweep_options));
  } catch (const std::bad_alloc&) {
    out_of_memory();  // Eigen's allocations throw without calling the new handler
  } catch (const std::exception& e) {
    // Nothing may end as "terminate called": one line, exit 1 (a failure, not bad input).
    std::cerr << "ressort: error: " << e.what() << "\n";
    return 1;
  }
  return ressort::cli::exit_bad_input;  // unreachable: require_subcommand(1)
}
