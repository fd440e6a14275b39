#include "ressort/compare/report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "ressort/compare/gnuplot.hpp"
#include "ressort/compare/intersections.hpp"
#include "ressort/compare/machine.hpp"
#include "ressort/compare/output_file.hpp"
#include "text.hpp"

namespace ressort::compare {

namespace fs = std::filesystem;

namespace {

/// One CSV line. No field needs quoting: run ids, names and status codes have no comma.
std::string csv_row(std::initializer_list<std::string> fields) {
  std::string line;
  for (const std::string& f : fields) {
    if (!line.empty()) line += ',';
    line += f;
  }
  return line + "\n";
}

std::string g17(double v) { return detail::format("%.17g", v); }

/// An error column: empty when the error is not known (no reference), never "nan".
std::string error_field(double v) { return std::isfinite(v) ? g17(v) : ""; }

/// A number for the tables: 3 significant digits, "—" when not a number.
std::string sci(double v) { return std::isfinite(v) ? detail::format("%.3g", v) : "—"; }

/// Time per step for the tables, in the unit that reads best.
std::string per_step(double seconds) {
  if (!std::isfinite(seconds)) return "—";
  if (seconds < 1e-3) return detail::format("%.3g µs", 1e6 * seconds);
  return detail::format("%.3g ms", 1e3 * seconds);
}

const RunResult* find_run(const Comparison& c, std::string_view id) {
  for (const RunResult& r : c.runs)
    if (r.spec.id() == id) return &r;
  return nullptr;
}

std::string reference_engine(const Comparison& c) {
  return c.reference.kind == ReferenceKind::analytic ? "analytic" : "ressort";
}
std::string reference_scheme(const Comparison& c) {
  return c.reference.kind == ReferenceKind::analytic ? "exact" : "rk4";
}

std::string frames_csv(const Comparison& c) {
  std::string out = std::string(kFramesHeader) + "\n";
  const auto rows = [&](const std::string& run, const std::string& engine,
                        const std::string& scheme, const std::vector<FrameMetrics>& frames) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const FrameMetrics& m = frames[f];
      out += csv_row({run, engine, scheme, std::to_string(f), g17(m.t), error_field(m.rms_error),
                      error_field(m.max_error), g17(m.com.x()), g17(m.com.y()), g17(m.com.z()),
                      g17(m.energy)});
    }
  };
  rows("reference", reference_engine(c), reference_scheme(c), c.reference_metrics);
  for (const RunResult& r : c.runs)
    rows(r.spec.id(), r.spec.engine_name(), r.spec.scheme_name(), r.metrics);
  return out;
}

std::string summary_csv(const Comparison& c) {
  std::string out = std::string(kSummaryHeader) + "\n";
  for (const RunResult& r : c.runs) {
    out += csv_row({r.spec.id(), r.spec.engine_name(), r.spec.scheme_name(), g17(r.dt),
                    std::to_string(r.steps), g17(r.wall_s_per_step), error_field(r.final_rms_error),
                    error_field(r.max_rms_error), run_status_name(r.status)});
  }
  return out;
}

std::string tracked_csv(const Comparison& c) {
  std::string out = std::string(kTrackedHeader) + "\n";
  const auto rows = [&](const std::string& run, const std::vector<FrameMetrics>& frames) {
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const FrameMetrics& m = frames[f];
      out += csv_row({run, std::to_string(f), g17(m.t), std::to_string(c.norm.tracked),
                      g17(m.tracked.x()), g17(m.tracked.y()), g17(m.tracked.z())});
    }
  };
  rows("reference", c.reference_metrics);
  for (const RunResult& r : c.runs) rows(r.spec.id(), r.metrics);
  return out;
}

std::string contacts_csv(const Comparison& c) {
  std::string out = std::string(kContactsHeader) + "\n";
  for (const RunResult& r : c.runs)
    for (std::size_t f = 0; f < r.intersections.size(); ++f)
      out += csv_row({r.spec.id(), std::to_string(f), g17(r.trajectory.t[f]),
                      std::to_string(r.intersections[f])});
  return out;
}

