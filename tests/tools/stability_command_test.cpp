// `ressort stability`: the measured largest stable step of semi-implicit Euler, leapfrog and rk4
// against 2/ω_max and 2√2/ω_max on the oscillator, a chain and a cloth grid at rest (issue: within
// 3%); explicit Euler reported unstable at every h; implicit Euler stable at the largest h; the
// plot (stability.png, stability.svg) beside the CSV when gnuplot is on the PATH.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

/// stability.csv rows by integrator name: the fields after the scene column.
std::map<std::string, std::vector<std::string>> read_study(const fs::path& csv) {
  const std::vector<std::string> lines = read_lines(csv);
  EXPECT_EQ(lines.at(0),
            "scene,integrator,omega_max,dt_undamped,dt_predicted,dt_measured,dt_unstable,ratio,"
            "note");
  std::map<std::string, std::vector<std::string>> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<std::string> f = split(lines[k], ',');
    rows[f.at(1)] = f;
  }
  return rows;
}

void expect_study_matches_theory(const fs::path& csv) {
  const auto rows = read_study(csv);
  ASSERT_EQ(rows.size(), 10u);
  // The bisection stops at 1% and reports the stable end, so the ratio lies in [0.99, 1] when the
  // prediction is right; 3% is the bound.
  for (const char* name : {"semi-implicit-euler", "leapfrog", "stormer-verlet", "rk4"}) {
    const auto& f = rows.at(name);
    ASSERT_FALSE(f.at(7).empty()) << name;
    EXPECT_NEAR(std::stod(f.at(7)), 1.0, 0.03) << name;
    EXPECT_EQ(f.at(3), f.at(4)) << name;  // undamped: the damped prediction is §4's
  }
  for (const char* name : {"explicit-euler", "midpoint", "heun", "taylor2"}) {
    EXPECT_TRUE(rows.at(name).at(5).empty()) << name;
    EXPECT_NE(rows.at(name).at(8).find("unstable at every h"), std::string::npos) << name;
  }
  for (const char* name : {"implicit-euler", "fast-mass-spring"}) {
    EXPECT_NE(rows.at(name).at(8).find("stable at 100x the leapfrog limit"), std::string::npos)
        << name;
  }
}

// The oscillator as shipped (10% stretch) and at 1 µm from rest. The shipped one is the case
// that an energy criterion gets wrong: rk4 above its limit blows up within a few steps and
// saturates (the particle passes its pin), its energy bounded; the growth of a perturbation
// is still seen (stability_command.cpp).
TEST_F(RunCommand, StabilityOfTheOscillatorMatchesTheory) {
  for (const char* start : {"", " --set '/particles/1/position=[1.000001,0,0]'"}) {
    const Result r = ressort("stability " + quote(oscillator) + start + " --out s");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    SCOPED_TRACE(start);
    expect_study_matches_theory(work() / "s" / "stability.csv");
  }
}

TEST_F(RunCommand, StabilityOfAChainAndAClothGridAtRestMatchesTheory) {
  for (const char* name : {"chain_at_rest", "cloth_grid_at_rest"}) {
    const fs::path scene = scenes_dir / "extreme" / (std::string(name) + ".json");
    const Result r = ressort("stability " + quote(scene.string()) + " --out " + name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_study_matches_theory(work() / name / "stability.csv");
  }
}

// The plot beside the CSV, in both formats, when gnuplot is there to draw it. The hidden data and
// driver files are gone afterwards.
TEST_F(RunCommand, StabilityPlotsThePngAndSvg) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not on the PATH (tools/setup installs gnuplot-nox)";
  const Result r = ressort("stability " + quote(oscillator) + " --out s");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const fs::path dir = work() / "s";
  EXPECT_NE(r.out.find("wrote " + (fs::path("s") / "stability.png").string() + "\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("wrote " + (fs::path("s") / "stability.svg").string() + "\n"),
            std::string::npos)
      << r.out;
  const std::string png = read_text(dir / "stability.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(read_text(dir / "stability.svg").find("<svg"), std::string::npos);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir))
    files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".ressort-output", "stability.csv", "stability.png",
                                             "stability.svg"}));
}

TEST_F(RunCommand, StabilityBadInput) {
  const Result r = ressort("stability " + quote(oscillator) + " --integrators rk5 --out s");
  expect_bad_input(r, "ressort: error: --integrators: unknown integrator \"rk5\"", work_is_empty());
}

}  // namespace
