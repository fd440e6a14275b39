#include "ressort/compare/sweep_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ressort/compare/gnuplot.hpp"
#include "ressort/compare/machine.hpp"
#include "ressort/compare/output_file.hpp"
#include "text.hpp"

namespace ressort::compare {

namespace fs = std::filesystem;

namespace {

std::string g17(double v) { return detail::format("%.17g", v); }
std::string optional_g17(const std::optional<double>& v) { return v ? g17(*v) : ""; }

/// A JSON string literal.
std::string json(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += detail::format("\\u%04x", c);
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

/// A JSON number; never NaN or Inf (null instead: JSON has neither).
std::string json(double v) { return std::isfinite(v) ? g17(v) : "null"; }

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string machine_json() {
  const MachineInfo m = machine_info();
  return detail::format(
      "  \"machine\": {\"cpu\": %s, \"hardware_threads\": %u, \"os\": %s},\n"
      "  \"build\": {\"compiler\": %s, \"build_type\": %s, \"flags\": %s, \"commit\": %s, "
      "\"bullet\": %s, \"eigen\": %s},\n",
      json(m.cpu).c_str(), m.hardware_threads, json(m.os).c_str(), json(m.compiler).c_str(),
      json(m.build_type).c_str(), json(m.flags).c_str(), json(m.commit).c_str(),
      json(m.bullet).c_str(), json(m.eigen).c_str());
}

std::string run_info_json(const Sweep& s, const SweepProvenance& p) {
  std::string runs;
  for (const std::string& r : p.runs) runs += (runs.empty() ? "" : ", ") + json(r);
  std::string out = "{\n";
  out += "  \"command\": " + json(p.command) + ",\n";
  out += "  \"date_utc\": " + json(utc_now()) + ",\n";
  out += detail::format("  \"shard\": \"%d/%d\",\n", s.shard, s.shards);
  out += machine_json();
  if (p.merged.empty()) {
    out += detail::format(
        "  \"scene\": {\"name\": %s, \"file\": %s, \"duration_s\": %s, \"frames\": %zu},\n",
        json(s.scene).c_str(), json(p.scene.string()).c_str(), json(s.duration).c_str(), s.frames);
    out += detail::format(
        "  \"sweep\": {\"integrators\": [%s], \"dt_max_s\": %s, \"halvings\": %d, \"repeats\": "
        "%d, \"threads\": %d, \"reference_tolerance\": %s},\n",
        runs.c_str(), json(s.dt_max).c_str(), s.halvings, s.repeats, s.threads,
        json(p.reference_tolerance).c_str());
    out += detail::format(
        "  \"reference\": {\"kind\": %s, \"description\": %s, \"dt_s\": %s, \"error_bound\": "
        "%s},\n",
        json(reference_kind_name(s.reference.kind)).c_str(), json(s.reference.description).c_str(),
        json(s.reference.dt).c_str(), json(s.reference.error_bound).c_str());
    out +=
        "  \"timing\": \"wall_s is the median of the repeats after a warm-up run, simulation "
        "only (stepping; no sampling or checks); runs in parallel with --threads > 1 share "
        "the machine\",\n";
  } else {
    out += "  \"merged_from\": [\n";
    for (std::size_t i = 0; i < p.merged.size(); ++i) {
      out += "    {\"dir\": " + json(p.merged_dirs[i].string()) + ", \"run_info\": " + p.merged[i] +
             "}" + (i + 1 < p.merged.size() ? ",\n" : "\n");
    }
    out += "  ],\n";
  }
  if (!s.stopped.empty()) out += "  \"stopped\": " + json("stopped early " + s.stopped) + ",\n";
  out += "  \"elapsed_s\": " + json(p.elapsed_s) + "\n}\n";
  return out;
}

std::string orders_csv(const std::string& scene, const std::vector<ConvergenceOrder>& orders) {
  std::string out = std::string(kOrdersHeader) + "\n";
  for (const ConvergenceOrder& o : orders) {
    // The note is free text: quoted (RFC 4180), as stability.csv's.
    out += detail::format("%s,%s,%d,%s,%s,%d,%s,%s,\"%s\"\n", scene.c_str(), o.integrator.c_str(),
                          o.theory, optional_g17(o.order_final).c_str(),
                          optional_g17(o.order_max).c_str(), o.halvings,
                          o.order_max ? g17(o.dt_min).c_str() : "",
                          o.order_max ? g17(o.dt_max).c_str() : "", o.note.c_str());
  }
  return out;
}

/// Why a point that is not measured is left out of the plot, in a few words.
const char* unplotted_reason(SweepStatus status) {
  switch (status) {
    case SweepStatus::ok:
      return "no reference";  // finished, but there is nothing to score it against
    case SweepStatus::below_reference_accuracy:
      return "below reference accuracy";
    case SweepStatus::round_off:
      return "round-off";
    case SweepStatus::unstable:
      break;
  }
  return "unstable";
}

/// One line per scheme with points left out of the plot: which steps, and why.
std::vector<std::string> unplotted_lines(const std::vector<SweepPoint>& points) {
  std::vector<std::string> names;
  for (const SweepPoint& p : points)
    if (std::find(names.begin(), names.end(), p.integrator) == names.end())
      names.push_back(p.integrator);
  std::vector<std::string> lines;
  for (const std::string& name : names) {
    std::map<std::string, std::string> reasons;  // reason -> steps
    std::vector<std::string> order;
    for (const SweepPoint& p : points) {
      if (p.integrator != name || is_measured(p)) continue;
      std::string reason = unplotted_reason(p.status);
      if (!reasons.count(reason)) order.push_back(reason);
      std::string& steps = reasons[reason];
      steps += (steps.empty() ? "" : ", ") + detail::format("%.3g", p.dt);
    }
    if (order.empty()) continue;
    std::string line = name + ":";
    for (std::size_t i = 0; i < order.size(); ++i)
      line += (i ? "; " : " ") + order[i] + " at dt = " + reasons[order[i]] + " s";
    lines.push_back(line);
  }
  return lines;
}

/// The plotted points, one block per scheme (gnuplot's index), columns err_final err_max wall_s
/// dt. Returns the schemes that have a block, in order.
std::vector<std::string> plot_data(const std::vector<SweepPoint>& points, std::string& data) {
  std::vector<std::string> names;
  for (const SweepPoint& p : points)
    if (is_measured(p) && std::find(names.begin(), names.end(), p.integrator) == names.end())
      names.push_back(p.integrator);
  for (const std::string& name : names) {
    data += "# " + name + "\n";
    for (const SweepPoint& p : points) {
      if (p.integrator != name || !is_measured(p)) continue;
      // A zero final error (a frame that matches exactly) has no logarithm: gnuplot skips it.
      data += detail::format("%.17g %.17g %.17g %.17g\n", *p.err_final, *p.err_max, p.wall_s, p.dt);
    }
    data += "\n\n";
  }
  return names;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

std::string work_precision_csv(const std::vector<SweepPoint>& points) {
  std::string out = std::string(kWorkPrecisionHeader) + "\n";
  for (const SweepPoint& p : points) {
    out += detail::format("%s,%s,%s,%lld,%s,%s,%s,%s,%s,%s\n", p.scene.c_str(),
                          p.integrator.c_str(), g17(p.dt).c_str(), static_cast<long long>(p.steps),
                          p.force_evals ? std::to_string(*p.force_evals).c_str() : "",
                          detail::format("%.6g", p.wall_s).c_str(),
                          optional_g17(p.err_final).c_str(), optional_g17(p.err_max).c_str(),
                          optional_g17(p.energy_drift).c_str(), sweep_status_text(p).c_str());
  }
  return out;
}

std::vector<SweepPoint> read_work_precision_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw std::invalid_argument(file.string() +
                                ": cannot read it (is this a sweep's output "
                                "directory, or a finished shard?)");
  std::string line;
  if (!std::getline(in, line) || line != kWorkPrecisionHeader)
    throw std::invalid_argument(file.string() +
                                ":1: not a work_precision.csv (expected the "
                                "header \"" +
                                std::string(kWorkPrecisionHeader) + "\")");
  std::vector<SweepPoint> points;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> f = split(line, ',');
    const auto bad = [&](const std::string& what) {
      return std::invalid_argument(
          detail::format("%s:%d: %s", file.string().c_str(), number, what.c_str()));
    };
    if (f.size() != 10) throw bad(detail::format("expected 10 fields, found %zu", f.size()));
    const auto number_of = [&](const std::string& s, const char* column) {
      try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
        return v;
      } catch (const std::exception&) {
        throw bad(detail::format("column %s: \"%s\" is not a finite number", column, s.c_str()));
      }
    };
    const auto optional_number = [&](const std::string& s, const char* column) {
      return s.empty() ? std::optional<double>{} : std::optional<double>{number_of(s, column)};
    };
    SweepPoint p;
    p.scene = f[0];
    p.integrator = f[1];
    p.dt = number_of(f[2], "dt");
    p.steps = static_cast<std::int64_t>(number_of(f[3], "steps"));
    if (!f[4].empty()) p.force_evals = static_cast<std::int64_t>(number_of(f[4], "force_evals"));
    p.wall_s = number_of(f[5], "wall_s");
    p.err_final = optional_number(f[6], "err_final");
    p.err_max = optional_number(f[7], "err_max");
    p.energy_drift = optional_number(f[8], "energy_drift");
    if (f[9].empty()) throw bad("empty status");
    if (!parse_sweep_status(f[9], p)) throw bad("unknown status \"" + f[9] + "\"");
    points.push_back(std::move(p));
  }
  return points;
}

SweepFiles write_sweep(const Sweep& sweep, const SweepProvenance& provenance, const fs::path& dir,
                       const fs::path& plots_dir) {
  fs::create_directories(dir);
  SweepFiles files;
  files.csv = dir / "work_precision.csv";
  files.run_info = dir / "run_info.json";
  write_file_atomically(files.csv, work_precision_csv(sweep.points));
  const bool whole = sweep.shards == 1;
  if (whole) {
    files.orders = dir / "orders.csv";
    files.measured_orders = convergence_orders(sweep.points);
    write_file_atomically(files.orders, orders_csv(sweep.scene, files.measured_orders));
    files.unplotted = unplotted_lines(sweep.points);

    std::string data;
    const std::vector<std::string> series = plot_data(sweep.points, data);
    std::string names;
    for (const std::string& s : series) names += (names.empty() ? "" : " ") + s;
    if (series.empty()) {
      files.warnings.push_back("plot skipped: no point was measured (see the status column)");
    } else if (!have_gnuplot()) {
      files.warnings.push_back(
          "plot skipped: gnuplot not found (tools/setup installs gnuplot-nox)");
    } else {
      const fs::path data_file = dir / ".work_precision_plot.dat";
      write_file_atomically(data_file, data);
      std::vector<std::pair<std::string, std::string>> strings = {
          {"datafile", fs::absolute(data_file).string()},
          {"series", names},
          {"plottitle",
           detail::format("%s: work-precision, h = %.4g s / 2^k, k = 0..%d, T = %g s",
                          sweep.scene.c_str(), sweep.dt_max, sweep.halvings, sweep.duration)}};
      const int shown = static_cast<int>(std::min<std::size_t>(files.unplotted.size(), 10));
      for (int i = 0; i < shown; ++i)
        strings.emplace_back(detail::format("note%d", i + 1),
                             files.unplotted[static_cast<std::size_t>(i)]);
      for (const char* format : {"png", "svg"}) {
        const fs::path out = dir / (std::string("work_precision.") + format);
        auto with_output = strings;
        with_output.emplace_back("outfile", fs::absolute(out).string());
        with_output.emplace_back("format", format);
        const std::string error =
            run_gnuplot(dir, plots_dir / "work_precision.gp", with_output, {{"notes", shown}});
        if (error.empty() && fs::exists(out)) {
          files.plots.push_back(out);
        } else {
          files.warnings.push_back(error.empty() ? "gnuplot made no " + out.string() : error);
        }
      }
      std::error_code ec;
      fs::remove(data_file, ec);
    }
  }
  write_file_atomically(files.run_info, run_info_json(sweep, provenance));
  return files;
}

Sweep merge_sweeps(const std::vector<fs::path>& dirs, SweepProvenance& provenance) {
  if (dirs.empty()) throw std::invalid_argument("--merge: no shard directory given");
  struct Shard {
    fs::path dir;
    int index = 0, count = 0;
    std::string run_info;
    double duration = 0.0;
    std::vector<SweepPoint> points;
  };
  std::vector<Shard> shards;
  for (const fs::path& dir : dirs) {
    Shard s;
    s.dir = dir;
    const fs::path info = dir / "run_info.json";
    std::ifstream in(info);
    if (!in)
      throw std::invalid_argument(info.string() +
                                  ": cannot read it (not a finished shard of "
                                  "ressort sweep --shard I/N?)");
    std::ostringstream text;
    text << in.rdbuf();
    s.run_info = text.str();
    while (!s.run_info.empty() && (s.run_info.back() == '\n' || s.run_info.back() == ' '))
      s.run_info.pop_back();
    // The "shard" line is written by write_sweep() in exactly this form.
    const std::string key = "\"shard\": \"";
    const std::size_t at = s.run_info.find(key);
    if (at == std::string::npos ||
        std::sscanf(s.run_info.c_str() + at + key.size(), "%d/%d", &s.index, &s.count) != 2)
      throw std::invalid_argument(info.string() + ": no \"shard\": \"I/N\" entry");
    // A shard stopped early lacks points that a count per shard cannot always tell.
    if (s.run_info.find("\n  \"stopped\": ") != std::string::npos)
      throw std::invalid_argument(
          detail::format("%s: shard %d/%d was stopped early (SIGINT or SIGTERM; its run_info.json "
                         "says \"stopped\"): run it again before merging",
                         dir.string().c_str(), s.index, s.count));
    const std::string duration_key = "\"duration_s\": ";
    if (const std::size_t d = s.run_info.find(duration_key); d != std::string::npos)
      s.duration = std::strtod(s.run_info.c_str() + d + duration_key.size(), nullptr);
    s.points = read_work_precision_csv(dir / "work_precision.csv");
    shards.push_back(std::move(s));
  }
  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.index < b.index; });
  const int n = shards.front().count;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Shard& s = shards[i];
    if (s.count != n)
      throw std::invalid_argument(detail::format(
          "%s: shard %d/%d does not belong with shard %d/%d of %s", s.dir.string().c_str(), s.index,
          s.count, shards.front().index, n, shards.front().dir.string().c_str()));
    if (s.index != static_cast<int>(i) + 1)
      throw std::invalid_argument(detail::format(
          "--merge: shard %d/%d is %s (give every shard 1..%d once)", static_cast<int>(i) + 1, n,
          s.index == static_cast<int>(i) ? ("given twice: " + s.dir.string()).c_str() : "missing",
          n));
  }
  if (static_cast<int>(shards.size()) != n)
    throw std::invalid_argument(
        detail::format("--merge: %zu shard(s) given, the sweep has %d", shards.size(), n));

  // Shard I holds jobs I − 1, I − 1 + N, …: each has its share of the total, or one was cut
  // short.
  std::size_t total = 0;
  for (const Shard& s : shards) total += s.points.size();
  std::vector<SweepPoint> points(total);
  for (const Shard& s : shards) {
    const std::size_t first = static_cast<std::size_t>(s.index - 1);
    const std::size_t expected = total > first ? (total - first + static_cast<std::size_t>(n) - 1) /
                                                     static_cast<std::size_t>(n)
                                               : 0;
    if (s.points.size() != expected)
      throw std::invalid_argument(detail::format(
          "%s: shard %d/%d has %zu runs, expected %zu of the %zu in all (an incomplete shard)",
          s.dir.string().c_str(), s.index, n, s.points.size(), expected, total));
    for (std::size_t r = 0; r < s.points.size(); ++r) {
      if (s.points[r].scene != shards.front().points.front().scene)
        throw std::invalid_argument(detail::format(
            "%s: scene \"%s\" is not the scene \"%s\" of shard 1", s.dir.string().c_str(),
            s.points[r].scene.c_str(), shards.front().points.front().scene.c_str()));
      points[first + r * static_cast<std::size_t>(n)] = s.points[r];
    }
  }
  Sweep sweep;
  sweep.scene = points.empty() ? "" : points.front().scene;
  sweep.duration = shards.front().duration;
  for (const SweepPoint& p : points) sweep.dt_max = std::max(sweep.dt_max, p.dt);
  double dt_min = sweep.dt_max;
  for (const SweepPoint& p : points) dt_min = std::min(dt_min, p.dt);
  sweep.halvings =
      dt_min > 0.0 ? static_cast<int>(std::lround(std::log2(sweep.dt_max / dt_min))) : 0;
  sweep.points = std::move(points);
  for (const Shard& s : shards) {
    provenance.merged.push_back(s.run_info);
    provenance.merged_dirs.push_back(s.dir);
  }
  return sweep;
}

}  // namespace ressort::compare
