// Scenes of several bodies through the `ressort` command: `info` lists each body and the totals,
// `run` steps a block dropped on a pinned cloth (the two colliding bodies of
// tests/meshes/scenes/two_bodies.json) to the end and writes each body's range in bodies.csv,
// `--set` reaches a body's keys, and `compare` runs both engines on the bodies and counts the
// intersecting triangles of each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

const fs::path test_scenes = RESSORT_TEST_SCENES_DIR;
const std::string two_bodies = (test_scenes / "two_bodies.json").string();

/// True if `text` holds `part`; the message shows both.
::testing::AssertionResult holds(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\" not in:\n" << text;
}

TEST_F(RunCommand, InfoListsEveryBodyAfterTheTotals) {
  const Result r = ressort("info " + quote(two_bodies));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Totals: 8 block particles and the 16 × 16 cloth's; the block's 16 listed springs and the
  // cloth's structural and shear springs.
  EXPECT_TRUE(holds(r.out, "(scene, 2 bodies)"));
  EXPECT_TRUE(holds(r.out, "particles    264 (4 pinned)\n"));
  EXPECT_TRUE(holds(r.out, "total mass   0.6 kg\n"));
  EXPECT_TRUE(holds(r.out, "components   2\n"));
  EXPECT_TRUE(holds(r.out, "surface      450 triangles"));
  EXPECT_TRUE(holds(r.out, "bodies       2\n"));
  EXPECT_TRUE(holds(r.out,
                    "body 0       block (particles): particles 0 to 7 (8, 0 pinned), 16 springs, 0 "
                    "surface triangles, 0.4 kg\n"));
  EXPECT_TRUE(holds(r.out,
                    "body 1       cloth (cloth): particles 8 to 263 (256, 4 pinned), 1350 springs, "
                    "450 surface triangles, 0.2 kg\n"));
  EXPECT_TRUE(holds(r.out,
                    "             collision: with_bodies true, self false, thickness 0.005 m, "
                    "static_friction 0.5, dynamic_friction 0.4, restitution 0, group 1, mask "
                    "4294967295\n"));
  // The spring line adds the mesh kinds and the listed springs up to the total.
  EXPECT_TRUE(holds(r.out, "16 listed, 1366 total\n"));

  const Result j = ressort("info " + quote(two_bodies) + " --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  // The first "particles" is the total; the bodies come last.
  EXPECT_LT(j.out.find("\"particles\": 264"), j.out.find("\"bodies\": ["));
  EXPECT_TRUE(holds(j.out, "\"body\": \"scene, 2 bodies\""));
  EXPECT_TRUE(holds(j.out,
                    "{\"name\": \"block\", \"kind\": \"particles\", \"first_particle\": 0, "
                    "\"particles\": 8, \"pinned\": 0, \"springs\": 16, \"triangles\": 0, "
                    "\"mass\": 0.40000000000000002, \"collision\": {\"with_bodies\": true, "
                    "\"self\": false, \"thickness\": 0.0050000000000000001, "
                    "\"static_friction\": 0.5, \"dynamic_friction\": 0.40000000000000002, "
                    "\"restitution\": 0, \"group\": 1, \"mask\": 4294967295}}"));
  EXPECT_TRUE(holds(j.out,
                    "{\"name\": \"cloth\", \"kind\": \"cloth\", \"first_particle\": 8, "
                    "\"particles\": 256, \"pinned\": 4, \"springs\": 1350, \"triangles\": 450, "));
  EXPECT_EQ(j.out.back(), '\n');
  EXPECT_EQ(j.out[j.out.size() - 2], '}');
}

TEST_F(RunCommand, InfoListsTheOneBodyOfAPlainScene) {
  const Result r = ressort("info " + quote((scenes_dir / "hanging_chain.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(holds(r.out, "bodies       1\n"));
  EXPECT_TRUE(holds(r.out,
                    "body 0       hanging_chain (particles): particles 0 to 19 (20, 1 pinned), 19 "
                    "springs, 0 surface triangles, 0.2 kg\n"));
  EXPECT_TRUE(holds(r.out, "collision: with_bodies false, self false, thickness 0.005 m"));
}

TEST_F(RunCommand, ABlockDroppedOnAClothRunsToTheEnd) {
  const Result r = run(quote(two_bodies) + " --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no stability warning, no blow-up
  EXPECT_TRUE(holds(r.out, "steps       500 of 500, t = 0 to 0.5 s, 16 frames\n"));
  EXPECT_TRUE(holds(r.out, "body 0      block: particles 0 to 7, 0.4 kg, final kinetic "));
  EXPECT_TRUE(holds(r.out, "body 1      cloth: particles 8 to 263, 0.2 kg, final kinetic "));
  EXPECT_TRUE(holds(r.out, "result/bodies.csv"));

  // trajectory.csv in the scene's numbering: 16 frames (0.5 s at 30 frames/s) of 264 particles.
  const auto trajectory = read_lines(work() / "result" / "trajectory.csv");
  ASSERT_EQ(trajectory.size(), 1u + 16u * 264u);
  // The cloth carries the block: at every frame the block's lowest corner is above the cloth's
  // lowest particle (a block that went through would fall below it, freely).
  std::map<int, double> block_low, cloth_low;
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const auto f = split(trajectory[k], ',');
    ASSERT_EQ(f.size(), 9u);
    const int frame = std::stoi(f[0]), particle = std::stoi(f[2]);
    const double y = std::stod(f[4]);
    ASSERT_TRUE(std::isfinite(y)) << trajectory[k];
    auto& low = particle < 8 ? block_low : cloth_low;
    const auto it = low.find(frame);
    low[frame] = it == low.end() ? y : std::min(it->second, y);
  }
  ASSERT_EQ(block_low.size(), 16u);
  for (const auto& [frame, y] : block_low) EXPECT_GT(y, cloth_low[frame]) << "frame " << frame;
  // By the end the block has fallen onto the sagging cloth (it started 5 cm above it).
  EXPECT_LT(block_low.rbegin()->second, 0.0);

  const auto bodies = read_lines(work() / "result" / "bodies.csv");
  ASSERT_EQ(bodies.size(), 3u);
  EXPECT_EQ(bodies[0], "body,name,first_particle,particles,springs,triangles,mass,kinetic,x,y,z");
  EXPECT_EQ(bodies[1].rfind("0,\"block\",0,8,16,0,0.40000000000000002,", 0), 0u) << bodies[1];
  EXPECT_EQ(bodies[2].rfind("1,\"cloth\",8,256,1350,450,0.20000000000000001,", 0), 0u) << bodies[2];
}

TEST_F(RunCommand, ASceneOfOneBodyListsItsBodyToo) {
  const Result r = run(quote(oscillator) + " --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(holds(r.out, "body 0      oscillator: particles 0 to 1, 2 kg, final kinetic "));
  const auto bodies = read_lines(work() / "result" / "bodies.csv");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].rfind("0,\"oscillator\",0,2,1,0,2,", 0), 0u) << bodies[1];
}

TEST_F(RunCommand, SetReachesABodysKeys) {
  const Result bad = run(quote(two_bodies) + " --set /bodies/1/collision/thickness=0");
  expect_bad_input(bad,
                   "ressort: error: two_bodies.json: /bodies/1/collision/thickness: must be > 0, "
                   "got 0 (",
                   work_is_empty());
  // A lighter block, for a tenth of the run: its mass shows in the summary.
  const Result light = run(quote(two_bodies) +
                           " --duration 0.05 --set /bodies/0/particles/0/mass=0.01 --out result");
  ASSERT_EQ(light.exit_code, 0) << light.err;
  EXPECT_TRUE(holds(light.out, "body 0      block: particles 0 to 7, 0.36 kg"));
}

TEST_F(RunCommand, ExportFramesJoinsTheMeshBodiesSurfaces) {
  const Result r =
      run(quote(two_bodies) + " --duration 0.05 --out result --export-frames result/frames");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The cloth is the only mesh body: its 256 vertices and 450 triangles in every frame.
  const auto lines = read_lines(work() / "result" / "frames" / "two_bodies_000000.obj");
  const auto count = [&](const char* start) {
    return std::count_if(lines.begin(), lines.end(),
                         [&](const std::string& l) { return l.rfind(start, 0) == 0; });
  };
  EXPECT_EQ(count("v "), 256);
  EXPECT_EQ(count("f "), 450);
}

TEST_F(RunCommand, CompareRunsBothEnginesOnSeveralBodiesAndCountsIntersections) {
  // The block lands on the cloth at about 0.1 s (5 cm of free fall); 0.2 s of each engine.
  const Result r = ressort("compare " + quote(two_bodies) +
                           " --bullet deformable-implicit --integrators semi-implicit-euler "
                           "--repeats 1 --set /duration=0.2 --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(holds(r.out, "contacts    bullet:deformable-implicit: intersecting triangle pairs"));
  const std::string report = read_text(work() / "result" / "report.md");
  EXPECT_TRUE(holds(report, "## Bodies in contact"));
  EXPECT_TRUE(holds(report, "| height of block | height of cloth |"));
  // contacts.csv: every sampled frame of both runs (0.2 s at 30 frames/s: frames 0 to 6).
  const auto rows = read_lines(work() / "result" / "contacts.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "run,frame,t,intersecting_pairs");
  std::map<std::string, std::vector<long long>> counts;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split(rows[i], ',');
    ASSERT_EQ(f.size(), 4u) << rows[i];
    counts[f[0]].push_back(std::stoll(f[3]));
  }
  ASSERT_EQ(counts["ressort:semi-implicit-euler"].size(), 7u);
  ASSERT_EQ(counts["bullet:deformable-implicit"].size(), 7u);
  // The cloth collides with itself in ressort: none of its triangles ever cross (the block is a
  // particle network, without triangles of its own).
  for (long long n : counts["ressort:semi-implicit-euler"]) EXPECT_EQ(n, 0);
}

TEST_F(RunCommand, CompareRunsRessortAloneOnSeveralBodies) {
  // ressort's run against its rk4 reference, in the world of both bodies: 0.2 s, the block
  // reaching the cloth at about 0.1 s (5 cm of free fall).
  const Result r = ressort("compare " + quote(two_bodies) +
                           " --bullet none --integrators semi-implicit-euler --repeats 1 "
                           "--set /duration=0.2 --out result");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::size_t row = r.out.find("\nressort:semi-implicit-euler ");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  EXPECT_EQ(line.substr(line.size() - 4), "  ok") << line;
  // Bodies in contact have no closed form: the reference is rk4, in the same world.
  EXPECT_TRUE(holds(r.out, "reference   ressort rk4"));
  EXPECT_TRUE(fs::exists(work() / "result" / "report.md"));
}

TEST_F(RunCommand, StabilityAndSweepStepTheWorldOfBothBodies) {
  // The stable step of semi-implicit Euler, h < 2/ω_max with ω_max the larger of the bodies'
  // (the cloth's), measured in the world of both.
  const Result stability = ressort("stability " + quote(two_bodies) +
                                   " --integrators semi-implicit-euler --periods 5 --out stab");
  ASSERT_EQ(stability.exit_code, 0) << stability.err;
  const auto rows = read_lines(work() / "stab" / "stability.csv");
  ASSERT_EQ(rows.size(), 2u);
  const auto f = split(rows[1], ',');
  ASSERT_GE(f.size(), 6u);
  EXPECT_EQ(f[1], "semi-implicit-euler");
  EXPECT_FALSE(f[4].empty()) << rows[1];  // a measured step

  // Two steps of two schemes over 0.2 s (the block lands at 0.1 s), against rk4 refined.
  const Result sweep = ressort("sweep " + quote(two_bodies) +
                               " --integrators semi-implicit-euler,rk4 --halvings 1 --repeats 1 "
                               "--threads 1 --set /duration=0.2 --out sweep");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const auto points = read_lines(work() / "sweep" / "work_precision.csv");
  ASSERT_EQ(points.size(), 5u);
  for (std::size_t k = 1; k < points.size(); ++k)
    EXPECT_EQ(split(points[k], ',').back(), "ok") << points[k];
}

}  // namespace
