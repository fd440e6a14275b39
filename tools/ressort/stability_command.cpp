#include "stability_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>

#include "integrator_list.hpp"
#include "partial_file.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/stability.hpp"
#include "ressort/world.hpp"
#include "run_command.hpp"

namespace ressort::cli {

namespace {

// The starting state of every trial: the scene's initial state, perturbed by a deterministic
// displacement of 1e-6 of its size on every free coordinate so that every mode starts with some
// energy (a network exactly at rest would be "stable" at any step).
State perturbed_start(const Scene& scene) {
  State start = scene.initial;
  const double size =
      std::max(1.0e-3, (start.x.rowwise().maxCoeff() - start.x.rowwise().minCoeff()).norm());
  std::uint64_t seed = 0x2545F4914F6CDD1Dull;
  for (Eigen::Index i = 0; i < start.x.cols(); ++i) {
    for (int r = 0; r < 3; ++r) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      const double unit = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
      if (!scene.model.is_pinned(static_cast<int>(i))) start.x(r, i) += 1e-6 * size * unit;
    }
  }
  return start;
}

/// Kinetic energies of a run: the largest over its first tenth and over its second half, J.
struct KineticProfile {
  bool finite = false;  // every step accepted by the guard (finite, |x| < 1e10 m)
  double early = 0.0;
  double late = 0.0;
};

// A run of `periods` periods of the fastest mode, 2π/ω_max, at step h (at most 2e5 steps: the
// smallest steps of a bisection are stable anyway for every scheme with a limit).
KineticProfile profile(const Scene& scene, Integrator integrator, double h, double omega,
                       int periods) {
  WorldSettings settings = scene.settings;
  settings.integrator = integrator;
  settings.dt = h;
  settings.guard.enabled = true;
  settings.guard.energy_factor = 0.0;  // judged from the kinetic energy instead, see stable_at
  World world(scene.model, perturbed_start(scene), settings);
  const double wanted = std::ceil(periods * 2.0 * std::numbers::pi / (omega * h));
  const auto steps = static_cast<std::int64_t>(std::min(wanted, 2e5));
  KineticProfile p;
  for (std::int64_t n = 0; n < steps; ++n) {
    if (!world.step().ok()) return p;
    const double kinetic = world.energy().kinetic;
    if (10 * n < steps) p.early = std::max(p.early, kinetic);
    if (2 * n >= steps) p.late = std::max(p.late, kinetic);
  }
  p.finite = true;
  return p;
}

// Stable means bounded: every state finite and inside |x| < 1e10 m, and the largest kinetic energy
// of the second half of the trial at most 4 times the larger of (a) the largest of its own first
// tenth and (b) the largest of a reference run — rk4 at 1/8 of its limit — over the same time.
// Kinetic energy has no arbitrary zero, unlike the potential. (a) admits bounded swings: a fixed
// bound on E/E(0) would not do, semi-implicit Euler's energy swings up to E(0)/(1 − hω/2) below
// its limit, and that swing is reached within a period. (b) admits the physical motion: a cloth
// that falls gains kinetic energy without being unstable. Just above a limit the energy grows
// geometrically, by orders of magnitude over the trial.
bool stable_at(const Scene& scene, Integrator integrator, double h, double omega, int periods,
               double reference) {
  const KineticProfile p = profile(scene, integrator, h, omega, periods);
  return p.finite && p.late <= 4.0 * std::max(p.early, reference);
}

/// One row of stability.csv.
struct Row {
  Integrator integrator;
  std::optional<double> predicted;  // s; none for a scheme without a limit
  std::optional<double> measured;   // s; the largest step found stable
  std::string note;
};

// Bisection to 1% on a bracket [lo, hi] with lo stable and hi unstable, found by factors of 4
// around `guess`.
Row measure(const Scene& scene, Integrator integrator, double omega, int periods,
            double reference) {
  Row row{integrator, stable_step(integrator, omega), std::nullopt, ""};
  const double leapfrog_limit = 2.0 / omega;
  if (row.predicted && std::isinf(*row.predicted)) {
    // Implicit Euler: no limit to find. Check the largest step of the study, 100× leapfrog's,
    // over 100 steps with the blow-up guard (finite, bounded, energy never 10× its scale above
    // the start): a trial of a few fast periods would be a step or two at such an h.
    row.predicted.reset();
    const double h = 100.0 * leapfrog_limit;
    WorldSettings settings = scene.settings;
    settings.integrator = integrator;
    settings.dt = h;
    settings.guard = GuardSettings{};
    World world(scene.model, perturbed_start(scene), settings);
    bool ok = true;
    for (int n = 0; n < 100 && ok; ++n) ok = world.step().ok();
    if (ok) {
      row.measured = h;
      row.note = "unconditionally stable: stable at 100x the leapfrog limit, the largest h tried";
    } else {
      row.note = "unstable at 100x the leapfrog limit: " + world.status().message();
    }
    return row;
  }
  const Model& model = scene.model;
  const bool damped =
      model.viscous_drag > 0.0 || std::any_of(model.springs.begin(), model.springs.end(),
                                              [](const Spring& sp) { return sp.damping > 0.0; });
  if (!row.predicted && !damped) {
    // Explicit Euler, RK2 and Taylor-2 multiply an undamped mode's energy by 1 + y² or
    // 1 + y⁴/4 every step (PHYSICS.md §2): there is no step to find, only growth too slow to see
    // at small h within a finite trial.
    row.note = "unstable at every h: undamped springs gain energy every step (PHYSICS.md §2)";
    return row;
  }
  const double guess = row.predicted.value_or(leapfrog_limit);
  double lo = guess / 4.0, hi = guess * 4.0;
  int tries = 0;
  while (!stable_at(scene, integrator, lo, omega, periods, reference) && ++tries < 6) lo /= 4.0;
  if (tries == 6) {
    row.note = fmt::format("unstable at every h tried (down to {:.3g} s)", lo);
    return row;
  }
  tries = 0;
  while (stable_at(scene, integrator, hi, omega, periods, reference) && ++tries < 6) hi *= 4.0;
  if (tries == 6) {
    row.measured = hi;
    row.note = fmt::format("stable at every h tried (up to {:.3g} s)", hi);
    return row;
  }
  while (hi / lo > 1.01) {
    const double mid = std::sqrt(lo * hi);
    (stable_at(scene, integrator, mid, omega, periods, reference) ? lo : hi) = mid;
  }
  row.measured = lo;
  if (!row.predicted) row.note = "stable only thanks to the scene's damping";
  if (row.predicted && damped) row.note = "the prediction ignores the scene's damping";
  return row;
}

std::string number(const std::optional<double>& v) { return v ? fmt::format("{:.9g}", *v) : ""; }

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
  cmd->add_option("--out", options.out, "Output directory (default: out/<scene stem>_stability)")
      ->type_name("DIR");
  return cmd;
}

