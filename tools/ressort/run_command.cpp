#include "run_command.hpp"

#include <fmt/format.h>
#include <malloc.h>
#include <signal.h>
#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <vector>

#include "checkpoint_file.hpp"
#include "command_error.hpp"
#include "frame_writer.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "output_set.hpp"
#include "ressort/checkpoint.hpp"
#include "ressort/integrator.hpp"
#include "ressort/meshes/frame_export.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/scene/scene_world.hpp"
#include "ressort/stability.hpp"
#include "ressort/world.hpp"
#include "threads_option.hpp"

namespace ressort::cli {

namespace {

/// Prints one error line on stderr and returns `code`.
/// What a run did, for the summary.
struct RunResult {
  std::int64_t steps = 0;                      ///< steps accepted
  double wall_seconds = 0.0;                   ///< steady-clock time spent in World::step, s
  double initial_energy = 0.0;                 ///< total energy at t = 0, J
  std::vector<std::filesystem::path> outputs;  ///< files written
  std::int64_t frames = 0;                     ///< frames written
  std::optional<double> equilibrium_time;      ///< s, when --until-equilibrium was met
  Residual residual;                           ///< at the end of the run
  std::vector<BodySummary> bodies;             ///< each body at the end of the run
  int interrupted = 0;  ///< SIGINT or SIGTERM when the run stopped on one, else 0
  /// "by SIGINT at frame 12 (t = 0.2 s)" when interrupted
  std::string interruption;
  /// Interrupted with --checkpoint-every: the set holds a checkpoint of where it stopped.
  bool resumable = false;
};

/// The surfaces of a scene's mesh bodies as one mesh: their vertices one body after the other,
/// each body's triangles shifted by the vertices before it (a scene of one mesh body: its own).
struct SceneSurface {
  std::vector<const scene::SceneBody*> bodies;  ///< the bodies with a mesh, in scene order
  std::vector<std::array<int, 3>> triangles;    ///< over the joined surface vertices
  int vertices = 0;

