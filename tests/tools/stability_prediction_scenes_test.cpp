// The damped stable-step prediction (engine/README.md §6.1) against the stability study
// (compare/README.md §12) on every scene of compare/scenes/ and of the extreme suite, for the
// schemes with a limit: semi-implicit Euler, Störmer–Verlet, leapfrog and rk4. Labelled `long`
// (tests/tools/CMakeLists.txt).
#include <set>
#include <string>

#include "damped_scenes.hpp"
#include "extreme_suite.hpp"

namespace {

using namespace ressort_cli_test;

// The rows where the prediction, a linearization at the initial state without supports, is
// above a step the study found unstable, as measured (measured / predicted in brackets):
// - contacts lower the limit: rk4 on cloth_on_floor (0.89), drape (0.95), jelly_drop (0.98,
//   its landing; 1.005 without the floor) and jelly_stack (two jellies landing on each other, at
//   the margin: 0.99–1.00), Störmer–Verlet and leapfrog on cloth_on_floor (0.86) and drape
//   (0.95, 0.96) since their stages see the supports (engine/README.md §8.3), and
//   impact_100mps's jelly hitting the floor at 100 m/s (0.47–0.58 for all four);
// - large deformation: millimetre_cloth sags under gravity far from its initial shape
//   (0.81–0.87 for all four; the undamped prediction misses it alike).
// The test fails on any miss outside this list.
const std::set<std::string> kKnownMisses = {
    "cloth_on_floor/rk4",
    "cloth_on_floor/stormer-verlet",
    "cloth_on_floor/leapfrog",
    "drape/rk4",
    "drape/stormer-verlet",
    "drape/leapfrog",
    "jelly_drop/rk4",
    "jelly_stack/rk4",
    "impact_100mps/semi-implicit-euler",
    "impact_100mps/stormer-verlet",
    "impact_100mps/leapfrog",
    "impact_100mps/rk4",
    "millimetre_cloth/semi-implicit-euler",
    "millimetre_cloth/stormer-verlet",
    "millimetre_cloth/leapfrog",
    "millimetre_cloth/rk4",
};

// Left out for time: the two scenes whose collisions dominate their cost, jelly_through_cloth and
// cloth_fold (a self-colliding cloth), whose study takes over 400 s each in release.
bool left_out(const fs::path& scene) {
  return scene.stem() == "jelly_through_cloth" || scene.stem() == "cloth_fold";
}

TEST_F(RunCommand, PredictionIsNeverAboveTheMeasuredLimitOnAnyScene) {
  std::vector<fs::path> scenes = extreme_scenes();
  for (const auto& entry : fs::directory_iterator(scenes_dir))
    if (entry.path().extension() == ".json" && !left_out(entry.path()))
      scenes.push_back(entry.path());
  std::set<std::string> misses;
  for (const fs::path& scene : scenes) {
    SCOPED_TRACE(scene.filename().string());
    const std::string out = scene.stem().string();
    const Result r =
        ressort("stability " + quote(scene.string()) +
                " --integrators semi-implicit-euler,stormer-verlet,leapfrog,rk4 --out " + out);
    // Scenes without springs (a particle on a support) have no limit to study.
    if (r.exit_code == 2 && r.err.find("no stiffness") != std::string::npos) continue;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const auto& [name, row] : read_stability(work() / out / "stability.csv")) {
      // dt_unstable is the smallest step found unstable; a row without one has no limit.
      if (std::isnan(row.unstable) || std::isnan(row.predicted)) continue;
      // ≤: on undamped networks the prediction is the exact limit 2/ω_max (2√2/ω_max), itself
      // marginally unstable (§4), which the bisection may try first and find unstable.
      if (row.predicted > row.unstable * (1.0 + 1e-12)) misses.insert(out + "/" + name);
    }
  }
  for (const std::string& miss : misses) EXPECT_TRUE(kKnownMisses.count(miss)) << miss;
}

}  // namespace
