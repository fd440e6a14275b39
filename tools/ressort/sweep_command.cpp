#include "sweep_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <new>
#include <optional>
#include <thread>

#include "command_error.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "plots_dir.hpp"
#include "ressort/compare/sweep.hpp"
#include "ressort/compare/sweep_report.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/scene/scene_world.hpp"
#include "run_command.hpp"
#include "study_outputs.hpp"

namespace ressort::cli {

namespace {

using Clock = std::chrono::steady_clock;

std::string duration_text(double s) {
  const auto whole = static_cast<long long>(s + 0.5);
  if (whole >= 3600) return fmt::format("{}h{:02}m", whole / 3600, whole / 60 % 60);
  if (whole >= 60) return fmt::format("{}m{:02}s", whole / 60, whole % 60);
  return fmt::format("{}s", whole);
}

/// Progress on stderr: a bar with the ETA, redrawn in place, on a terminal; a line per 10%
/// otherwise (logs of batch jobs).
class Progress {
 public:
  Progress() : tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  void operator()(double done, double total) {
    const double fraction = total > 0.0 ? done / total : 1.0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const std::string eta =
        fraction > 0.0 ? duration_text(elapsed * (1.0 - fraction) / fraction) : "?";
    if (tty_) {
      const int width = 30, filled = static_cast<int>(fraction * width);
      fmt::print(stderr, "\r  sweep [{}{}] {:3.0f}%  ETA {:<8}", std::string(filled, '#'),
                 std::string(width - filled, '.'), 100.0 * fraction, eta);
      if (fraction >= 1.0) fmt::print(stderr, "\n");
    } else {
      const int decile = static_cast<int>(fraction * 10.0 + 1e-9);
      if (decile <= last_decile_) return;
      last_decile_ = decile;
      fmt::print(stderr, "  sweep: {:3d}% of the work done after {}, ETA {}\n", 10 * decile,
                 duration_text(elapsed), eta);
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  Clock::time_point start_;
  int last_decile_ = 0;
};

std::string optional_number(const std::optional<double>& v, const char* format = "{:.3f}") {
  return v ? fmt::format(fmt::runtime(format), *v) : "-";
}

/// The canonical command line of a sweep, recorded in run_info.json; with `shell`, the free-form
/// values are quoted for sh and `program` is run (the Slurm scripts: slurm_submit.hpp).
std::string command_line(const SweepCommandOptions& o, double dt_max, const std::string& threads,
                         const std::string& program = "ressort", bool shell = false) {
  const auto q = [shell](const std::string& s) { return shell ? shell_quote(s) : s; };
  std::string c = program + " sweep " + q(o.scene) + " --integrators " + q(o.integrators);
  if (o.bullet) c += " --bullet --bullet-modes " + q(o.bullet_modes);
  c += fmt::format(" --dt-max {:.17g} --halvings {} --repeats {} --threads {}", dt_max, o.halvings,
                   o.repeats, threads);
  if (!o.shard.empty()) c += " --shard " + o.shard;
  c += fmt::format(" --reference-tolerance {:g}", o.reference_tolerance);
  if (o.contact_reference != "extrapolated") c += " --contact-reference " + o.contact_reference;
  for (const std::string& s : o.sets) c += " --set " + q(s);
  return c;
}

/// What the command prints once the outputs are written.
void print_outputs(const compare::SweepFiles& files) {
  if (!files.measured_orders.empty()) {
    fmt::print("\n{:<30} {:>6} {:>12} {:>12}  {}\n", "scheme", "theory", "order(final)",
               "order(max)", "halvings, steps");
    for (const compare::ConvergenceOrder& o : files.measured_orders) {
      fmt::print("{:<30} {:>6} {:>12} {:>12}  {}\n", o.integrator, o.theory,
                 optional_number(o.order_final), optional_number(o.order_max),
                 o.order_max ? fmt::format("{} halvings, dt = {:.3g} .. {:.3g} s", o.halvings,
                                           o.dt_max, o.dt_min)
                             : o.note);
    }
  }
  if (!files.unplotted.empty()) {
    fmt::print("\nnot plotted:\n");
    for (const std::string& line : files.unplotted) fmt::print("  {}\n", line);
  }
  for (const std::string& w : files.warnings) fmt::print("warning: {}\n", w);
  fmt::print("\nwrote {}\n", files.csv.string());
  if (!files.orders.empty()) fmt::print("      {}\n", files.orders.string());
  for (const auto& p : files.plots) fmt::print("      {}\n", p.string());
  fmt::print("      {}\n", files.run_info.string());
}

int merge(const SweepCommandOptions& options) {
  compare::SweepProvenance provenance;
  provenance.command = "ressort sweep --merge";
  std::vector<std::filesystem::path> dirs;
  for (const std::string& d : options.merge) {
    dirs.emplace_back(d);
    provenance.command += " " + d;
  }
  compare::Sweep sweep;
  try {
    sweep = compare::merge_sweeps(dirs, provenance);
  } catch (const std::invalid_argument& e) {
    return error(exit_bad_input, e.what());
  }
  const std::filesystem::path out = options.out.empty()
                                        ? std::filesystem::path("out") / (sweep.scene + "_sweep")
                                        : std::filesystem::path(options.out);
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec))
    return error(exit_bad_input, "--out " + out.string() + ": exists and is not a directory");
  provenance.command += " --out " + out.string();
  fmt::print("ressort sweep --merge: {} shards of {}, {} runs\n", dirs.size(), sweep.scene,
             sweep.points.size());
  try {
    print_outputs(write_sweep_set(sweep, provenance, out, "sweep --merge"));
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    return error(exit_io_error,
                 fmt::format("cannot write the outputs in {}: {}", out.string(), e.what()));
  }
  return exit_ok;
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Work-precision study: every integrator at h = dt-max, dt-max/2, ..., error "
      "against run time");
  cmd->add_option("SCENE", options.scene, "Scene file (JSON), e.g. compare/scenes/oscillator.json")
      ->type_name("");
  cmd->add_option("--integrators", options.integrators,
                  "ressort's schemes: comma-separated integrator names and "
                  "implicit-euler-predicted, or all")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_flag("--bullet", options.bullet, "Add Bullet's runs (see --bullet-modes)");
  cmd->add_option("--bullet-modes", options.bullet_modes,
                  "Bullet's runs with --bullet: deformable-implicit, deformable-explicit, classic")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--dt-max", options.dt_max,
                  "Largest step, s; must divide the duration (default: the scene's dt)")
      ->type_name("H");
  cmd->add_option("--halvings", options.halvings, "Steps dt-max / 2^k for k = 0..N")
      ->type_name("N")
      ->check(CLI::Range(0, 24))
      ->capture_default_str();
  cmd->add_option("--repeats", options.repeats,
                  "Timing repeats per run after a warm-up; the median is reported")
      ->type_name("R")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--threads", options.threads,
                  "Runs in parallel (default: one per hardware thread); results other than "
                  "wall_s do not depend on it")
      ->type_name("T")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--shard", options.shard,
                  "Run the I-th of N slices of the runs (1 <= I <= N), e.g. for a job array")
      ->type_name("I/N");
  cmd->add_option("--reference-tolerance", options.reference_tolerance,
                  "rk4 reference: refine until halving its step moves it by at most this "
                  "(RMS / bounding-box diagonal)")
      ->type_name("TOL")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--contact-reference", options.contact_reference,
                  "Reference of a scene with contacts: extrapolated (Richardson's extrapolation "
                  "of the rk4 sequence) or rk4 (the sequence alone)")
      ->type_name("KIND")
      ->check(CLI::IsMember({"extrapolated", "rk4"}))
      ->capture_default_str();
  cmd->add_option("--set", options.sets, "Override a scene value, as for ressort run")
      ->type_name("POINTER=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--merge", options.merge,
                  "Join the outputs of the shards in these directories (no SCENE)")
      ->type_name("DIR...");
  cmd->add_option("--out", options.out, "Output directory (default: out/<scene stem>_sweep)")
      ->type_name("DIR");
  add_submit_options(*cmd, options.submit);
  return cmd;
}

