#include "stability_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>

#include "integrator_list.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "output_set.hpp"
#include "partial_file.hpp"
#include "plots_dir.hpp"
#include "ressort/compare/gnuplot.hpp"
#include "ressort/compare/stability_study.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "run_command.hpp"
#include "threads_option.hpp"

namespace ressort::cli {

namespace {

std::string number(const std::optional<double>& v) { return v ? fmt::format("{:.9g}", *v) : ""; }

// stability.png and stability.svg, drawn by tools/plots/stability.gp into `out` (the set's
// staging directory, so a plot of an earlier study never sits beside this CSV); returns the
// plots made, under their final names. The CSV is the result of the study: a plot that cannot
// be made is one warning line on stderr, not a failure.
std::vector<std::filesystem::path> write_plots(const OutputSet& set, const std::string& scene,
                                               double omega,
                                               const std::vector<compare::StabilityRow>& rows) {
  namespace fs = std::filesystem;
  const fs::path& out = set.staging();
  std::vector<fs::path> made;
  std::error_code ec;
  if (!compare::have_gnuplot()) {
    std::cerr << "ressort: warning: plots skipped: gnuplot not found (tools/setup installs "
                 "gnuplot-nox)\n";
    return made;
  }

  // The y range in whole decades around every number (and the leapfrog limit, so that a study
  // with no number still has one), plus an empty decade at the bottom for the labels.
  double lo = 2.0 / omega, hi = lo;
  for (const compare::StabilityRow& row : rows) {
    for (const auto& v : {row.predicted, row.measured}) {
      if (!v || !(*v > 0.0)) continue;
      lo = std::min(lo, *v);
      hi = std::max(hi, *v);
    }
  }
  const int ylo = static_cast<int>(std::floor(std::log10(lo))) - 1;
  const int yhi = static_cast<int>(std::floor(std::log10(hi))) + 1;

  // gnuplot reads a tab-separated copy, not stability.csv, whose quoted notes may hold commas.
  const fs::path data = out / ".stability_plot.dat";
  std::string warning;
  const auto field = [](const std::optional<double>& v) { return v ? number(v) : "NaN"; };
  try {
    PartialFile file(data, set.final_path(data));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      file.write(fmt::format("{}\t{}\t{}\t{}\t{}\n", k, integrator_name(rows[k].integrator),
                             field(rows[k].predicted), field(rows[k].measured),
                             compare::stability_label(rows[k].finding)));
    }
    file.commit();
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    warning = fmt::format("plots skipped: cannot write {}: {}", data.string(), e.what());
    fs::remove(data.string() + ".partial", ec);
  }

  // One run per format; gnuplot writes a hidden file that is renamed only once it is complete.
  const std::string title =
      fmt::format("{}: largest stable step, omega_max = {:.6g} rad/s", scene, omega);
  for (const char* format : {"png", "svg"}) {
    if (!warning.empty()) break;
    const fs::path plot = out / fmt::format("stability.{}", format);
    const fs::path partial = out / fmt::format(".stability.{}.partial", format);
    warning = compare::run_gnuplot(
        out, plots_dir() / "stability.gp",
        {{"datafile", fs::absolute(data).string()},
         {"outfile", fs::absolute(partial).string()},
         {"fmt", format},
         {"plottitle", title}},
        {{"count", static_cast<int>(rows.size())}, {"ylo", ylo}, {"yhi", yhi}});
    if (warning.empty() && !fs::exists(partial)) warning = "gnuplot made no " + plot.string();
    if (warning.empty()) fs::rename(partial, plot, ec);
    if (warning.empty() && ec) warning = "cannot rename to " + plot.string() + ": " + ec.message();
    fs::remove(partial, ec);
    if (warning.empty()) made.push_back(set.final_path(plot));
  }
  fs::remove(data, ec);
  if (!warning.empty()) std::cerr << "ressort: warning: " << set.final_text(warning) << '\n';
  return made;
}

}  // namespace

CLI::App* add_stability_command(CLI::App& app, StabilityOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "stability", "Measure each integrator's largest stable step against the prediction");
  cmd->add_option("SCENE", options.scene, "Scene file (JSON)")->required()->type_name("");
  cmd->add_option("--integrators", options.integrators, "Comma-separated names, or all")
      ->type_name("LIST");
  cmd->add_option("--periods", options.periods,
                  "Trial length in periods of the fastest mode (default 100)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  cmd->add_option("--set", options.sets, "Override a scene value, as for ressort run")
      ->type_name("POINTER=VALUE")
      ->allow_extra_args(false);
  add_threads_option(*cmd, options.threads, "every hardware thread");
  cmd->add_option("--out", options.out, "Output directory (default: out/<scene stem>_stability)")
      ->type_name("DIR");
  return cmd;
}

