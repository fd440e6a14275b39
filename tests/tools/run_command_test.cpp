// `ressort run`: runs the real executable and checks exit codes, messages and the CSV outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

TEST_F(RunCommand, OscillatorWritesBothCsvFiles) {
  const Result r = run(quote(oscillator) + " --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* part : {"oscillator", "semi-implicit-euler", "2000", "result/trajectory.csv",
                           "result/energy.csv"}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " not in:\n" << r.out;
  }

  // 2 s at 100 frames/s with frame 0 at t = 0: 201 frames, 2 particles each.
  const auto trajectory = read_lines(work() / "result" / "trajectory.csv");
  ASSERT_EQ(trajectory.size(), 1u + 201u * 2u);
  EXPECT_EQ(trajectory.front(), "frame,t,particle,x,y,z,vx,vy,vz");
  EXPECT_EQ(trajectory[1], "0,0,0,0,0,0,0,0,0");
  EXPECT_EQ(trajectory[2], "0,0,1,1.1000000000000001,0,0,0,0,0");  // %.17g of 1.1
  const auto last = split(trajectory.back(), ',');
  ASSERT_EQ(last.size(), 9u);
  EXPECT_EQ(last[0], "200");
  EXPECT_EQ(last[1], "2");  // t = 2000 · 1e-3, computed by the engine as step · dt
  EXPECT_EQ(last[2], "1");

  const auto energy = read_lines(work() / "result" / "energy.csv");
  ASSERT_EQ(energy.size(), 1u + 201u);
  EXPECT_EQ(energy.front(), "t,kinetic,potential,total");
  // Initial energy ½ k (ℓ − L0)² = ½ · 100 · 0.1² = 0.5 J, to the rounding of 1.1 − 1.
  EXPECT_NEAR(std::stod(split(energy[1], ',')[3]), 0.5, 1e-12);

  for (const auto& entry : fs::directory_iterator(work() / "result")) {
    EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
  }
}