int stability_command(const StabilityOptions& options) {
  std::optional<Scene> scene;
  std::vector<Integrator> integrators;
  try {
    scene = load_scene(options.scene, options.sets);
    integrators = parse_integrator_list(options.integrators);
  } catch (const std::exception& e) {
    std::cerr << "ressort: error: " << e.what() << '\n';
    return exit_bad_input;
  }
  const OmegaMax omega = estimate_omega_max(scene->model, scene->initial.x);
  if (!(omega.power_iteration > 0.0)) {
    std::cerr << "ressort: error: " << scene->source.filename().string()
              << ": the network has no stiffness (omega_max = 0): every step is stable\n";
    return exit_bad_input;
  }
  const std::filesystem::path out =
      options.out.empty()
          ? std::filesystem::path("out") / (scene->source.stem().string() + "_stability")
          : std::filesystem::path(options.out);

  // The physical motion over a trial's duration, from rk4 well inside its limit.
  const double rk4_step = 2.0 * std::sqrt(2.0) / omega.power_iteration / 8.0;
  const KineticProfile ref =
      profile(*scene, Integrator::rk4, rk4_step, omega.power_iteration, options.periods);
  const double reference = std::max(ref.early, ref.late);
  std::vector<Row> rows;
  fmt::print(
      "scene {}: omega_max = {:.6g} rad/s (power iteration, {} iterations), bound {:.6g} rad/s\n",
      scene->name, omega.power_iteration, omega.iterations, omega.bound);
  fmt::print("{:<20} {:>14} {:>14} {:>8}  {}\n", "integrator", "dt_predicted", "dt_measured",
             "ratio", "note");
  for (const Integrator integrator : integrators) {
    Row row = measure(*scene, integrator, omega.power_iteration, options.periods, reference);
    const std::string ratio =
        row.predicted && row.measured ? fmt::format("{:.4f}", *row.measured / *row.predicted) : "";
    fmt::print("{:<20} {:>14} {:>14} {:>8}  {}\n", integrator_name(integrator),
               number(row.predicted), number(row.measured), ratio, row.note);
    rows.push_back(std::move(row));
  }

  try {
    std::filesystem::create_directories(out);
    PartialFile csv(out / "stability.csv");
    csv.write("scene,integrator,omega_max,dt_predicted,dt_measured,ratio,note\n");
    for (const Row& row : rows) {
      const std::string ratio = row.predicted && row.measured
                                    ? fmt::format("{:.9g}", *row.measured / *row.predicted)
                                    : "";
      csv.write(fmt::format("{},{},{:.9g},{},{},{},\"{}\"\n", scene->name,
                            integrator_name(row.integrator), omega.power_iteration,
                            number(row.predicted), number(row.measured), ratio, row.note));
    }
    csv.commit();
  } catch (const std::exception& e) {
    std::cerr << "ressort: error: cannot write " << out.string() << ": " << e.what() << '\n';
    return exit_io_error;
  }
  fmt::print("wrote {}\n", (out / "stability.csv").string());
  return exit_ok;
}

}  // namespace ressort::cli