/// The section of report.md on the bodies' contacts: per run, how many drawn triangle pairs
/// intersect (the independent count, compare/README.md §14), where each body ends, and the time
/// per step.
std::string contacts_section(const Comparison& c) {
  std::ostringstream md;
  md << "## Bodies in contact\n\n";
  md << "Intersecting pairs of the bodies' drawn triangles (between bodies, and within a body "
        "for pairs that share no vertex), counted at every sampled frame by exact predicates "
        "(CGAL), the same test for both engines; then each body's centre-of-mass height at "
        "the last sampled frame, m.\n\n";
  md << "| run | frames with an intersection | most pairs in a frame | pairs at the last frame";
  for (const std::string& b : c.colliding_bodies) md << " | height of " << b;
  md << " | time per step | status |\n|---|---|---|---";
  for (std::size_t b = 0; b < c.colliding_bodies.size(); ++b) md << "|---";
  md << "|---|---|\n";
  for (const RunResult& r : c.runs) {
    const IntersectionSummary n = summarize(r.intersections);
    md << "| " << r.spec.id() << " | " << n.frames_with << " of " << n.frames << " | " << n.most
       << " | " << n.last;
    for (std::size_t b = 0; b < c.colliding_bodies.size(); ++b)
      md << " | "
         << (b < r.final_heights.size() ? detail::format("%.4g", r.final_heights[b]) : "—");
    md << " | " << per_step(r.wall_s_per_step) << " | " << run_status_name(r.status) << " |\n";
  }
  md << "\nA failed run is counted up to its last sampled frame.\n\n";
  return md.str();
}

/// The frames.csv column and name of the "up" axis: the axis most aligned with gravity (y when
/// the scene has none).
std::pair<int, std::string> up_axis(const Eigen::Vector3d& gravity) {
  int axis = 1;
  if (gravity.norm() > 0.0) gravity.cwiseAbs().maxCoeff(&axis);
  return {8 + axis, std::string(1, "xyz"[axis])};
}

}  // namespace

std::vector<Agreement> agreements(const Comparison& c) {
  struct Pair {
    std::string a, b, what;
  };
  const std::vector<Pair> pairs = {
      {"ressort:implicit-euler-predicted", "bullet:deformable-implicit",
       "the same equation: backward Euler, one Newton step linearized at x + h v"},
      {"ressort:implicit-euler", "bullet:deformable-implicit",
       "Baraff–Witkin (linearized at x) against Bullet's linearization at x + h v"},
      {"ressort:semi-implicit-euler", "bullet:deformable-explicit",
       "symplectic Euler in both (Bullet solves spring damping implicitly)"},
  };
  std::vector<Agreement> out;
  for (const Pair& p : pairs) {
    const RunResult* a = find_run(c, p.a);
    const RunResult* b = find_run(c, p.b);
    if (a == nullptr || b == nullptr) continue;
    Agreement g{p.a, p.b, p.what, 0.0, 0.0, 0};
    g.frames = std::min(a->trajectory.x.size(), b->trajectory.x.size());
    for (std::size_t f = 0; f < g.frames; ++f) {
      const double d = rms_distance(c.norm, a->trajectory.x[f], b->trajectory.x[f]);
      g.max_distance = std::max(g.max_distance, d);
      g.final_distance = d;
    }
    out.push_back(g);
  }
  return out;
}

