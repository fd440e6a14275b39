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
#include "plots_dir.hpp"
#include "ressort/compare/gnuplot.hpp"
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

/// How far a perturbed run drifts from the unperturbed one: the largest distance over the first
/// tenth of the trial and over its second half (m; velocities count as v / ω_max).
struct GrowthProfile {
  bool finite = false;  // every step of both runs accepted by the guard (finite, |x| < 1e10 m)
  double early = 0.0;
  double late = 0.0;
};

// Two runs of `periods` periods of the fastest mode, 2π/ω_max, at step h: from the scene's
// initial state and from perturbed_start() (at most 2e5 steps: the smallest steps of a bisection
// are stable anyway for every scheme with a limit).
GrowthProfile profile(const Scene& scene, Integrator integrator, double h, double omega,
                      int periods) {
  WorldSettings settings = scene.settings;
  settings.integrator = integrator;
  settings.dt = h;
  settings.guard.enabled = true;
  settings.guard.energy_factor = 0.0;  // judged from the perturbation instead, see stable_at
  World base(scene.model, scene.initial, settings);
  World perturbed(scene.model, perturbed_start(scene), settings);
  const double wanted = std::ceil(periods * 2.0 * std::numbers::pi / (omega * h));
  const auto steps = static_cast<std::int64_t>(std::min(wanted, 2e5));
  GrowthProfile p;
  for (std::int64_t n = 0; n < steps; ++n) {
    if (!base.step().ok() || !perturbed.step().ok()) return p;
    const double d =
        std::sqrt((perturbed.state().x - base.state().x).squaredNorm() +
                  (perturbed.state().v - base.state().v).squaredNorm() / (omega * omega));
    if (10 * n < steps) p.early = std::max(p.early, d);
    if (2 * n >= steps) p.late = std::max(p.late, d);
  }
  p.finite = true;
  return p;
}

// Stable means bounded: every state finite and inside |x| < 1e10 m, and the perturbation of the
// second half of the trial at most 4 times the larger of (a) the largest of its own first tenth
// and (b) the largest of a reference pair — rk4 at 1/8 of its limit — over the same time.
// Linear stability is about perturbations (PHYSICS.md §4), so the growth of a 1e-6 perturbation
// is judged, not the energy of the motion: a scene that starts far from rest (the oscillator at
// 10% stretch) can blow up within a few steps and then saturate — the particle passes through
// its pin, where the spring force turns — which bounds its energy, while a perturbation has a
// factor 1e6 to grow before it saturates. (a) admits bounded swings: semi-implicit Euler's swing
// up to 1/(1 − hω/2) below its limit is reached within a few periods. (b) admits the physical
// sensitivity of the motion (a buckling or chaotic network separates perturbed runs without
// being unstable). Just above a limit the perturbation grows geometrically, by orders of
// magnitude over the trial.
bool stable_at(const Scene& scene, Integrator integrator, double h, double omega, int periods,
               double reference) {
  const GrowthProfile p = profile(scene, integrator, h, omega, periods);
  return p.finite && p.late <= 4.0 * std::max(p.early, reference);
}

/// One row of stability.csv.
struct Row {
  Integrator integrator;
  std::optional<double> predicted;  // s; none for a scheme without a limit
  std::optional<double> measured;   // s; the largest step found stable
  std::string note;
  std::string label;  // the note in a few words, for the plot where a number is missing
};

// Bisection to 1% on a bracket [lo, hi] with lo stable and hi unstable, found by factors of 4
// around `guess`.
Row measure(const Scene& scene, Integrator integrator, double omega, int periods,
            double reference) {
  Row row{integrator, stable_step(integrator, omega), std::nullopt, "", ""};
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
      row.label = "no limit";
    } else {
      row.note = "unstable at 100x the leapfrog limit: " + world.status().message();
      row.label = "unstable at large h";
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
    row.label = "unstable at every h";
    return row;
  }
  const double guess = row.predicted.value_or(leapfrog_limit);
  double lo = guess / 4.0, hi = guess * 4.0;
  int tries = 0;
  while (!stable_at(scene, integrator, lo, omega, periods, reference) && ++tries < 6) lo /= 4.0;
  if (tries == 6) {
    row.note = fmt::format("unstable at every h tried (down to {:.3g} s)", lo);
    row.label = "unstable at every h tried";
    return row;
  }
  tries = 0;
  while (stable_at(scene, integrator, hi, omega, periods, reference) && ++tries < 6) hi *= 4.0;
  if (tries == 6) {
    row.measured = hi;
    row.note = fmt::format("stable at every h tried (up to {:.3g} s)", hi);
    row.label = "no limit found";
    return row;
  }
  while (hi / lo > 1.01) {
    const double mid = std::sqrt(lo * hi);
    (stable_at(scene, integrator, mid, omega, periods, reference) ? lo : hi) = mid;
  }
  row.measured = lo;
  if (!row.predicted) {
    row.note = "stable only thanks to the scene's damping";
    row.label = "no prediction (damped)";
  }
  if (row.predicted && damped) row.note = "the prediction ignores the scene's damping";
  return row;
}

std::string number(const std::optional<double>& v) { return v ? fmt::format("{:.9g}", *v) : ""; }

// stability.png and stability.svg, drawn by tools/plots/stability.gp. The CSV is the result of the
// study: a plot that cannot be made is one warning line on stderr, not a failure.
void write_plots(const std::filesystem::path& out, const std::string& scene, double omega,
                 const std::vector<Row>& rows) {
  namespace fs = std::filesystem;
  // A plot left from an earlier study must not sit beside this CSV if this one fails.
  std::error_code ec;
  for (const char* name : {"stability.png", "stability.svg"}) fs::remove(out / name, ec);
  if (!compare::have_gnuplot()) {
    std::cerr << "ressort: warning: plots skipped: gnuplot not found (tools/setup installs "
                 "gnuplot-nox)\n";
    return;
  }

  // The y range in whole decades around every number (and the leapfrog limit, so that a study
  // with no number still has one), plus an empty decade at the bottom for the labels.
  double lo = 2.0 / omega, hi = lo;
  for (const Row& row : rows) {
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
    PartialFile file(data);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      file.write(fmt::format("{}\t{}\t{}\t{}\t{}\n", k, integrator_name(rows[k].integrator),
                             field(rows[k].predicted), field(rows[k].measured), rows[k].label));
    }
    file.commit();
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
    if (warning.empty()) fmt::print("wrote {}\n", plot.string());
  }
  fs::remove(data, ec);
  if (!warning.empty()) std::cerr << "ressort: warning: " << warning << '\n';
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
  const GrowthProfile ref =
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
  write_plots(out, scene->name, omega.power_iteration, rows);
  return exit_ok;
}

}  // namespace ressort::cli