int stability_command(const StabilityOptions& options) {
  std::optional<scene::Scene> scene;
  std::vector<Integrator> integrators;
  try {
    scene = scene::load_scene(options.scene, options.sets);
    scene->settings.threads = engine_threads(options.threads);
    integrators = parse_integrator_list(options.integrators);
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    std::cerr << "ressort: error: " << e.what() << '\n';
    return exit_bad_input;
  }
  // ω_max and the reference motion; the schemes are measured one by one below.
  std::optional<compare::StabilityStudy> study;
  try {
    study.emplace(*scene, options.periods);
  } catch (const std::invalid_argument& e) {
    std::cerr << "ressort: error: " << scene->source.filename().string() << ": " << e.what()
              << '\n';
    return exit_bad_input;
  }
  const OmegaMax& omega = study->omega();
  std::string why;
  const std::optional<std::filesystem::path> out_dir = output_directory(
      options.out.empty() ? "out/" + scene->source.stem().string() + "_stability" : options.out,
      scene->source, why);
  if (!out_dir) {
    std::cerr << "ressort: error: " << why << '\n';
    return exit_bad_input;
  }
  const std::filesystem::path& out = *out_dir;
  std::vector<compare::StabilityRow> rows;
  fmt::print(
      "scene {}: omega_max = {:.6g} rad/s (power iteration, {} iterations), bound {:.6g} rad/s\n",
      scene->name, omega.power_iteration, omega.iterations, omega.bound);
  // dt_predicted includes the damping (engine/README.md §6.1), dt_undamped is from ω_max alone;
  // ratio = dt_measured / dt_predicted.
  fmt::print("{:<20} {:>14} {:>14} {:>14} {:>8}  {}\n", "integrator", "dt_undamped", "dt_predicted",
             "dt_measured", "ratio", "note");
  std::fflush(stdout);
  for (const Integrator integrator : integrators) {
    compare::StabilityRow row = study->measure(integrator);
    const std::string ratio =
        row.predicted && row.measured ? fmt::format("{:.4f}", *row.measured / *row.predicted) : "";
    fmt::print("{:<20} {:>14} {:>14} {:>14} {:>8}  {}\n", integrator_name(integrator),
               number(row.undamped), number(row.predicted), number(row.measured), ratio, row.note);
    rows.push_back(std::move(row));
    std::fflush(stdout);  // a row as soon as it is measured, also into a file or a pipe
    // The signal handlers only set a flag (interrupt.hpp): read between integrators.
    if (interrupt_signal() != 0) break;
  }
  // A signal after the last integrator stopped nothing: main() reports it.
  const int interrupted = rows.size() < integrators.size() ? interrupt_signal() : 0;
  const std::string interruption =
      interrupted == 0 ? ""
                       : fmt::format("by {} after {} of {} integrators", signal_name(interrupted),
                                     rows.size(), integrators.size());

  // stability.csv and the plots appear together, replacing the previous set (output_set.hpp).
  std::vector<std::filesystem::path> plots;
  try {
    OutputSet set(out, "stability");
    PartialFile csv(set.staging() / "stability.csv", out / "stability.csv");
    csv.write(
        "scene,integrator,omega_max,dt_undamped,dt_predicted,dt_measured,dt_unstable,ratio,"
        "note\n");
    for (const compare::StabilityRow& row : rows) {
      const std::string ratio = row.predicted && row.measured
                                    ? fmt::format("{:.9g}", *row.measured / *row.predicted)
                                    : "";
      csv.write(fmt::format("{},{},{:.9g},{},{},{},{},{},\"{}\"\n", scene->name,
                            integrator_name(row.integrator), omega.power_iteration,
                            number(row.undamped), number(row.predicted), number(row.measured),
                            number(row.unstable), ratio, row.note));
    }
    csv.commit();
    plots = write_plots(set, scene->name, omega.power_iteration, rows);
    set.commit(interrupted == 0 ? "complete" : "interrupted " + interruption);
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    std::cerr << "ressort: error: cannot write " << out.string() << ": " << e.what() << '\n';
    return exit_io_error;
  }
  fmt::print("wrote {}\n", (out / "stability.csv").string());
  for (const std::filesystem::path& plot : plots) fmt::print("wrote {}\n", plot.string());
  if (interrupted != 0) {
    fmt::print("interrupted {}: stability.csv holds those\n", interruption);
    return end_interrupted(interrupted, interruption, "for them", out);
  }
  return exit_ok;
}

}  // namespace ressort::cli
