#pragma once
// Damped scenes for the tests of the damped stable-step prediction (engine/README.md §6.1),
// written as scene files, and the rows of the stability study's CSV.
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "cli_fixture.hpp"

namespace ressort_cli_test {

// A chain of 20 free particles hanging from a pin, 0.1 m apart, without gravity, masses
// alternating 1 g and 1 kg (mass ratio 1e3), k = 100 N/m and c = 0.2 N·s/m: on the light masses
// c/m = 200 s⁻¹ against ω_max ≈ 450 rad/s, so damping lowers semi-implicit Euler's limit by a
// third (ζ ≈ 0.45, engine/README.md §5).
inline void write_damped_chain(const fs::path& file) {
  std::ofstream out(file);
  out << "{\"name\": \"damped_chain\", \"integrator\": \"leapfrog\", \"dt\": 0.001, "
         "\"duration\": 1.0, \"frame_rate\": 100, \"particles\": [";
  for (int i = 0; i <= 20; ++i)
    out << (i ? ", " : "") << "{\"position\": [0, " << -0.1 * i
        << ", 0], \"mass\": " << (i % 2 ? 0.001 : 1.0) << "}";
  out << "], \"pins\": [0], \"springs\": [";
  for (int i = 0; i < 20; ++i)
    out << (i ? ", " : "") << "{\"particles\": [" << i << ", " << i + 1
        << "], \"stiffness\": 100, \"damping\": 0.2}";
  out << "]}\n";
}

// The 10×10 cloth grid of compare/scenes/extreme/cloth_grid_at_rest.json (0.5 m square, 2 g
// particles, structural, shear and bending springs of k = 100 N/m, two corners pinned), with
// c = 0.1 N·s/m on every spring: c/m = 50 s⁻¹ per spring against ω_max ≈ 690 rad/s
// (3.097 √(k/m), engine/README.md §6).
inline void write_damped_cloth(const fs::path& file) {
  const int n = 10;
  const double d = 0.5 / (n - 1);
  std::ofstream out(file);
  out << "{\"name\": \"damped_cloth\", \"integrator\": \"leapfrog\", \"dt\": 0.001, "
         "\"duration\": 1.0, \"frame_rate\": 100, \"particles\": [";
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      out << (r || c ? ", " : "") << "{\"position\": [" << c * d << ", 0, " << r * d
          << "], \"mass\": 0.002}";
  out << "], \"pins\": [0, " << n - 1 << "], \"springs\": [";
  bool first = true;
  const auto spring = [&](int a, int b) {
    out << (first ? "" : ", ") << "{\"particles\": [" << a << ", " << b
        << "], \"stiffness\": 100, \"damping\": 0.1}";
    first = false;
  };
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int i = r * n + c;
      if (c + 1 < n) spring(i, i + 1);
      if (r + 1 < n) spring(i, i + n);
      if (r + 1 < n && c + 1 < n) spring(i, i + n + 1);
      if (r + 1 < n && c > 0) spring(i, i + n - 1);
      if (c + 2 < n) spring(i, i + 2);
      if (r + 2 < n) spring(i, i + 2 * n);
    }
  }
  out << "]}\n";
}

// One row of stability.csv (scene,integrator,omega_max,dt_undamped,dt_predicted,dt_measured,
// dt_unstable,ratio,note); a missing number is NaN.
struct StudyRow {
  double undamped = NAN, predicted = NAN, measured = NAN, unstable = NAN;
  std::string note;
};

inline std::map<std::string, StudyRow> read_stability(const fs::path& csv) {
  const auto number = [](const std::string& f) { return f.empty() ? NAN : std::stod(f); };
  std::map<std::string, StudyRow> rows;
  const std::vector<std::string> lines = read_lines(csv);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    rows[f.at(1)] = {number(f.at(3)), number(f.at(4)), number(f.at(5)), number(f.at(6)),
                     f.size() > 8 ? f.at(8) : ""};
  }
  return rows;
}

}  // namespace ressort_cli_test
