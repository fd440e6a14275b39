#include "compare_command.hpp"

#include <fmt/format.h>
#include <algorithm>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>
#include <optional>

#include "command_error.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "ressort/compare/comparison.hpp"
#include "ressort/compare/intersections.hpp"
#include "ressort/compare/report.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/scene/scene_world.hpp"
#include "run_command.hpp"
#include "study_outputs.hpp"
#include "threads_option.hpp"

namespace ressort::cli {

namespace {

std::string per_step(double s) {
  return s < 1e-3 ? fmt::format("{:.3g} us", 1e6 * s) : fmt::format("{:.3g} ms", 1e3 * s);
}

}  // namespace

CLI::App* add_compare_command(CLI::App& app, CompareOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run a scene in ressort and in Bullet's soft bodies and compare the trajectories");
  cmd->add_option("SCENE", options.scene, "Scene file (JSON), e.g. compare/scenes/oscillator.json")
      ->required()
      ->type_name("");
  cmd->add_option("--integrators", options.integrators,
                  "ressort's runs: comma-separated integrator names, and implicit-euler-predicted "
                  "(implicit Euler linearized at x + h v, Bullet's variant)")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--bullet", options.bullet,
                  "Bullet's runs: comma-separated deformable-implicit, deformable-explicit, "
                  "classic; or none")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--dt", options.dt, "Step of every run, s (default: the scene's dt)")
      ->type_name("H");
  cmd->add_option(
         "--set", options.sets,
         "Override a scene value: JSON pointer = JSON value, e.g. /springs/0/stiffness=400")
      ->type_name("POINTER=VALUE")
      ->allow_extra_args(false);
  add_threads_option(*cmd, options.threads,
                     "1 (the time per step is compared with Bullet's, single-threaded)");
  cmd->add_option("--out", options.out, "Output directory (default: out/<scene stem>)")
      ->type_name("DIR");
  cmd->add_option("--repeats", options.repeats, "Timing repeats per run; the median is reported")
      ->type_name("N")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  return cmd;
}

int compare_command(const CompareOptions& options) {
  // Everything is validated before anything runs or touches the disk.
  std::string problem;
  const auto ours = compare::parse_integrator_list(options.integrators, problem);
  if (!ours) return error(exit_bad_input, problem);
  const auto theirs = compare::parse_bullet_list(options.bullet, problem);
  if (!theirs) return error(exit_bad_input, problem);
  if (ours->empty() && theirs->empty()) {
    return error(exit_bad_input, "compare: nothing to run (--integrators and --bullet are empty)");
  }
  std::vector<std::string> overrides = options.sets;
  if (!options.dt.empty()) overrides.push_back("/dt=" + options.dt);
  std::optional<scene::Scene> scene;
  try {
    scene = scene::load_scene(options.scene, overrides);
    scene->settings.threads = engine_threads(options.threads);
  } catch (const scene::SceneError& e) {
    return error(exit_bad_input, e.what());
  }
  std::string why;
  const std::optional<std::filesystem::path> out_dir =
      output_directory(options.out, scene->source, why);
  if (!out_dir) return error(exit_bad_input, why);
  const std::filesystem::path& out = *out_dir;

  compare::ComparisonOptions settings;
  settings.runs = *ours;
  settings.runs.insert(settings.runs.end(), theirs->begin(), theirs->end());
  settings.repeats = options.repeats;
  settings.progress = [](const std::string& line) { fmt::print("  {}\n", line); };
  fmt::print("ressort compare: {} ({}), h = {:g} s, {:g} s\n", scene->name, scene->source.string(),
             scene->settings.dt, scene->duration);
  std::fflush(stdout);
  // SIGINT and SIGTERM stop the comparison after the current frame; what it finished is written
  // (interrupt.hpp only records the signal).
  settings.stop = [] { return interrupt_signal() != 0; };
  const compare::Comparison result = compare::run_comparison(*scene, settings);
  const int interrupted = result.stopped.empty() ? 0 : interrupt_signal();
  const std::string interruption =
      interrupted == 0 ? "" : fmt::format("by {} {}", signal_name(interrupted), result.stopped);

  // All files appear together, replacing the previous set (output_set.hpp).
  compare::ReportFiles files;
  try {
    files = write_report_set(result, out,
                             interrupted == 0 ? "complete" : "interrupted " + interruption);
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    return error(exit_io_error,
                 fmt::format("cannot write the outputs in {}: {}", out.string(), e.what()));
  }

  fmt::print("\n{:<36} {:>12} {:>12} {:>12}  {}\n", "run", "final err/D", "max err/D", "time/step",
             "status");
  for (const compare::RunResult& r : result.runs) {
    const auto error = [](double e) {
      return std::isfinite(e) ? fmt::format("{:.3g}", e) : std::string("-");
    };
    if (r.status == compare::RunStatus::ok) {
      fmt::print("{:<36} {:>12} {:>12} {:>12}  ok\n", r.spec.id(), error(r.final_rms_error),
                 error(r.max_rms_error), per_step(r.wall_s_per_step));
    } else if (r.status == compare::RunStatus::interrupted) {
      fmt::print("{:<36} {:>12} {:>12} {:>12}  interrupted after step {} of {}\n", r.spec.id(),
                 error(r.final_rms_error), error(r.max_rms_error), per_step(r.wall_s_per_step),
                 r.steps, r.planned_steps);
    } else {
      fmt::print("{:<36} {:>12} {:>12} {:>12}  {} at step {}\n", r.spec.id(), "-", "-",
                 per_step(r.wall_s_per_step), compare::run_status_name(r.status), r.steps);
    }
  }
  for (const compare::Agreement& g : compare::agreements(result)) {
    if (g.frames > 1) {
      fmt::print("agreement   {} vs {}: max RMS distance / D = {:.3g} over {} frames\n", g.a, g.b,
                 g.max_distance, g.frames);
    }
  }
  for (const compare::RunResult& r : result.runs) {
    if (result.colliding_bodies.empty()) break;
    const compare::IntersectionSummary n = compare::summarize(r.intersections);
    fmt::print("contacts    {}: intersecting triangle pairs in {} of {} frames (at most {})\n",
               r.spec.id(), n.frames_with, n.frames, n.most);
  }
  fmt::print("reference   {}\n", result.reference.description);
  for (const std::string& w : files.warnings) fmt::print("warning     {}\n", w);
  fmt::print("wrote       {}\n", files.frames.string());
  fmt::print("            {}\n", files.summary.string());
  fmt::print("            {}\n", files.tracked.string());
  if (!files.contacts.empty()) fmt::print("            {}\n", files.contacts.string());
  for (const auto& p : files.plots) fmt::print("            {}\n", p.string());
  fmt::print("report      {}\n", files.report.string());
  if (interrupted != 0) {
    for (const compare::RunSpec& r : result.not_run) fmt::print("not run     {}\n", r.id());
    fmt::print("interrupted {}\n", interruption);
    return end_interrupted(interrupted, interruption, "of what was done", out);
  }
  return exit_ok;
}

}  // namespace ressort::cli