  explicit SceneSurface(const scene::Scene& scene) {
    for (const scene::SceneBody& b : scene.bodies) {
      if (!b.mesh) continue;
      bodies.push_back(&b);
      for (std::array<int, 3> t : b.mesh->triangles) {
        for (int& v : t) v += vertices;
        triangles.push_back(t);
      }
      vertices += static_cast<int>(b.mesh->embedding.rows());
    }
  }
  /// The surface vertices at the particle positions x (m, scene numbering), 3×vertices.
  Eigen::Matrix3Xd positions(const Eigen::Matrix3Xd& x) const {
    if (bodies.size() == 1 && bodies.front()->size() == x.cols())
      return bodies.front()->mesh->surface_positions(x);  // the scene's one body
    Eigen::Matrix3Xd out(3, vertices);
    Eigen::Index at = 0;
    for (const scene::SceneBody* b : bodies) {
      const Eigen::Matrix3Xd s =
          b->mesh->surface_positions(x.middleCols(b->first_particle, b->size()));
      out.middleCols(at, s.cols()) = s;
      at += s.cols();
    }
    return out;
  }
};

/// --export-frames: the surfaces of the scene's mesh bodies, one file per output frame.
struct MeshFrames {
  SceneSurface surface;
  meshes::FrameExporter exporter;
  std::filesystem::path pattern;  ///< for the summary: DIR/<stem>_*.<ext>
  void write(const State& state) { exporter.write(surface.positions(state.x)); }
};

/// g of the equilibrium criterion, m/s²: the scene's gravity, or standard gravity without one.
double reference_gravity(const Model& model) {
  return model.gravity && model.gravity->norm() > 0.0 ? model.gravity->norm() : 9.81;
}

/// Static equilibrium (course: "équilibre"): every free particle's speed below tol·g·(1 s) and
/// its net force, support reactions included, below tol·m·g, in every body. The speed test is a
/// pass over the velocities; only when it holds is the force residual (one force evaluation per
/// body) computed.
bool at_equilibrium(const scene::Scene& scene, const World& world, double tol) {
  for (const BodyId id : world.bodies()) {
    const Model& model = world.model(id);
    const Eigen::Matrix3Xd& v = world.state(id).v;
    const double limit = tol * reference_gravity(model);
    for (int i = 0; i < model.size(); ++i) {
      if (!model.is_pinned(i) && v.col(i).norm() >= limit) return false;
    }
  }
  const Residual r = scene::scene_residual(scene, world);
  return r.force < tol && r.speed < tol;
}

/// Each body's place in the outputs and its last state.
std::vector<BodySummary> body_summaries(const scene::Scene& scene, const World& world) {
  State storage;
  const State& state = scene::scene_state(scene, world, storage);
  std::vector<BodySummary> out;
  for (const scene::SceneBody& b : scene.bodies) {
    BodySummary s;
    s.name = b.name;
    s.first_particle = b.first_particle;
    s.particles = b.size();
    s.springs = static_cast<int>(b.spring_count);
    s.triangles = static_cast<int>(b.triangles().size());
    const auto m = scene.model.mass.segment(b.first_particle, s.particles);
    const auto x = state.x.middleCols(b.first_particle, s.particles);
    const auto v = state.v.middleCols(b.first_particle, s.particles);
    s.mass = m.sum();
    s.kinetic = 0.5 * v.colwise().squaredNorm().dot(m.transpose());
    s.centre = x * m / s.mass;
    out.push_back(std::move(s));
  }
  return out;
}

/// Steps a run of `scene` takes in `world`: round(duration / h) with the world's step h. Once
/// the world is built the step lives there; the scene's copy only built it.
std::int64_t planned_steps(const scene::Scene& scene, const World& world) {
  return std::llround(scene.duration / world.settings().dt);
}

/// --checkpoint-every: where the checkpoints go and what each records besides the progress.
struct Checkpointing {
  RunCheckpoint base;          ///< the scene, its hash, the options and the run id
  std::filesystem::path file;  ///< in the output set's staging directory
  /// For tests only: the process stops itself (SIGSTOP) once this step is taken, so that a
  /// test can kill it with SIGKILL at a known step (environment RESSORT_TEST_STOP_AT_STEP).
  std::int64_t stop_at_step = -1;
};

/// Steps `world` for planned_steps() steps and writes frame k at the first step whose time is
/// ≥ k / frame_rate − 1e-9·dt (the tolerance keeps rounding in k / frame_rate from pushing a
/// frame one step late). Frame 0 is the initial state. When dt > 1 / frame_rate several frame
/// times fall in one step and that step is written once; the frame column counts the frames
/// written. Stops at the first refused step, and after the frame during which a SIGINT or
/// SIGTERM arrived (the files then end at that frame, complete). Writes into `out` (a staging
/// directory), naming the files in `shown`. With `checkpointing`, writes a checkpoint after the
/// first step at or past each multiple of checkpoint_every (not after the last step); `from`:
/// the progress of the checkpoint a resumed run continues (its world already restored).
RunResult simulate(const scene::Scene& scene, World& world, const std::filesystem::path& out,
                   const std::filesystem::path& shown,
                   const std::optional<double>& equilibrium_tolerance, MeshFrames* mesh_frames,
                   const Checkpointing* checkpointing, const RunProgress* from) {
  std::optional<FrameWriter> frame_writer;
  if (from != nullptr) {
    frame_writer.emplace(out, shown, from->frames, from->trajectory_bytes, from->energy_bytes);
  } else {
    frame_writer.emplace(out, shown);
  }
  FrameWriter& writer = *frame_writer;
  // Every CSV frame is also a mesh frame (the same times).
  // Frames in the scene's numbering: every body's particles one after the other.
  State storage;  // the frame in the scene's numbering, when the world has several bodies
  const auto write = [&] {
    const State& state = scene::scene_state(scene, world, storage);
    writer.write(state, scene::scene_energy(scene, world));
    if (mesh_frames != nullptr) mesh_frames->write(state);
  };
  RunResult result;
  // The largest k whose frame time k / frame_rate has been reached at time t.
  const double tolerance = 1e-9 * world.settings().dt;
  const auto frame_index = [&](double t) { return std::floor((t + tolerance) * scene.frame_rate); };
  double last_frame = 0.0;
  std::int64_t checkpoints = 0;
  if (from != nullptr) {  // frame 0 and the others up to the checkpoint are in the files
    result.initial_energy = from->initial_energy;
    result.steps = from->steps;
    result.wall_seconds = from->wall_seconds;
    last_frame = from->last_frame;
    checkpoints = from->checkpoints;
  } else {
    result.initial_energy = scene::scene_energy(scene, world).total();
    last_frame = frame_index(world.time());
    write();
  }
  // A checkpoint: the outputs so far on disk first, then the state that continues them.
  const auto save = [&] {
    const auto [trajectory_bytes, energy_bytes] = writer.sync();
    RunCheckpoint c = checkpointing->base;
    c.progress =
        RunProgress{result.steps,        last_frame,  writer.frames(),  result.initial_energy,
                    result.wall_seconds, checkpoints, trajectory_bytes, energy_bytes};
    c.world = world.checkpoint();
    write_checkpoint(checkpointing->file, c);
  };
  // The signal handlers only set a flag (interrupt.hpp); it is read here, between frames.
  const auto stop_requested = [&] {
    result.interrupted = interrupt_signal();
    if (result.interrupted != 0) {
      result.interruption =
          fmt::format("by {} at frame {} (t = {:g} s)", signal_name(result.interrupted),
                      writer.frames() - 1, world.time());
    }
    return result.interrupted != 0;
  };
  const std::int64_t steps = planned_steps(scene, world);
  // Read once: GCC 12 sees the optional's value as maybe uninitialized inside the inlined test.
  const double tol = equilibrium_tolerance.value_or(0.0);
  // The clock runs only around the stepping, between frames, not around the CSV formatting.
  auto start = std::chrono::steady_clock::now();
  const bool stopped_at_start = stop_requested();  // a signal during loading: frame 0 only
  for (std::int64_t n = result.steps; n < steps && !stopped_at_start; ++n) {
    if (!world.step().ok()) break;
    ++result.steps;
    const double frame = frame_index(world.time());
    const bool rested = equilibrium_tolerance.has_value() && at_equilibrium(scene, world, tol);
    if (rested) result.equilibrium_time = world.time();
    if (frame > last_frame || rested) {
      result.wall_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      write();
      last_frame = frame;
      start = std::chrono::steady_clock::now();
      if (!rested && stop_requested()) break;
    }
    if (rested) break;  // the resting state is the last frame
    if (checkpointing != nullptr && n + 1 < steps) {
      const auto due = static_cast<std::int64_t>(
          std::floor((world.time() + tolerance) / checkpointing->base.checkpoint_every));
      if (due > checkpoints) {
        checkpoints = due;
        result.wall_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        save();
        start = std::chrono::steady_clock::now();
      }
      if (world.step_count() == checkpointing->stop_at_step) ::raise(SIGSTOP);
    }
  }
  result.wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Also after a blow-up: the frames before it are good (the world keeps its last good state).
  // The set is then complete: the checkpoint is no part of it. A run stopped by SIGINT or
  // SIGTERM (a cluster's time limit) keeps one taken now, in its interrupted set, so that
  // `ressort resume` can take the run on to its end.
  if (checkpointing != nullptr && result.interrupted != 0 && world.status().ok()) {
    save();
    result.resumable = true;
  } else if (checkpointing != nullptr) {
    std::error_code ignored;
    std::filesystem::remove(checkpointing->file, ignored);
    std::filesystem::remove(checkpointing->file.string() + ".tmp", ignored);  // a killed write's
  }
  writer.commit();
  result.residual = scene::scene_residual(scene, world);
  result.bodies = body_summaries(scene, world);
  result.outputs = writer.paths();
  result.outputs.push_back(write_bodies_csv(out, result.bodies, shown));
  if (mesh_frames != nullptr) result.outputs.push_back(mesh_frames->pattern);
  result.frames = writer.frames();
  return result;
}

/// The summary on stdout.
void print_summary(const scene::Scene& scene, const World& world, const RunResult& result,
                   const std::optional<double>& tolerance) {
  const WorldSettings& settings = world.settings();
  fmt::print("scene       {} ({})\n", scene.name, scene.source.string());
  fmt::print("integrator  {}, dt = {:g} s\n", integrator_name(settings.integrator), settings.dt);
  fmt::print("steps       {} of {}, t = 0 to {:g} s, {} frames\n", result.steps,
             planned_steps(scene, world), world.time(), result.frames);
  fmt::print(
      "wall time   {:.3f} ms stepping ({:.3g} us/step)\n", 1e3 * result.wall_seconds,
      result.steps > 0 ? 1e6 * result.wall_seconds / static_cast<double>(result.steps) : 0.0);
  if (settings.integrator == Integrator::implicit_euler) {
    const SolverStats& cg = world.solver_stats();
    fmt::print("CG          {} iterations in {} solves ({} unconverged)\n", cg.total_iterations,
               cg.solves, cg.unconverged);
  }
  if (settings.integrator == Integrator::fast_mass_spring) {
    const SolverStats& fms = world.solver_stats();
    fmt::print("solver      {} local/global iterations per step, last update {:.3g} of the step\n",
               settings.solver.local_global_iterations, fms.last_error);
  }
  fmt::print("energy      {:.9g} J initial, {:.9g} J final\n", result.initial_energy,
             scene::scene_energy(scene, world).total());
  // Per body: where its particles are in trajectory.csv, and how it ended.
  for (std::size_t k = 0; k < result.bodies.size(); ++k) {
    const BodySummary& b = result.bodies[k];
    fmt::print(
        "{:<12}{}: particles {} to {}, {:.9g} kg, final kinetic {:.6g} J, centre of mass [{:.6g}, "
        "{:.6g}, {:.6g}] m\n",
        fmt::format("body {}", k), b.name, b.first_particle, b.first_particle + b.particles - 1,
        b.mass, b.kinetic, b.centre.x(), b.centre.y(), b.centre.z());
  }
  if (tolerance) {
    if (result.equilibrium_time) {
      fmt::print("equilibrium reached at t = {:g} s (tolerance {:g})\n", *result.equilibrium_time,
                 *tolerance);
    } else {
      fmt::print(
          "equilibrium not reached by t = {:g} s (tolerance {:g}: largest net force {:.3g} m g, "
          "largest speed {:.3g} g·1s)\n",
          world.time(), *tolerance, result.residual.force, result.residual.speed);
    }
  }
  if (result.interrupted != 0) {
    fmt::print("interrupted {}: the outputs end at that frame, complete\n", result.interruption);
  }
  for (std::size_t k = 0; k < result.outputs.size(); ++k) {
    fmt::print("{:<12}{}\n", k == 0 ? "wrote" : "", result.outputs[k].string());
  }
}

/// Warns on stderr, before the run starts, when dt exceeds the stable step predicted for the
/// chosen integrator with the scene's damping (engine/README.md §6.1; all bodies together). The
/// run still goes ahead: the guard stops it if it does blow up. Before the world is built, so
/// that the check's work arrays and the world's are not held together (a 256² cloth: 14 MB).
void warn_if_unstable(const scene::Scene& scene) {
  const WorldSettings& s = scene.settings;
  if (scene.model.springs.empty() && !scene.model.gravitation) return;
  const double omega = scene::scene_omega_max(scene);
  // One power iteration says whether dt is stable; the limit's search runs only when it is not.
  if (damped_step_is_stable(scene.model, scene.initial.x, s.integrator, omega, s.dt)) return;
  const std::optional<double> limit =
      damped_stable_step(scene.model, scene.initial.x, s.integrator, omega);
  if (!limit || std::isinf(*limit) || s.dt <= *limit) return;
  std::cerr << fmt::format(
      "ressort: warning: dt = {:g} s exceeds the largest stable step of {}, {:.6g} s (omega_max = "
      "{:.6g} rad/s); use dt < {:.3g} s or --integrator implicit-euler\n",
      s.dt, integrator_name(s.integrator), *limit, omega, 0.9 * *limit);
}

}  // namespace

CLI::App* add_run_command(CLI::App& app, RunOptions& options) {
  CLI::App* run = app.add_subcommand("run", "Simulate a scene file and write CSV outputs");
  run->add_option("SCENE", options.scene, "Scene file (JSON), e.g. compare/scenes/oscillator.json")
      ->type_name("");
  run->add_option("--integrator", options.integrator, "Integrator (see --list-integrators)")
      ->type_name("NAME");
  run->add_option("--dt", options.dt, "Time step, s")->type_name("H");
  run->add_option("--duration", options.duration, "Simulated time, s")->type_name("T");
  run->add_option("--frame-rate", options.frame_rate, "Output frames per simulated second")
      ->type_name("F");
  // allow_extra_args(false): one value per --set, so `--set A=1 scene.json` keeps the scene.
  run->add_option(
         "--set", options.sets,
         "Override a scene value: JSON pointer = JSON value, e.g. /springs/0/stiffness=400")
      ->type_name("POINTER=VALUE")
      ->allow_extra_args(false);
  add_threads_option(*run, options.threads, "every hardware thread");
  run->add_option("--out", options.out, "Output directory (default: out/<scene stem>)")
      ->type_name("DIR");
  run->add_flag("--list-integrators", options.list_integrators,
                "Print the integrator names, one per line, and exit");
  CLI::Option* until =
      run->add_flag("--until-equilibrium", options.until_equilibrium,
                    "Stop when every particle is at rest: net force < TOL m g, speed < TOL g·1s");
  run->add_option("--tolerance", options.tolerance,
                  "Equilibrium tolerance TOL, dimensionless, > 0 (default 1e-3)")
      ->type_name("TOL")
      ->check(CLI::PositiveNumber)
      ->needs(until);
  CLI::Option* frames =
      run->add_option("--export-frames", options.export_frames,
                      "Write the mesh surface of each frame into DIR, inside the output "
                      "directory (scenes with a \"mesh\" section)")
          ->type_name("DIR");
  run->add_option("--export-format", options.export_format,
                  "Format of the exported frames: obj (default), ply or glb (glTF binary)")
      ->type_name("FORMAT")
      ->check(CLI::IsMember({"obj", "ply", "glb", "gltf"}))
      ->needs(frames);
  run->add_option("--checkpoint-every", options.checkpoint_every,
                  "Write a checkpoint every T s of simulated time (continue a killed run with "
                  "`ressort resume DIR`)")
      ->type_name("T")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            char* end = nullptr;
            const double t = std::strtod(value.c_str(), &end);
            if (end == value.c_str() || *end != '\0' || !std::isfinite(t) || t <= 0.0)
              return "must be a number of seconds > 0, got " + value;
            return "";
          },
          "T > 0"));
  return run;
}

