// The damped stable-step prediction (engine/README.md §6.1) against the measured limit of
// `ressort stability` (compare/README.md §12), and the guard's advice on a damped jelly.
//
// Measured means: the bisected largest h at which 100 periods of the fastest mode stay bounded
// (a 1e-6 perturbation grows at most 4×); the bisection stops at 1% and reports the stable end
// (dt_measured) and the unstable one (dt_unstable, ≤ 1.01 × dt_measured).
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "damped_scenes.hpp"

namespace {

using namespace ressort_cli_test;

// The number after "key": in a JSON text, after `within` (a key) if given; NaN if absent.
double json_number(const std::string& json, const std::string& key,
                   const std::string& within = "") {
  const std::size_t start = within.empty() ? 0 : json.find("\"" + within + "\"");
  if (start == std::string::npos) return NAN;
  const std::regex pattern("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  const std::string rest = json.substr(start);
  return std::regex_search(rest, m, pattern) ? std::stod(m[1]) : NAN;
}

// The kinetic energy in the last row of a run's energy.csv (t,kinetic,potential,total), J.
double final_kinetic_energy(const fs::path& csv) {
  const std::vector<std::string> lines = read_lines(csv);
  return lines.size() < 2 ? NAN : std::stod(split(lines.back(), ',').at(1));
}

TEST_F(RunCommand, DampedPredictionIsWithinFivePercentOfTheMeasuredLimit) {
  write_damped_chain(work() / "chain.json");
  write_damped_cloth(work() / "cloth.json");
  for (const std::string& scene : {std::string("chain.json"), std::string("cloth.json"),
                                   (scenes_dir / "jelly_drop.json").string()}) {
    SCOPED_TRACE(scene);
    const Result r = ressort("stability " + quote(scene) +
                             " --integrators semi-implicit-euler,leapfrog,rk4 --out s");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = read_stability(work() / "s" / "stability.csv");
    for (const char* name : {"semi-implicit-euler", "leapfrog", "rk4"}) {
      const StudyRow& row = rows.at(name);
      ASSERT_GT(row.predicted, 0.0) << name;
      ASSERT_GT(row.measured, 0.0) << name;
      // The bound: 5%. The bisection's 1% and the predictor's 0.5% are inside it.
      EXPECT_NEAR(row.measured / row.predicted, 1.0, 0.05) << name << ": " << r.out;
      // (Never above a step found unstable: stability_prediction_scenes_test.cpp, over all
      // scenes; jelly_drop's rk4 is one of its known exceptions, as its landing lowers the limit.)
      // Damping matters in these scenes: it lowers the limits of semi-implicit Euler and
      // leapfrog (their undamped prediction is over 10% too large); rk4's moves less, either way.
      if (std::string(name) != "rk4") {
        EXPECT_GT(row.undamped, 1.1 * row.measured) << name << ": " << r.out;
      }
    }
  }
}

// jelly_drop.json with a lattice of 8³ = 512 particles (resolution 7) and its c = 2 N·s/m, over
// the whole drop (3 s, with the landing). rk4: at 0.9× its predicted step the guard lets the run
// through; at 1.1× it stops it, and its advice is the predicted step, below the one that failed.
// Semi-implicit Euler (its limit is set by the light corner particles' c/m, §6.1): at 1.1× the
// corners' growth saturates into a bounded jitter that the guard's energy check (10× the scene's
// energy scale) does not stop, so it is checked by its symptom: at 0.9× the jelly comes to rest
// (kinetic energy at 3 s: 4e-20 J measured), at 1.1× it never does (1.1 J measured).
TEST_F(RunCommand, DampedJellyRunsBelowThePredictionAndIsStoppedAbove) {
  std::string text = read_text(scenes_dir / "jelly_drop.json");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"lattice_resolution\": 5",
                                            "\"lattice_resolution\": 7"},
        {"../../meshes/models/", (scenes_dir / "../../meshes/models/").string()}}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  std::ofstream(work() / "jelly.json") << text;
  const Result info = ressort("info jelly.json --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(json_number(info.out, "particles"), 512.0);
  for (const char* name : {"rk4", "semi-implicit-euler"}) {
    SCOPED_TRACE(name);
    const double predicted = json_number(info.out, name, "dt_max");
    ASSERT_GT(predicted, 0.0) << info.out;
    const std::string integrator = std::string(" --integrator ") + name;
    const Result below =
        run("jelly.json" + integrator + " --dt " + std::to_string(0.9 * predicted) + " --out a");
    EXPECT_EQ(below.exit_code, 0) << below.err;
    EXPECT_EQ(below.err.find("unstable"), std::string::npos) << below.err;
    const double dt = 1.1 * predicted;
    const Result above =
        run("jelly.json" + integrator + " --dt " + std::to_string(dt) + " --out b");
    if (std::string(name) == "rk4") {
      EXPECT_EQ(above.exit_code, 3) << above.err;
      const std::string advice = "the largest stable step for rk4 is ";
      const std::size_t at = above.err.find(advice);
      ASSERT_NE(at, std::string::npos) << above.err;
      const double advised = std::stod(above.err.substr(at + advice.size()));
      // The world's search starts from its own ω_max estimate (500 power iterations, info's
      // 1000), so the two bisections end within the predictor's 0.5% of each other.
      EXPECT_NEAR(advised, predicted, 0.005 * predicted) << above.err;
      EXPECT_LT(advised, dt) << above.err;
    } else {
      EXPECT_EQ(above.exit_code, 0) << above.err;
      EXPECT_LT(final_kinetic_energy(work() / "a" / "energy.csv"), 1e-6);
      EXPECT_GT(final_kinetic_energy(work() / "b" / "energy.csv"), 1e-2);
    }
  }
}

}  // namespace