int sweep_command(const SweepCommandOptions& options) {
  if (const std::string why = check_submit_options(options.submit, !options.out.empty(),
                                                   !options.shard.empty(), !options.merge.empty());
      !why.empty())
    return error(exit_bad_input, why);
  if (!options.merge.empty()) {
    if (!options.scene.empty())
      return error(exit_bad_input, "sweep --merge takes shard directories, not a SCENE");
    return merge(options);
  }
  if (options.scene.empty())
    return error(exit_bad_input, "sweep: a SCENE file is required (or --merge DIR...)");

  // Everything is validated before anything runs or touches the disk.
  std::string problem;
  std::string names = options.integrators;
  if (names == "all") {
    names.clear();
    for (const Integrator i : all_integrators())
      names += (names.empty() ? "" : ",") + std::string(integrator_name(i));
  }
  auto runs = compare::parse_integrator_list(names, problem);
  if (!runs) return error(exit_bad_input, problem);
  if (options.bullet) {
    const auto theirs = compare::parse_bullet_list(options.bullet_modes, problem);
    if (!theirs) return error(exit_bad_input, problem);
    runs->insert(runs->end(), theirs->begin(), theirs->end());
  }
  compare::SweepOptions settings;
  settings.runs = *runs;
  if (!options.shard.empty()) {
    char rest = 0;
    if (std::sscanf(options.shard.c_str(), "%d/%d%c", &settings.shard, &settings.shards, &rest) !=
        2)
      return error(exit_bad_input, "--shard " + options.shard + ": expected I/N, e.g. --shard 2/8");
  }
  std::optional<scene::Scene> scene;
  try {
    scene = scene::load_scene(options.scene, options.sets);
  } catch (const scene::SceneError& e) {
    return error(exit_bad_input, e.what());
  }
  settings.dt_max = scene->settings.dt;
  if (!options.dt_max.empty()) {
    try {
      std::size_t used = 0;
      settings.dt_max = std::stod(options.dt_max, &used);
      if (used != options.dt_max.size()) throw std::invalid_argument(options.dt_max);
    } catch (const std::exception&) {
      return error(exit_bad_input,
                   "--dt-max " + options.dt_max + ": not a number (a step in seconds)");
    }
  }
  settings.halvings = options.halvings;
  settings.repeats = options.repeats;
  settings.threads = options.threads > 0
                         ? options.threads
                         : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.reference_tolerance = options.reference_tolerance;
  settings.contact_reference = options.contact_reference == "rk4"
                                   ? compare::ContactReference::rk4
                                   : compare::ContactReference::extrapolated;
  std::string why;
  std::string out_name = options.out;
  if (out_name.empty())
    out_name = (std::filesystem::path("out") / (scene->source.stem().string() + "_sweep")).string();
  const std::optional<std::filesystem::path> out = output_directory(out_name, scene->source, why);
  if (!out) return error(exit_bad_input, why);

  try {
    compare::check_sweep_options(*scene, settings);
  } catch (const std::invalid_argument& e) {
    return error(exit_bad_input, e.what());
  }

  if (options.submit.requested()) {
    // The shards run the same sweep, from any working directory.
    SweepCommandOptions shard = options;
    shard.scene = std::filesystem::absolute(options.scene).string();
    ShardedSweep job;
    job.scene_name = scene->source.stem().string();
    job.out = std::filesystem::absolute(*out);
    job.command = [&](const std::string& program, const std::string& slice,
                      const std::string& threads) {
      shard.shard = slice;
      return command_line(shard, settings.dt_max, threads, program, true);
    };
    job.threads_given = options.threads > 0;
    job.threads = options.threads;
    job.runs = settings.runs.size() * static_cast<std::size_t>(settings.halvings + 1);
    return submit_sweep(options.submit, job);
  }

  compare::SweepProvenance provenance;
  provenance.command = command_line(options, settings.dt_max, std::to_string(settings.threads));
  provenance.scene = scene->source;
  provenance.reference_tolerance = settings.reference_tolerance;
  for (const compare::RunSpec& r : settings.runs)
    provenance.runs.push_back(r.engine == compare::Engine::bullet ? "bullet:" + r.scheme_name()
                                                                  : r.scheme_name());
  Progress progress;
  settings.progress = [&progress](double done, double total) { progress(done, total); };
  fmt::print(
      "ressort sweep: {} ({}), {} schemes x {} steps from {:g} s, T = {:g} s, {} thread{}{}\n",
      scene->name, scene->source.string(), settings.runs.size(), settings.halvings + 1,
      settings.dt_max, scene->duration, settings.threads, settings.threads > 1 ? "s" : "",
      settings.shards > 1 ? fmt::format(", shard {}/{}", settings.shard, settings.shards) : "");
  std::fflush(stdout);
  const Clock::time_point start = Clock::now();
  // SIGINT and SIGTERM stop the sweep at the next frame; the finished runs are written
  // (interrupt.hpp only records the signal).
  settings.stop = [] { return interrupt_signal() != 0; };
  compare::Sweep sweep;
  try {
    sweep = compare::run_sweep(*scene, settings);
  } catch (const std::invalid_argument& e) {
    return error(exit_bad_input, e.what());
  }
  const int interrupted = sweep.stopped.empty() ? 0 : interrupt_signal();
  const std::string interruption =
      interrupted == 0 ? "" : fmt::format("by {} {}", signal_name(interrupted), sweep.stopped);
  provenance.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  fmt::print("reference: {}\n", sweep.reference.description);
  try {
    print_outputs(write_sweep_set(sweep, provenance, *out, "sweep",
                                  interrupted == 0 ? "complete" : "interrupted " + interruption));
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    return error(exit_io_error,
                 fmt::format("cannot write the outputs in {}: {}", out->string(), e.what()));
  }
  if (interrupted != 0) {
    fmt::print("interrupted {}: work_precision.csv holds those\n", interruption);
    return end_interrupted(interrupted, interruption, "for them", *out);
  }
  if (settings.shards > 1)
    fmt::print("shard {}/{}: join the shards with ressort sweep --merge DIR... --out DIR\n",
               settings.shard, settings.shards);
  return exit_ok;
}

}  // namespace ressort::cli