TEST_F(RunCommand, FrameKIsTheFirstStepAtOrAfterKOverFrameRate) {
  // 30 frames/s with dt = 1 ms: frame times k/30 s fall between steps (frame 1 at step 34).
  const Result r = run(quote(oscillator) + " --frame-rate 30 --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto energy = read_lines(work() / "result" / "energy.csv");
  ASSERT_EQ(energy.size(), 1u + 61u);  // k = 0 … 60: 60/30 = 2 s is the last step
  for (std::size_t k = 0; k + 1 < energy.size(); ++k) {
    const double t = std::stod(split(energy[k + 1], ',')[0]);
    const double target = static_cast<double>(k) / 30;
    // t is step · 1e-3 s: at or after the frame time (to the run's 1e-12 s tolerance) and less
    // than one step after it.
    EXPECT_GE(t, target - 1e-12) << k;
    EXPECT_LT(t - 1e-3, target) << k;
  }
}

TEST_F(RunCommand, DefaultOutputDirectoryIsOutSceneStem) {
  const Result r = run(quote(oscillator) + " --duration 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work() / "out" / "oscillator" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(work() / "out" / "oscillator" / "energy.csv"));
}

// --threads splits the spring pass of a body of at least 4,096 springs (the 64×64 cloth of
// cloth_fold.json has 35,594: 2 threads) and changes nothing in the outputs but the time
// (engine/README.md §16).
TEST_F(RunCommand, ThreadsDoNotChangeTheTrajectory) {
  const std::string scene = quote((fs::path(scenes_dir) / "cloth_fold.json").string());
  for (const char* threads : {"1", "2"}) {
    const Result r = run(scene + " --duration 0.004 --threads " + threads + " --out t" + threads);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* file : {"trajectory.csv", "energy.csv"}) {
    const std::string one = read_text(work() / "t1" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(one, read_text(work() / "t2" / file)) << file;
  }
  EXPECT_EQ(run(scene + " --threads 0").exit_code, 2);
}

// With the guard off a blow-up is not stopped by its energy-growth check, but a state whose
// positions, velocities or energy are no longer finite is still refused: explicit Euler on the
// oscillator at h ω = 5 overflows its energy within 400 steps, and the run ends with exit 3 and
// files of finite numbers only (issue 17).
TEST_F(RunCommand, NoNonFiniteNumberIsWrittenWithTheGuardOff) {
  const Result r = run(quote((fs::path(scenes_dir) / "oscillator.json").string()) +
                       " --set /guard/enabled=false --integrator explicit-euler --dt 0.5"
                       " --duration 200 --out off");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(r.err.rfind("ressort: unstable at step ", 0), 0u) << r.err;
  for (const char* file : {"trajectory.csv", "energy.csv", "bodies.csv"}) {
    const std::string text = read_text(work() / "off" / file);
    EXPECT_FALSE(text.empty()) << file;
    for (const char* bad : {"nan", "inf"})
      EXPECT_EQ(text.find(bad), std::string::npos) << file << ": " << bad;
  }
}

TEST_F(RunCommand, EveryShippedSceneRuns) {
  // The scenes of bodies that collide run their first 50 ms here (their contacts start within
  // it); in full they take from seconds to minutes of stepping (a 64×64 self-colliding cloth
  // with implicit Euler: `ressort run compare/scenes/cloth_fold.json`).
  const std::vector<std::string> colliding = {"cloth_fold", "jelly_stack", "jelly_through_cloth"};
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(scenes_dir)) {
    const fs::path& scene = entry.path();
    if (scene.extension() != ".json") continue;
    ++scenes;
    const bool short_run =
        std::find(colliding.begin(), colliding.end(), scene.stem().string()) != colliding.end();
    const Result r = run(quote(scene.string()) + " --out " + quote(scene.stem().string()) +
                         (short_run ? " --duration 0.05" : ""));
    EXPECT_EQ(r.exit_code, 0) << scene << ": " << r.err;
    EXPECT_TRUE(fs::exists(work() / scene.stem() / "trajectory.csv")) << scene;
  }
  // At least the engine's five (oscillator, damped_oscillator, free_fall, kepler, hanging_chain)
  // and the contact five (incline, push, slide_to_rest, drop, drape); later issues add more.
  EXPECT_GE(scenes, 10);
}

TEST_F(RunCommand, BadSceneExits2AndWritesNothing) {
  const fs::path bad = logs() / "bad.json";
  std::ofstream(bad) << R"({"integrator": "rk4", "dt": 0.001, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [0, 0, 0], "mass": 1}, {"position": [1, 0, 0], "mass": 1}],
    "springs": [{"particles": [0, 1], "stiffness": -5}]})";
  // Without --out (the default out/bad must not appear) and with one.
  for (const std::string out : {"", " --out result"}) {
    const Result r = run(quote(bad.string()) + out);
    expect_bad_input(r, "ressort: error: bad.json: /springs/0/stiffness: must be > 0, got -5 (",
                     work_is_empty());
  }
}

TEST_F(RunCommand, UnknownIntegratorExits2) {
  const Result r = run(quote(oscillator) + " --integrator nope --out result");
  expect_bad_input(r,
                   "ressort: error: oscillator.json: /integrator: unknown integrator, got \"nope\" "
                   "(one of: explicit-euler, semi-implicit-euler,",
                   work_is_empty());
}

TEST_F(RunCommand, BadSetExits2) {
  expect_bad_input(run(quote(oscillator) + " --set /dt"),
                   "ressort: error: oscillator.json: --set /dt: missing '='", work_is_empty());
  expect_bad_input(run(quote(oscillator) + " --set dt=1"),
                   "ressort: error: oscillator.json: --set dt=1: not a JSON pointer",
                   work_is_empty());
  expect_bad_input(run(quote(oscillator) + " --set /dt/x=1"),
                   "ressort: error: oscillator.json: --set /dt/x=1: /dt is not an object",
                   work_is_empty());
  // The named options are --set in disguise: the same validation and message.
  expect_bad_input(run(quote(oscillator) + " --dt 0"),
                   "ressort: error: oscillator.json: /dt: must be > 0, got 0 (", work_is_empty());
}

TEST_F(RunCommand, UsageErrorsExit2) {
  expect_bad_input(ressort("run " + quote(oscillator) + " --bogus"),
                   "ressort: error: The following argument was not expected: --bogus",
                   work_is_empty());
  expect_bad_input(ressort("run"), "ressort: error: run: a SCENE file is required",
                   work_is_empty());
  expect_bad_input(ressort(""), "ressort: error: A subcommand is required", work_is_empty());
}

