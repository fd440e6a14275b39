// The contact scenes through `ressort run`: every integrator runs them without NaN (an unstable
// one stops with the guard's diagnosis, exit 3), --until-equilibrium stops the drape at rest
// outside its sphere, and --set reaches every collider parameter.
#include <cmath>
#include <string>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

const char* const kContactScenes[] = {"incline", "push", "slide_to_rest", "drop", "drape"};

std::string scene(const std::string& name) {
  return quote((scenes_dir / (name + ".json")).string());
}

/// Rows of the last frame of trajectory.csv (frame,t,particle,x,y,z,vx,vy,vz) as numbers.
std::vector<std::vector<double>> last_frame(const fs::path& csv) {
  const std::vector<std::string> lines = read_lines(csv);
  std::vector<std::vector<double>> rows;
  std::string frame;
  for (std::size_t k = lines.size(); k-- > 1;) {
    const std::vector<std::string> f = split(lines[k], ',');
    if (frame.empty()) frame = f.at(0);
    if (f.at(0) != frame) break;
    std::vector<double> row;
    for (const std::string& x : f) row.push_back(std::stod(x));
    rows.push_back(row);
  }
  return rows;
}

TEST_F(RunCommand, EveryContactSceneRunsWithEveryIntegratorWithoutNaN) {
  const Result list = run("--list-integrators");
  ASSERT_EQ(list.exit_code, 0);
  for (const char* name : kContactScenes) {
    for (const std::string& integrator : split(list.out, '\n')) {
      if (integrator.empty()) continue;
      const std::string out = std::string(name) + "_" + integrator;
      const Result r = run(scene(name) + " --integrator " + integrator + " --out " + out);
      // Explicit Euler and the RK2 family have no stable step on undamped springs
      // (engine/README.md §4): on the drape they blow up and the guard must stop them; everything
      // else finishes.
      ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3)
          << name << " " << integrator << ": " << r.err;
      if (r.exit_code == 3) {
        EXPECT_NE(r.err.find("unstable at step"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(integrator), std::string::npos) << r.err;
      }
      for (const char* file : {"trajectory.csv", "energy.csv"}) {
        const std::string text = read_text(work() / out / file);
        EXPECT_FALSE(text.empty()) << name << " " << integrator << " " << file;
        for (const char* bad : {"nan", "inf"}) {
          EXPECT_EQ(text.find(bad), std::string::npos) << name << " " << integrator << " " << file;
        }
      }
    }
  }
}

// The drape comes to rest with the scene's integrator (semi-implicit Euler), implicit-euler and
// the multistage and multistep schemes stable at its step (their stages see the supports,
// engine/README.md §8.3; before, rk4, Störmer–Verlet and leapfrog kept ~0.1 m g and ran to the
// end); its last frame has every particle outside the sphere of radius 0.2 m (1e-12 m:
// round-off of the projection, CSV values are printed with 17 digits).
TEST_F(RunCommand, DrapeReachesEquilibriumOutsideTheSphere) {
  for (const char* integrator :
       {"semi-implicit-euler", "implicit-euler", "rk4", "stormer-verlet", "leapfrog"}) {
    const std::string out = std::string("drape_") + integrator;
    const Result r =
        run(scene("drape") + " --until-equilibrium --integrator " + integrator + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("equilibrium reached at t = "), std::string::npos) << r.out;
    const auto rows = last_frame(work() / out / "trajectory.csv");
    ASSERT_EQ(rows.size(), 121u);
    for (const auto& row : rows) {
      EXPECT_GE(std::hypot(row[3], row[4], row[5]) - 0.2, -1e-12) << "particle " << row[2];
      EXPECT_LT(std::hypot(row[6], row[7], row[8]), 1e-3 * 9.81);  // the speed criterion
    }
  }
}

// A run that does not reach equilibrium says so and still exits 0 (the incline at 20° with
// μs = 0.5 holds the block, so it rests at once; made frictionless it slides for the whole 2 s).
TEST_F(RunCommand, EquilibriumNotReachedIsReportedAndExitsZero) {
  const Result rests = run(scene("incline") + " --until-equilibrium --out a");
  ASSERT_EQ(rests.exit_code, 0) << rests.err;
  EXPECT_NE(rests.out.find("equilibrium reached at t = 0.001 s"), std::string::npos) << rests.out;
  const Result slides =
      run(scene("incline") +
          " --until-equilibrium --tolerance 1e-4 --set /colliders/0/static_friction=0"
          " --set /colliders/0/dynamic_friction=0 --out b");
  ASSERT_EQ(slides.exit_code, 0) << slides.err;
  EXPECT_NE(slides.out.find("equilibrium not reached by t = 2 s"), std::string::npos) << slides.out;
}

// --set reaches the collider parameters, so angles and coefficients can be swept: at 27° > 26.57°
// = arctan 0.5 the block slides; the displacement after 2 s is ½ g (sin α − μd cos α) t² within
// 0.5% (the discrete error of the contact's semi-implicit update is h/t = 0.05%).
TEST_F(RunCommand, InclineAngleAndFrictionAreSweepable) {
  const Result r = run(scene("incline") + " --set /colliders/0/incline/angle_deg=27 --out s");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = last_frame(work() / "s" / "trajectory.csv");
  ASSERT_EQ(rows.size(), 1u);
  const double a = 27.0 * M_PI / 180.0, t = rows[0][1];
  const double expected = 0.5 * 9.81 * (std::sin(a) - 0.3 * std::cos(a)) * t * t;
  const double travelled = std::hypot(rows[0][3], rows[0][4], rows[0][5]);
  EXPECT_NEAR(travelled, expected, 0.005 * expected);
}

TEST_F(RunCommand, BadColliderIsBadInput) {
  const Result r = run(scene("incline") + " --set /colliders/0/dynamic_friction=0.6 --out x");
  expect_bad_input(r,
                   "ressort: error: incline.json: /colliders/0/dynamic_friction: must be <= "
                   "static_friction (0.5), got 0.6",
                   work_is_empty());
  const Result tol = run(scene("incline") + " --until-equilibrium --tolerance -1 --out x");
  EXPECT_EQ(tol.exit_code, 2) << tol.err;
  EXPECT_TRUE(work_is_empty());
}

}  // namespace