ReportFiles write_report(const Comparison& c, const fs::path& dir, const fs::path& plots_dir) {
  fs::create_directories(dir);
  ReportFiles files;
  files.frames = dir / "frames.csv";
  files.summary = dir / "summary.csv";
  files.tracked = dir / "tracked.csv";
  files.report = dir / "report.md";
  write_file_atomically(files.frames, frames_csv(c));
  write_file_atomically(files.summary, summary_csv(c));
  write_file_atomically(files.tracked, tracked_csv(c));
  if (!c.colliding_bodies.empty()) {
    files.contacts = dir / "contacts.csv";
    write_file_atomically(files.contacts, contacts_csv(c));
  }

  // Plots.
  const bool measured = c.reference.kind != ReferenceKind::none;
  std::string runs = measured ? "reference" : "", error_runs;
  for (const RunResult& r : c.runs) {
    const std::string id = r.spec.id();
    if (!runs.empty()) runs.append(" ");
    runs.append(id);
    if (!error_runs.empty()) error_runs.append(" ");
    error_runs.append(id);
  }
  std::vector<std::pair<std::string, std::string>> plot_list;  // file, caption
  const auto [com_column, axis_name] = up_axis(c.gravity);
  if (!have_gnuplot()) {
    files.warnings.push_back("plots skipped: gnuplot not found (tools/setup installs gnuplot-nox)");
  } else {
    const std::string title = c.scene + ", h = " + detail::format("%.6g", c.dt) + " s";
    struct Plot {
      const char* script;
      const char* png;
      std::string runs, title, caption;
    };
    const std::vector<Plot> plots = {
        {"error_vs_time.gp", "error.png", error_runs,
         "RMS position error / bounding-box diagonal, " + title,
         "Error against the reference, per run"},
        {"com_height.gp", "com_height.png", runs, "centre-of-mass " + axis_name + ", " + title,
         "Centre-of-mass height against time"},
        {"energy.gp", "energy.png", runs, "total energy, " + title, "Total energy against time"},
    };
    for (const Plot& p : plots) {
      if (p.runs.empty() || (!measured && p.png == std::string("error.png"))) continue;
      const fs::path png = dir / p.png;
      const std::string error = run_gnuplot(dir, plots_dir / p.script,
                                            {{"datafile", fs::absolute(files.frames).string()},
                                             {"outfile", fs::absolute(png).string()},
                                             {"runs", p.runs},
                                             {"plottitle", p.title},
                                             {"axisname", axis_name}},
                                            {{"comcol", com_column}});
      if (error.empty() && fs::exists(png)) {
        files.plots.push_back(png);
        plot_list.emplace_back(p.png, p.caption);
      } else {
        files.warnings.push_back(error.empty() ? std::string("gnuplot made no ") + p.png : error);
      }
    }
  }

  // report.md
  std::ostringstream md;
  md << "# Comparison: " << c.scene << "\n\n";
  md << detail::format(
      "Scene `%s`: %d particles, %d springs; every run steps h = %.6g s for %.6g s (%lld steps) "
      "and is sampled at %zu frames (%g per simulated second).\n\n",
      c.source.string().c_str(), c.particles, c.springs, c.dt, c.duration,
      static_cast<long long>(std::llround(c.duration / c.dt)), c.frame_steps.size(), c.frame_rate);
  if (!c.stopped.empty()) {
    md << "**Stopped early**, " << c.stopped
       << " (asked to stop: SIGINT or SIGTERM). The runs below are complete up to their last "
          "frame; an interrupted run is counted up to there";
    if (!c.not_run.empty()) {
      md << "; not run:";
      for (const RunSpec& r : c.not_run) md << " " << r.id();
    }
    md << ".\n\n";
  }
  md << "**Reference** (" << reference_kind_name(c.reference.kind)
     << "): " << c.reference.description << ".\n\n";
  md << detail::format(
      "Errors are position errors against the reference over the %zu free particles, divided by "
      "the diagonal of the initial bounding box D = %.6g m: RMS over particles per frame, then "
      "the last frame (final) and the largest over frames (max). The tracked particle "
      "(tracked.csv) is particle %d, the one that moves farthest in the reference.\n\n",
      c.norm.particles.size(), c.norm.diagonal, c.norm.tracked);

  md << "## Results\n\n";
  md << "| run | engine | scheme | final RMS error / D | max RMS error / D | time per step | "
        "steps | status |\n|---|---|---|---|---|---|---|---|\n";
  const RunResult* most_accurate = nullptr;
  const RunResult* fastest = nullptr;
  for (const RunResult& r : c.runs) {
    const bool qualitative = r.spec.engine == Engine::bullet && is_qualitative(r.spec.bullet);
    // An interrupted run's errors are those of its frames; a failed run's are not reported.
    const bool ok = r.status == RunStatus::ok || r.status == RunStatus::interrupted;
    md << "| " << r.spec.id() << " | " << r.spec.engine_name() << " | " << r.spec.scheme_name()
       << (qualitative ? " (qualitative)" : "") << " | "
       << (ok ? sci(r.final_rms_error) : "— (failed)") << " | "
       << (ok ? sci(r.max_rms_error) : "— (failed)") << " | " << per_step(r.wall_s_per_step)
       << " (×" << r.wall_s_per_step_repeats.size() << ")"
       << " | " << r.steps << " of " << r.planned_steps << " | " << run_status_name(r.status)
       << " |\n";
    if (r.status != RunStatus::ok || qualitative) continue;
    if (!most_accurate || r.max_rms_error < most_accurate->max_rms_error) most_accurate = &r;
    if (!fastest || r.wall_s_per_step < fastest->wall_s_per_step) fastest = &r;
  }
  md << "\n";
  if (most_accurate && measured) {
    md << "Most accurate run that finished (smallest max RMS error): **" << most_accurate->spec.id()
       << "** (" << sci(most_accurate->max_rms_error) << "). Fastest: **" << fastest->spec.id()
       << "** (" << per_step(fastest->wall_s_per_step)
       << " per step). The classic world is left out of both: its stiffness has no physical "
          "unit.\n\n";
  }
  md << "Time per step: the median of the repeats counted in the table (×n), at most " << c.repeats
     << ": the first is the recorded run with each step timed alone (sampling "
        "and the failure checks excluded), the others re-run the same steps with nothing else; "
        "repeats stop once a run's stepping has taken "
     << detail::format("%g", c.timing_budget) << " s. Measured on " << machine_info().cpu << " ("
     << std::thread::hardware_concurrency() << " hardware threads; "
     << (c.threads == 1 ? std::string("every run single-threaded")
                        : detail::format("ressort's force pass on %d threads, Bullet's runs "
                                         "single-threaded",
                                         c.threads))
     << "), compiler " << __VERSION__ << ".\n\n";
  for (const RunResult& r : c.runs)
    if (!r.solver.empty()) md << "- " << r.spec.id() << ": " << r.solver << "\n";
  md << "\n";

  if (!c.colliding_bodies.empty()) md << contacts_section(c);

  const std::vector<Agreement> pairs = agreements(c);
  if (!pairs.empty()) {
    md << "## ressort and Bullet on the same network\n\n";
    md << "RMS distance between the two runs' positions, / D.\n\n";
    md << "| runs | what they compare | max over frames | final | frames "
          "|\n|---|---|---|---|---|\n";
    for (const Agreement& g : pairs) {
      const bool compared = g.frames > 1;
      md << "| " << g.a << " vs " << g.b << " | " << g.what << " | "
         << (compared ? sci(g.max_distance) : "— (a run failed)") << " | "
         << (compared ? sci(g.final_distance) : "—") << " | " << g.frames << " |\n";
    }
    md << "\n";
  }

  md << "## What Bullet cannot represent in this scene\n\n";
  if (c.mappings.empty()) md << "No Bullet run.\n\n";
  for (const BulletMapping& m : c.mappings) {
    md << "**" << bullet_mode_name(m.mode) << "**";
    if (m.limitations.empty()) {
      md << ": nothing; the network is mapped exactly.\n";
    } else {
      md << ":\n";
      for (const std::string& l : m.limitations) md << "- " << l << "\n";
    }
    for (const std::string& n : m.notes) md << "- note: " << n << "\n";
    md << "\n";
  }
  if (c.classic) md << "Classic world calibration: " << c.classic->description << ".\n\n";

  bool any_failure = false;
  const auto failed = [](const RunResult& r) {
    return r.status != RunStatus::ok && r.status != RunStatus::interrupted;
  };
  for (const RunResult& r : c.runs) any_failure = any_failure || failed(r);
  if (any_failure) {
    md << "## Failures\n\n";
    for (const RunResult& r : c.runs) {
      if (!failed(r)) continue;
      md << "- " << r.spec.id() << ": " << run_status_name(r.status) << ": " << r.message << "\n";
    }
    md << "\nA Bullet run is stopped at the first step whose state is not finite, whose "
          "bounding box has grown past 10 times its initial size, or whose energy rose past "
          "the bound of ressort's guard: Bullet clamps velocities silently, so its blow-ups "
          "stay finite and must be caught this way.\n\n";
  }

  md << "## Plots\n\n";
  for (const auto& [png, caption] : plot_list) md << "![" << caption << "](" << png << ")\n\n";
  for (const std::string& w : files.warnings) md << "- " << w << "\n";
  md << "\nData: frames.csv (per frame), summary.csv (per run), tracked.csv (tracked "
        "particle)"
     << (c.colliding_bodies.empty() ? "" : ", contacts.csv (intersecting pairs per frame)")
     << ".\n";
  write_file_atomically(files.report, md.str());
  return files;
}

}  // namespace ressort::compare
