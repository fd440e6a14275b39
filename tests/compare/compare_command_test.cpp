// `ressort compare`: runs the real executable on the scene suite and checks exit codes, the one
// line of bad input and the outputs' headers.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "compare_fixture.hpp"
#include "ressort/compare/report.hpp"

namespace {

using namespace ressort_compare_test;

// The five scenes in every Bullet mode: no crash, the three outputs with their headers.
// Scenes not written yet are skipped with a message. Each is cut to its first 0.25 s: this is a
// smoke test of every path (contacts, meshes, every world), not a measurement.
TEST_F(CompareCommand, EveryShippedSceneInEveryBulletMode) {
  const std::vector<std::string> scenes = {"oscillator.json", "incline.json", "cloth_on_floor.json",
                                           "hanging_cloth.json", "jelly_drop.json"};
  std::vector<std::string> missing;
  for (const std::string& s : scenes) {
    if (!fs::exists(fs::path(RESSORT_SCENES_DIR) / s)) {
      missing.push_back(s);
      continue;
    }
    const fs::path out = dir_ / fs::path(s).stem();
    const Result r = run(scene(s) +
                         " --integrators implicit-euler,implicit-euler-predicted "
                         "--bullet deformable-implicit,deformable-explicit,classic "
                         "--repeats 1 --set /duration=0.25 --out " +
                         quote(out.string()));
    ASSERT_EQ(r.exit_code, 0) << s << ": " << r.err;
    EXPECT_EQ(first_line(out / "frames.csv"), ressort::compare::kFramesHeader) << s;
    EXPECT_EQ(first_line(out / "summary.csv"), ressort::compare::kSummaryHeader) << s;
    EXPECT_EQ(first_line(out / "report.md"), "# Comparison: " + fs::path(s).stem().string());
    const std::string summary = slurp(out / "summary.csv");
    for (const char* run : {"ressort:implicit-euler,", "bullet:deformable-implicit,",
                            "bullet:deformable-explicit,", "bullet:classic,"}) {
      EXPECT_NE(summary.find(run), std::string::npos) << s << ": " << run;
    }
    EXPECT_NE(slurp(out / "report.md").find("What Bullet cannot represent"), std::string::npos);
    EXPECT_NE(r.out.find("report"), std::string::npos);
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += " " + m;
    GTEST_SKIP() << "scene files not written yet:" << list;
  }
}

// The oscillator report shows the agreements the issue asks for and an analytic reference.
TEST_F(CompareCommand, OscillatorReportNamesTheReferenceAndAgreement) {
  const Result r =
      run(scene("oscillator.json") + " --repeats 1 --out " + quote((dir_ / "o").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = slurp(dir_ / "o" / "report.md");
  EXPECT_NE(report.find("**Reference** (analytic)"), std::string::npos);
  EXPECT_NE(report.find("ressort:semi-implicit-euler vs bullet:deformable-explicit"),
            std::string::npos);
  EXPECT_NE(report.find("(qualitative)"), std::string::npos);  // the classic world
  // 2 s at 100 frames/s: 201 frames per run, 6 runs and the reference.
  std::ifstream frames(dir_ / "o" / "frames.csv");
  int lines = 0;
  for (std::string line; std::getline(frames, line);) ++lines;
  EXPECT_EQ(lines, 1 + 7 * 201);
}

// Bad input: one line on stderr, exit code 2, nothing written.
TEST_F(CompareCommand, BadListsAreOneLineAndExitCodeTwo) {
  const fs::path out = dir_ / "never";
  for (const std::string& args :
       {std::string("--bullet deformable-implicit,softbody"), std::string("--bullet ,classic"),
        std::string("--integrators rk4,verlet"), std::string("--integrators rk4,rk4"),
        std::string("--dt -1"), std::string("--repeats 0")}) {
    const Result r = run(scene("oscillator.json") + " " + args + " --out " + quote(out.string()));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("ressort: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const Result missing = run(quote((dir_ / "no_such_scene.json").string()));
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
}

}  // namespace