std::vector<std::string> run_overrides(const RunOptions& options) {
  std::vector<std::string> overrides = options.sets;
  const auto sugar = [&](const char* pointer, const std::string& value) {
    if (!value.empty()) overrides.push_back(std::string(pointer) + "=" + value);
  };
  sugar("/integrator", options.integrator);
  sugar("/dt", options.dt);
  sugar("/duration", options.duration);
  sugar("/frame_rate", options.frame_rate);
  return overrides;
}

namespace {

/// The scene of a run, loaded and checked with its options, its output directory and its
/// world; or the exit code of the one error line already printed.
struct Prepared {
  std::shared_ptr<scene::Scene> scene;  // shared with the world, which steps its model uncopied
  std::filesystem::path out;
  std::optional<World> world;
  int error = exit_ok;
};

Prepared prepare(const RunOptions& options, bool warn) {
  Prepared p;
  // Everything is validated before the disk is touched: bad input leaves no directory behind.
  try {
    p.scene =
        std::make_shared<scene::Scene>(scene::load_scene(options.scene, run_overrides(options)));
    // Loading a mesh makes and frees hundreds of thousands of small blocks (assimp's faces, the
    // weld's cells); the pages they leave free between live blocks stay resident until glibc is
    // asked to return them (2 MB of a 256² cloth's run, 42.0 -> 39.8 MB resident).
    malloc_trim(0);
    p.scene->settings.threads = engine_threads(options.threads);
    // No non-finite number reaches an output, whatever the guard settings (README.md, "The
    // command line"): with the scene's guard off, its bounds and energy-growth checks stay off
    // but a state whose positions, velocities or energy are no longer finite is still refused,
    // so the run stops there with exit 3.
    if (!p.scene->settings.guard.enabled) {
      GuardSettings& guard = p.scene->settings.guard;
      guard.enabled = true;
      guard.energy_factor = std::numeric_limits<double>::infinity();
      guard.max_coordinate = std::numeric_limits<double>::max();
    }
  } catch (const scene::SceneError& e) {
    p.error = error(exit_bad_input, e.what());
    return p;
  }
  const scene::Scene& scene = *p.scene;
  std::string why;
  const std::optional<std::filesystem::path> out_dir =
      output_directory(options.out, scene.source, why);
  if (!out_dir) {
    p.error = error(exit_bad_input, why);
    return p;
  }
  p.out = *out_dir;
  const std::filesystem::path frames_dir(options.export_frames);
  if (!options.export_frames.empty()) {
    if (!scene.mesh) {
      p.error =
          error(exit_bad_input,
                fmt::format("--export-frames: {} has no \"mesh\" section, so no surface to export",
                            scene.source.filename().string()));
      return p;
    }
    // One run's outputs appear together (output_set.hpp): frames elsewhere would be a second
    // directory put in place apart from the CSVs, and a kill between the two would leave one
    // run's frames beside another's CSVs.
    if (!path_within(frames_dir, p.out)) {
      p.error = error(
          exit_bad_input,
          fmt::format("--export-frames {}: is outside the output directory {}: put the frames "
                      "inside it (e.g. --export-frames {}), so that they and the CSVs appear "
                      "together as one set",
                      frames_dir.string(), p.out.string(), (p.out / "frames").string()));
      return p;
    }
  }
  if (warn) warn_if_unstable(scene);
  try {
    p.world.emplace(scene::make_world(p.scene, scene.settings));
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    // The loader validates what the engine needs; this is a second line of defence.
    p.error =
        error(exit_bad_input, fmt::format("{}: {}", scene.source.filename().string(), e.what()));
  }
  return p;
}

/// Runs a prepared scene into its output set and reports. `resumed`: the checkpoint a resumed
/// run continues from its staging directory `adopt`, its world already restored.
int execute(const RunOptions& options, Prepared& p, std::optional<Checkpointing> checkpointing,
            const RunCheckpoint* resumed, const std::filesystem::path& adopt) {
  const scene::Scene& scene = *p.scene;
  World& world = *p.world;
  const std::filesystem::path& out = p.out;
  const std::filesystem::path frames_dir(options.export_frames);
  const std::optional<double> tolerance =
      options.until_equilibrium ? std::optional<double>(options.tolerance) : std::nullopt;
  RunResult result;
  // The outputs are written into staging directories and put in place together at the end
  // (output_set.hpp): a kill leaves the previous complete set or this one, never a mix.
  std::optional<OutputSet> csv_set;
  try {
    csv_set.emplace(out, "run", resumed != nullptr ? resumed->run_id : std::string(), adopt);
    std::optional<MeshFrames> mesh_frames;
    if (scene.mesh && !options.export_frames.empty()) {
      const meshes::ExportFormat format = *meshes::export_format_from_name(options.export_format);
      const std::string stem = scene.source.stem().string();
      // Frames in the output directory or under it (prepare() checked): part of its set.
      const std::filesystem::path staged = csv_set->staged(frames_dir);
      std::filesystem::create_directories(staged);
      SceneSurface surface(scene);
      // A resumed run continues the numbering (and drops frames the killed run wrote past its
      // checkpoint).
      meshes::FrameExporter exporter(
          staged, stem, format, surface.triangles,
          resumed != nullptr ? static_cast<int>(resumed->progress.frames) : 0);
      mesh_frames.emplace(
          MeshFrames{std::move(surface), std::move(exporter),
                     frames_dir / (stem + "_*" + std::string(meshes::export_extension(format)))});
    }
    if (checkpointing) {
      checkpointing->base.run_id = csv_set->run_id();
      checkpointing->file = csv_set->staging() / checkpoint_name;
    }
    result =
        simulate(scene, world, csv_set->staging(), out, tolerance,
                 mesh_frames ? &*mesh_frames : nullptr, checkpointing ? &*checkpointing : nullptr,
                 resumed != nullptr ? &resumed->progress : nullptr);
    const std::string status =
        result.interrupted != 0 ? "interrupted " + result.interruption : "complete";
    csv_set->commit(status);
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    std::string cause = e.what();
    if (csv_set) cause = csv_set->final_text(cause);
    return error(exit_io_error,
                 fmt::format("cannot write the outputs in {}: {}", out.string(), cause));
  }
  print_summary(scene, world, result, tolerance);
  if (!world.status().ok()) {
    std::cerr << "ressort: " << world.status().message() << '\n';
    return exit_blow_up;
  }
  if (result.interrupted != 0) {
    return end_interrupted(
        result.interrupted, result.interruption, "up to that frame", out,
        result.resumable
            ? fmt::format(", with a checkpoint: `ressort resume {}` continues it", out.string())
            : "");
  }
  return exit_ok;
}

/// Copies the interrupted set in `dir` (its manifest aside) into a new staging directory beside
/// it, the two growing CSVs as the `.partial` files a run appends to, and returns that
/// directory: a resumed run continues the copy (its mesh frames too) and `dir` stays as it is
/// until the finished set replaces it.
std::filesystem::path copy_interrupted_set(const std::filesystem::path& dir,
                                           const std::string& run_id) {
  namespace fs = std::filesystem;
  const fs::path staging = create_staging_directory(dir, run_id + "-resume");
  fs::copy(dir, staging, fs::copy_options::recursive);
  fs::remove(staging / manifest_name);
  for (const char* name : {"trajectory.csv", "energy.csv"})
    fs::rename(staging / name, staging / (std::string(name) + ".partial"));
  return staging;
}

/// RESSORT_TEST_STOP_AT_STEP (tests only, see Checkpointing::stop_at_step), or −1.
std::int64_t test_stop_step() {
  const char* value = std::getenv("RESSORT_TEST_STOP_AT_STEP");
  return value != nullptr ? std::strtoll(value, nullptr, 10) : -1;
}

/// The pid in a staging directory's name ".<name>.ressort-<pid>-<run id>", or 0.
long staging_pid(const std::filesystem::path& staging) {
  const std::string name = staging.filename().string();
  const std::size_t at = name.rfind(".ressort-");
  if (at == std::string::npos) return 0;
  return std::strtol(name.c_str() + at + 9, nullptr, 10);
}

/// True if process `pid` is running: it exists and is not a zombie (killed, not yet reaped by
/// a parent that does not wait, as a container's first process may not).
bool running(long pid) {
  if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) != 0) return false;
  std::ifstream stat(fmt::format("/proc/{}/stat", pid));
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');  // "pid (comm) state …"; comm may hold spaces
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

}  // namespace