TEST_F(RunCommand, OutputThatIsAFileIsBadInput) {
  std::ofstream(work() / "taken") << "not a directory";
  const Result r = run(quote(oscillator) + " --out taken");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "ressort: error: --out taken: exists and is not a directory\n");
  EXPECT_EQ(read_text(work() / "taken"), "not a directory");
}

TEST_F(RunCommand, UnwritableOutputExits1) {
  // A directory under a regular file cannot be created, even by root (unlike a mode-000 dir).
  std::ofstream(work() / "taken") << "not a directory";
  const Result r = run(quote(oscillator) + " --out taken/result");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("ressort: error: cannot write the outputs in taken/result: ", 0), 0u)
      << r.err;
}

TEST_F(RunCommand, ListIntegrators) {
  const Result r = run("--list-integrators");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "explicit-euler\nsemi-implicit-euler\nstormer-verlet\nleapfrog\ntaylor2\nmidpoint\n"
            "heun\nrk4\nimplicit-euler\nfast-mass-spring\n");
  EXPECT_TRUE(r.err.empty());
  EXPECT_TRUE(work_is_empty());
}

TEST_F(RunCommand, StiffnessOverrideChangesThePeriod) {
  const Result r = run(quote(oscillator) + " --set /springs/0/stiffness=400 --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // k = 400 N/m, m = 1 kg: ω = 20 rad/s, x1(t) = 1 + 0.1 cos(20 t).
  // Tolerance 5e-3 m: semi-implicit Euler at hω = 0.02 distorts the amplitude by O(hω/2) = 1%
  // (1e-3 m) and drifts the phase by ω³h²t/24 ≈ 7e-4 rad over 2 s (7e-5 m); 5e-3 m covers both
  // with margin and is 40× smaller than the 0.2 m gap to the k = 100 curve checked below.
  double error_k400 = 0.0, error_k100 = 0.0;
  int rows = 0;
  for (const auto& line : read_lines(work() / "result" / "trajectory.csv")) {
    const auto f = split(line, ',');
    if (f[0] == "frame" || f[2] != "1") continue;
    const double t = std::stod(f[1]), x = std::stod(f[3]);
    error_k400 = std::max(error_k400, std::abs(x - (1 + 0.1 * std::cos(20 * t))));
    error_k100 = std::max(error_k100, std::abs(x - (1 + 0.1 * std::cos(10 * t))));
    ++rows;
  }
  EXPECT_EQ(rows, 201);
  EXPECT_LT(error_k400, 5e-3);
  EXPECT_GT(error_k100, 0.1);  // the override did change the period
}

TEST_F(RunCommand, BlowUpExits3AndKeepsGoodFrames) {
  // hω = 0.201 · 10 = 2.01 > 2: leapfrog's amplification is |λ| ≈ 1.22 per step. The default 2 s
  // is only 10 steps and the guard's energy bound is crossed near step 10, so --duration 10
  // gives the blow-up room to happen well inside the run.
  const Result r =
      run(quote(oscillator) + " --integrator leapfrog --dt 0.201 --duration 10 --out result");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  // Two lines: the warning before the run (dt above the predicted 2/ω = 0.2 s), then the
  // guard's diagnosis.
  ASSERT_EQ(line_count(r.err), 2u) << r.err;
  EXPECT_EQ(r.err.rfind("ressort: warning: dt = 0.201 s exceeds the largest stable step of "
                        "leapfrog, 0.2 s (omega_max = 10 rad/s); use dt < 0.18 s or --integrator "
                        "implicit-euler\n",
                        0),
            0u)
      << r.err;
  const std::string diagnosis = r.err.substr(r.err.find('\n') + 1);
  EXPECT_EQ(diagnosis.rfind("ressort: unstable at step ", 0), 0u) << r.err;  // the step
  for (const char* part : {"(t = ", "leapfrog", "stable step", "0.2 s"}) {   // time, integrator,
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in: " << r.err;  // stable h
  }
  for (const char* name : {"trajectory.csv", "energy.csv"}) {
    const fs::path file = work() / "result" / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_FALSE(fs::exists(file.string() + ".partial")) << file;
    std::string text = read_text(file);
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    EXPECT_EQ(text.find("nan"), std::string::npos) << name;
    EXPECT_EQ(text.find("inf"), std::string::npos) << name;
    EXPECT_GT(line_count(text), 2u) << name;  // header and at least frame 0 and one more
  }
}

}  // namespace