int run_command(const RunOptions& options) {
  if (options.list_integrators) {
    for (const Integrator integrator : all_integrators())
      fmt::print("{}\n", integrator_name(integrator));
    return exit_ok;
  }
  if (options.scene.empty()) {
    return error(exit_bad_input, "run: a SCENE file is required (or use --list-integrators)");
  }
  Prepared p = prepare(options, /*warn=*/true);
  if (p.error != exit_ok) return p.error;
  std::optional<Checkpointing> checkpointing;
  if (options.checkpoint_every > 0.0) {
    Checkpointing& c = checkpointing.emplace();
    const std::filesystem::path scene_file = std::filesystem::absolute(options.scene);
    try {
      c.base.scene_hash = inputs_hash(p.scene->inputs);
    } catch (const std::exception& e) {
      return error(exit_bad_input, e.what());
    }
    c.base.scene = scene_file.string();
    c.base.overrides = run_overrides(options);
    c.base.threads = options.threads;
    c.base.until_equilibrium = options.until_equilibrium;
    c.base.tolerance = options.tolerance;
    c.base.checkpoint_every = options.checkpoint_every;
    if (!options.export_frames.empty()) {  // inside the output directory (prepare() checked)
      c.base.export_frames = path_inside(options.export_frames, p.out).generic_string();
      c.base.export_format = options.export_format;
    }
    c.stop_at_step = test_stop_step();
  }
  return execute(options, p, std::move(checkpointing), nullptr, {});
}

CLI::App* add_resume_command(CLI::App& app, ResumeOptions& options) {
  CLI::App* resume =
      app.add_subcommand("resume", "Continue a run stopped after a checkpoint to its end");
  resume->add_option("DIR", options.dir, "The output directory of the run (its --out)")
      ->required()
      ->type_name("");
  return resume;
}

int resume_command(const ResumeOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir(options.dir);
  // The checkpoint is in the stopped run's staging directory beside DIR (output_set.hpp).
  std::vector<fs::path> stopped;
  for (const fs::path& staging : staging_directories(dir)) {
    std::error_code ec;
    if (fs::exists(staging / checkpoint_name, ec)) stopped.push_back(staging);
  }
  // Or a run stopped by SIGINT or SIGTERM put its interrupted set in place with a checkpoint:
  // a copy of it continues (the set stays as it is until the resumed one replaces it).
  const bool interrupted_set = stopped.empty() && fs::exists(dir / checkpoint_name);
  if (stopped.empty() && !interrupted_set) {
    return error(exit_bad_input,
                 fmt::format("resume {}: no checkpoint to resume (a run into it with "
                             "--checkpoint-every that stopped before its end leaves one)",
                             dir.string()));
  }
  if (stopped.size() > 1) {
    return error(
        exit_bad_input,
        fmt::format("resume {}: {} stopped runs have checkpoints ({} and {}): remove all "
                    "but the one to resume",
                    dir.string(), stopped.size(), stopped[0].string(), stopped[1].string()));
  }
  const fs::path file = interrupted_set ? dir / checkpoint_name : stopped.front() / checkpoint_name;
  const auto bad = [&](const std::string& what) {
    return error(exit_bad_input, fmt::format("{}: {}", file.string(), what));
  };
  if (!interrupted_set) {
    if (const long pid = staging_pid(stopped.front()); running(pid))
      return bad(fmt::format("its run is still going (process {})", pid));
  }
  RunCheckpoint checkpoint;
  try {
    checkpoint = read_checkpoint(file);
  } catch (const CheckpointError& e) {
    return bad(e.what());
  }
  if (std::ifstream probe(checkpoint.scene); !probe)
    return bad(fmt::format("its scene {} cannot be read", checkpoint.scene));

  RunOptions run;
  run.scene = checkpoint.scene;
  run.sets = checkpoint.overrides;
  run.out = options.dir;
  run.threads = checkpoint.threads;
  run.until_equilibrium = checkpoint.until_equilibrium;
  run.tolerance = checkpoint.tolerance;
  run.checkpoint_every = checkpoint.checkpoint_every;
  if (!checkpoint.export_frames.empty()) {
    run.export_frames = (dir / checkpoint.export_frames).lexically_normal().string();
    run.export_format = checkpoint.export_format;
  }
  Prepared p = prepare(run, /*warn=*/false);  // warned when the run started
  if (p.error != exit_ok) return p.error;
  // The scene as loaded names the files it was made from: the scene and its mesh files.
  try {
    if (inputs_hash(p.scene->inputs) != checkpoint.scene_hash)
      return bad(fmt::format(
          "its scene {} or a mesh file it names changed since the run started (their bytes "
          "differ): run it again from the start",
          checkpoint.scene));
  } catch (const std::exception& e) {
    return bad(fmt::format("its scene {} cannot be read: {}", checkpoint.scene, e.what()));
  }
  fs::path staging;
  if (interrupted_set) {
    try {
      staging = copy_interrupted_set(dir, checkpoint.run_id);
    } catch (const std::exception& e) {
      return error(exit_io_error,
                   fmt::format("resume {}: cannot copy its outputs to continue them: {}",
                               dir.string(), e.what()));
    }
  } else {
    staging = stopped.front();
  }
  // The lengths the checkpoint recorded must be there (they were synced before it was written).
  for (const auto& [name, bytes] :
       {std::pair{"trajectory.csv", checkpoint.progress.trajectory_bytes},
        std::pair{"energy.csv", checkpoint.progress.energy_bytes}}) {
    std::error_code ec;
    const fs::path partial = staging / (std::string(name) + ".partial");
    const std::uintmax_t size = fs::file_size(partial, ec);
    if (ec || size < bytes)
      return bad(fmt::format("{} is missing or shorter than the checkpoint records ({} bytes)",
                             partial.string(), bytes));
  }

  try {
    p.world->restore(checkpoint.world);
  } catch (const std::invalid_argument& e) {
    return bad(e.what());
  }
  Checkpointing c;
  c.base = checkpoint;
  c.stop_at_step = test_stop_step();
  return execute(run, p, std::move(c), &checkpoint, staging);
}

}  // namespace ressort::cli
