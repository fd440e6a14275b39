// Scene loader: the shipped scenes load with the values their README entries promise, and every
// kind of bad input gives its exact one-line message (file name, JSON pointer, problem, fix).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "ressort/scene/scene_loader.hpp"
#include "scene_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ressort::Integrator;
using ressort::scene::load_scene;
using ressort::scene::Scene;
using ressort::scene::SceneError;

const fs::path scenes_dir = RESSORT_SCENES_DIR;
const fs::path bad_scenes_dir = RESSORT_BAD_SCENES_DIR;

using scene_test::BadCase;
using scene_test::load_error;

// ---------------------------------------------------------------------------------------------
// Shipped scenes

TEST(ShippedScenes, OscillatorHasOnePinnedAnchorAndOneSpring) {
  const Scene scene = load_scene(scenes_dir / "oscillator.json");
  EXPECT_EQ(scene.name, "oscillator");
  EXPECT_EQ(scene.settings.integrator, Integrator::semi_implicit_euler);
  EXPECT_EQ(scene.settings.dt, 1e-3);
  EXPECT_EQ(scene.duration, 2.0);
  EXPECT_EQ(scene.frame_rate, 100.0);
  EXPECT_EQ(scene.step_count(), 2000);
  ASSERT_EQ(scene.model.size(), 2);
  EXPECT_EQ(scene.model.mass[0], 1.0);
  EXPECT_EQ(scene.model.mass[1], 1.0);
  EXPECT_TRUE(scene.model.is_pinned(0));
  EXPECT_FALSE(scene.model.is_pinned(1));
  EXPECT_EQ(scene.initial.x.col(0), Eigen::Vector3d::Zero());
  EXPECT_EQ(scene.initial.x.col(1), Eigen::Vector3d(1.1, 0, 0));
  EXPECT_EQ(scene.initial.v, Eigen::Matrix3Xd::Zero(3, 2));
  EXPECT_EQ(scene.initial.t, 0.0);
  ASSERT_EQ(scene.model.springs.size(), 1u);
  const ressort::Spring& s = scene.model.springs[0];
  EXPECT_EQ(s.i, 0);
  EXPECT_EQ(s.j, 1);
  EXPECT_EQ(s.stiffness, 100.0);
  EXPECT_EQ(s.rest_length, 1.0);
  EXPECT_EQ(s.damping, 0.0);
  // No force term the file does not ask for.
  EXPECT_FALSE(scene.model.gravity);
  EXPECT_EQ(scene.model.viscous_drag, 0.0);
  EXPECT_FALSE(scene.model.gravitation);
  EXPECT_TRUE(scene.model.constant_forces.empty());
  // Absent "solver" and "guard" keep the engine's defaults.
  EXPECT_EQ(scene.settings.solver.tolerance, ressort::SolverSettings{}.tolerance);
  EXPECT_EQ(scene.settings.solver.method, ressort::LinearSolver::cg_jacobi);
  EXPECT_EQ(scene.settings.guard.energy_factor, ressort::GuardSettings{}.energy_factor);
  EXPECT_EQ(scene.source, scenes_dir / "oscillator.json");
}

TEST(ShippedScenes, DampedOscillatorHasZetaOneTenth) {
  const Scene scene = load_scene(scenes_dir / "damped_oscillator.json");
  ASSERT_EQ(scene.model.springs.size(), 1u);
  const ressort::Spring& s = scene.model.springs[0];
  EXPECT_EQ(s.damping, 2.0);
  // ζ = c / (2 √(k m)) = 2 / (2 · 10) = 0.1; √ and / each round once: a few ulps (1e-15).
  EXPECT_NEAR(s.damping / (2 * std::sqrt(s.stiffness * scene.model.mass[1])), 0.1, 1e-15);
}

TEST(ShippedScenes, FreeFallHasGravityAndNothingElse) {
  const Scene scene = load_scene(scenes_dir / "free_fall.json");
  ASSERT_EQ(scene.model.size(), 1);
  EXPECT_EQ(scene.model.mass[0], 1.0);
  EXPECT_FALSE(scene.model.is_pinned(0));
  EXPECT_EQ(scene.initial.x.col(0), Eigen::Vector3d(0, 10, 0));
  ASSERT_TRUE(scene.model.gravity);
  EXPECT_EQ(*scene.model.gravity, Eigen::Vector3d(0, -9.81, 0));
  EXPECT_TRUE(scene.model.springs.empty());
  EXPECT_FALSE(scene.model.gravitation);
  EXPECT_EQ(scene.step_count(), 1000);
}

TEST(ShippedScenes, KeplerStartsAtPeriapsisWithTheCentreOfMassAtRest) {
  const Scene scene = load_scene(scenes_dir / "kepler.json");
  ASSERT_EQ(scene.model.size(), 2);
  ASSERT_TRUE(scene.model.gravitation);
  EXPECT_EQ(scene.model.gravitation->constant, 1.0);
  EXPECT_EQ(scene.model.gravitation->softening, 0.0);
  EXPECT_FALSE(scene.model.gravity);
  EXPECT_EQ(scene.settings.integrator, Integrator::rk4);
  const double m1 = scene.model.mass[0];
  const double m2 = scene.model.mass[1];
  EXPECT_EQ(m1, 1.0);
  EXPECT_EQ(m2, 1e-6);

  // The numbers are written with 17 significant digits from the closed forms (SCENE_FORMAT
  // "kepler.json"), so they match those forms to a few ulps: 1e-15 relative.
  const double total = m1 + m2, a = 1.0, e = 0.5;
  const double period = 2 * std::numbers::pi * std::sqrt(a * a * a / total);
  const double r_p = a * (1 - e);
  const double v_p = std::sqrt(total * (1 + e) / (a * (1 - e)));
  const Eigen::Vector3d r = scene.initial.x.col(1) - scene.initial.x.col(0);
  const Eigen::Vector3d v = scene.initial.v.col(1) - scene.initial.v.col(0);
  EXPECT_NEAR(r.x(), r_p, 1e-15 * r_p);
  EXPECT_EQ(r.y(), 0.0);
  EXPECT_NEAR(v.y(), v_p, 1e-15 * v_p);
  EXPECT_EQ(v.x(), 0.0);
  // Centre of mass at the origin and at rest: the sums cancel to rounding of the larger term.
  const Eigen::Vector3d com = m1 * scene.initial.x.col(0) + m2 * scene.initial.x.col(1);
  const Eigen::Vector3d momentum = m1 * scene.initial.v.col(0) + m2 * scene.initial.v.col(1);
  EXPECT_LT(com.norm(), 1e-21);       // terms are ~5e-7 m·kg: 1e-21 is ~1e-15 relative
  EXPECT_LT(momentum.norm(), 1e-21);  // terms are ~1.7e-6 kg·m/s: same
  EXPECT_NEAR(scene.settings.dt, period / 1000, 1e-15 * period);
  EXPECT_NEAR(scene.duration, 3 * period, 1e-15 * period);
  EXPECT_EQ(scene.step_count(), 3000);
  EXPECT_NEAR(scene.frame_rate * period, 100.0, 1e-12);  // 100 frames per orbit
}

TEST(ShippedScenes, HangingChainIsTwentyParticlesAtRestLength) {
  const Scene scene = load_scene(scenes_dir / "hanging_chain.json");
  ASSERT_EQ(scene.model.size(), 20);
  ASSERT_EQ(scene.model.springs.size(), 19u);
  EXPECT_TRUE(scene.model.is_pinned(0));
  for (int i = 1; i < 20; ++i) EXPECT_FALSE(scene.model.is_pinned(i)) << i;
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(scene.model.mass[i], 0.01);
    // Written as decimals (-0.15, not -0.05·3): equal to the nearest double of -0.05 i.
    EXPECT_NEAR(scene.initial.x(1, i), -0.05 * i, 1e-15) << i;
    EXPECT_EQ(scene.initial.x(0, i), 0.0);
  }
  for (int k = 0; k < 19; ++k) {
    const ressort::Spring& s = scene.model.springs[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.i, k);
    EXPECT_EQ(s.j, k + 1);
    EXPECT_EQ(s.stiffness, 100.0);
    EXPECT_EQ(s.rest_length, 0.05);
    EXPECT_EQ(s.damping, 1.5);
  }
  ASSERT_TRUE(scene.model.gravity);
  EXPECT_EQ(*scene.model.gravity, Eigen::Vector3d(0, -9.81, 0));
  EXPECT_EQ(scene.frame_rate, 30.0);
  EXPECT_EQ(scene.step_count(), 20000);
}

TEST(ShippedScenes, TheSchemaCounterexamplesAreRejectedToo) {
  // tests/meshes/bad_scenes/ must fail the JSON Schema (ctest scene_schema.*) and the loader.
  EXPECT_EQ(load_error(bad_scenes_dir / "misspelled_key.json"),
            "misspelled_key.json: /springs/0/stifness: unknown key, got 100 (allowed keys: "
            "particles, stiffness, rest_length, damping)");
  EXPECT_EQ(load_error(bad_scenes_dir / "negative_stiffness.json"),
            "negative_stiffness.json: /springs/0/stiffness: must be > 0, got -5 (spring stiffness "
            "k in N/m, > 0, e.g. 100)");
}

// ---------------------------------------------------------------------------------------------
// Scenes written by the tests

/// A valid two-particle scene the bad cases edit; no "name", no "rest_length".
constexpr const char* base = R"({
  "integrator": "semi-implicit-euler", "dt": 0.001, "duration": 2, "frame_rate": 100,
  "particles": [{"position": [0, 0, 0], "mass": 1}, {"position": [1.1, 0, 0], "mass": 1}],
  "pins": [0],
  "springs": [{"particles": [0, 1], "stiffness": 100}]
})";

/// A fresh directory per test, removed afterwards.
class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("ressort_scene_") + info->test_suite_name() + "_" +
                       info->name() + "_" + std::to_string(::getpid());
    std::replace(name.begin(), name.end(), '/', '_');  // parameterized names contain '/'
    dir_ = fs::temp_directory_path() / name;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }

  /// Writes `text` to <dir>/<name> and returns its path.
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  /// The base scene with the first `from` replaced by `to`, written to <name>.json.
  fs::path variant(const std::string& name, const std::string& from, const std::string& to) const {
    std::string text = base;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the base scene has no " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write(name + ".json", text);
  }

  fs::path dir_;
};

TEST_F(SceneFiles, DefaultsFillTheOptionalKeys) {
  const Scene scene = load_scene(write("defaults.json", base));
  EXPECT_EQ(scene.name, "defaults");  // no "name": the file stem
  // No rest_length: the initial distance, exactly (|1.1 - 0| needs no rounding).
  EXPECT_EQ(scene.model.springs.at(0).rest_length, 1.1);
  EXPECT_EQ(scene.model.springs.at(0).damping, 0.0);
  EXPECT_EQ(scene.initial.v, Eigen::Matrix3Xd::Zero(3, 2));
}

TEST_F(SceneFiles, DefaultRestLengthIsTheInitialDistanceIn3d) {
  const Scene scene = load_scene(write("rest.json", R"({
    "integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [1, 2, 3], "mass": 1}, {"position": [4, 6, 3], "mass": 1}],
    "springs": [{"particles": [1, 0], "stiffness": 1}]})"));
  EXPECT_EQ(scene.model.springs.at(0).rest_length, 5.0);  // 3-4-5 triangle: exact
  EXPECT_EQ(scene.model.springs.at(0).i, 1);
  EXPECT_TRUE(scene.model.pinned.empty());  // no "pins": the model's "none pinned" form
}

TEST_F(SceneFiles, EveryForceTermAndSettingIsRead) {
  const Scene scene = load_scene(write("full.json", R"({
    "$schema": "scene.schema.json", "name": "full",
    "integrator": "implicit-euler", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [0, 0, 0], "velocity": [1, 2, 3], "mass": 2},
                  {"position": [1, 0, 0], "mass": 3}],
    "springs": [{"particles": [0, 1], "stiffness": 5, "rest_length": 0.5, "damping": 0.25}],
    "forces": {"gravity": {"acceleration": [0, 0, -1.5]},
               "viscous_drag": {"coefficient": 0.1},
               "gravitation": {"softening": 0.01},
               "constant": [{"particle": 1, "force": [4, 5, 6]}]},
    "solver": {"method": "direct-ldlt", "tolerance": 1e-8, "max_iterations": 50,
               "local_global_iterations": 7},
    "guard": {"enabled": false, "max_coordinate": 100, "energy_factor": 0}})"));
  EXPECT_EQ(scene.name, "full");
  EXPECT_EQ(scene.settings.integrator, Integrator::implicit_euler);
  EXPECT_EQ(scene.initial.v.col(0), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(*scene.model.gravity, Eigen::Vector3d(0, 0, -1.5));
  EXPECT_EQ(scene.model.viscous_drag, 0.1);
  ASSERT_TRUE(scene.model.gravitation);
  EXPECT_EQ(scene.model.gravitation->constant, 6.674e-11);  // default G
  EXPECT_EQ(scene.model.gravitation->softening, 0.01);
  ASSERT_EQ(scene.model.constant_forces.size(), 1u);
  EXPECT_EQ(scene.model.constant_forces[0].particle, 1);
  EXPECT_EQ(scene.model.constant_forces[0].force, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(scene.settings.solver.tolerance, 1e-8);
  EXPECT_EQ(scene.settings.solver.max_iterations, 50);
  EXPECT_EQ(scene.settings.solver.local_global_iterations, 7);
  EXPECT_EQ(scene.settings.solver.method, ressort::LinearSolver::direct_ldlt);
  EXPECT_FALSE(scene.settings.guard.enabled);
  EXPECT_EQ(scene.settings.guard.max_coordinate, 100.0);
  EXPECT_EQ(scene.settings.guard.energy_factor, 0.0);
}

TEST_F(SceneFiles, DurationNotAMultipleOfDtRoundsToTheNearestStep) {
  const fs::path file = write("round.json", base);
  EXPECT_EQ(load_scene(file, std::vector<std::string>{"/duration=0.0024"}).step_count(), 2);
  EXPECT_EQ(load_scene(file, std::vector<std::string>{"/duration=0.0026"}).step_count(), 3);
}

/// One bad scene: the edit of the base scene and the whole message it must give.
class BadScene : public SceneFiles, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadScene, GivesItsOneLineMessage) {
  const BadCase& c = GetParam();
  EXPECT_EQ(load_error(variant(c.name, c.from, c.to)), c.message);
}

// The fix hints, as the loader writes them.
#define K_FIX "(spring stiffness k in N/m, > 0, e.g. 100)"
#define MASS_FIX "(mass in kg, > 0)"
#define ENDS_FIX "(the indices [i, j] of the two particles it joins)"
#define RANGE_FIX "(there are 2 particle(s), numbered 0 to 1)"

const BadCase bad_cases[] = {
    {"negative_stiffness", "\"stiffness\": 100", "\"stiffness\": -5",
     "negative_stiffness.json: /springs/0/stiffness: must be > 0, got -5 " K_FIX},
    {"zero_stiffness", "\"stiffness\": 100", "\"stiffness\": 0",
     "zero_stiffness.json: /springs/0/stiffness: must be > 0, got 0 " K_FIX},
    {"zero_mass", "\"mass\": 1", "\"mass\": 0",
     "zero_mass.json: /particles/0/mass: must be > 0, got 0 " MASS_FIX},
    {"negative_mass", "\"mass\": 1}]", "\"mass\": -2.5}]",
     "negative_mass.json: /particles/1/mass: must be > 0, got -2.5 " MASS_FIX},
    {"negative_damping", "\"stiffness\": 100", "\"stiffness\": 100, \"damping\": -0.5",
     "negative_damping.json: /springs/0/damping: must be >= 0, got -0.5 (axial damping c in "
     "N·s/m, >= 0, default 0)"},
    {"negative_rest_length", "\"stiffness\": 100", "\"stiffness\": 100, \"rest_length\": -1",
     "negative_rest_length.json: /springs/0/rest_length: must be >= 0, got -1 (rest length L0 in "
     "m, >= 0; omit it to use the initial distance)"},
    {"zero_dt", "\"dt\": 0.001", "\"dt\": 0",
     "zero_dt.json: /dt: must be > 0, got 0 (time step h in s, > 0, e.g. 1e-3)"},
    {"negative_dt", "\"dt\": 0.001", "\"dt\": -0.001",
     "negative_dt.json: /dt: must be > 0, got -0.001 (time step h in s, > 0, e.g. 1e-3)"},
    {"zero_duration", "\"duration\": 2", "\"duration\": 0",
     "zero_duration.json: /duration: must be > 0, got 0 (simulated time in s, > 0, e.g. 2)"},
    {"negative_frame_rate", "\"frame_rate\": 100", "\"frame_rate\": -30",
     "negative_frame_rate.json: /frame_rate: must be > 0, got -30 (output frames per simulated "
     "second, > 0, e.g. 100)"},
    {"duration_under_half_a_step", "\"duration\": 2", "\"duration\": 0.0004",
     "duration_under_half_a_step.json: /duration: is less than half a step of dt = 0.001 s, got "
     "0.0004 (make the duration at least dt)"},
    {"unknown_integrator", "semi-implicit-euler", "verlet",
     "unknown_integrator.json: /integrator: unknown integrator, got \"verlet\" (one of: "
     "explicit-euler, semi-implicit-euler, stormer-verlet, leapfrog, taylor2, midpoint, heun, "
     "rk4, implicit-euler, fast-mass-spring)"},
    {"unknown_top_key", "\"pins\"", "\"gravity\": [0, -9.81, 0], \"pins\"",
     "unknown_top_key.json: /gravity: unknown key, got [0,-9.81,0] (allowed keys: $schema, name, "
     "integrator, dt, duration, frame_rate, particles, pins, springs, mesh, forces, collision, "
     "colliders, push_out_of_colliders, solver, guard, bodies)"},
    {"unknown_spring_key", "\"stiffness\"", "\"stifness\"",
     "unknown_spring_key.json: /springs/0/stifness: unknown key, got 100 (allowed keys: "
     "particles, stiffness, rest_length, damping)"},
    {"unknown_force", "\"pins\"", "\"forces\": {\"wind\": {}}, \"pins\"",
     "unknown_force.json: /forces/wind: unknown key, got {} (allowed keys: gravity, viscous_drag, "
     "gravitation, constant)"},
    {"dt_is_a_string", "\"dt\": 0.001", "\"dt\": \"fast\"",
     "dt_is_a_string.json: /dt: must be a number, got \"fast\" (time step h in s, > 0, e.g. 1e-3)"},
    {"pins_not_an_array", "\"pins\": [0]", "\"pins\": 0",
     "pins_not_an_array.json: /pins: must be an array, got 0 (an array of the indices of the "
     "pinned particles)"},
    {"particle_not_an_object", "{\"position\": [0, 0, 0], \"mass\": 1}", "[0, 0, 0]",
     "particle_not_an_object.json: /particles/0: must be an object, got [0,0,0] (a particle "
     "{\"position\": [x, y, z], \"mass\": m})"},
    {"position_of_two", "[1.1, 0, 0]", "[1.1, 0]",
     "position_of_two.json: /particles/1/position: must be an array of 3 numbers [x, y, z], got "
     "[1.1,0] (position [x, y, z] in m)"},
    {"position_with_null", "[1.1, 0, 0]", "[1.1, null, 0]",
     "position_with_null.json: /particles/1/position/1: must be a number, got null (position [x, "
     "y, z] in m)"},
    {"guard_not_boolean", "\"pins\"", "\"guard\": {\"enabled\": \"yes\"}, \"pins\"",
     "guard_not_boolean.json: /guard/enabled: must be true or false, got \"yes\" (true to check "
     "every step for blow-up)"},
    {"missing_stiffness", ", \"stiffness\": 100", "",
     "missing_stiffness.json: /springs/0/stiffness: required key is missing " K_FIX},
    {"missing_dt", "\"dt\": 0.001, ", "",
     "missing_dt.json: /dt: required key is missing (time step h in s, > 0, e.g. 1e-3)"},
    {"missing_position", "\"position\": [1.1, 0, 0], ", "",
     "missing_position.json: /particles/1/position: required key is missing (position [x, y, z] "
     "in m)"},
    {"no_particles",
     "[{\"position\": [0, 0, 0], \"mass\": 1}, {\"position\": [1.1, 0, 0], "
     "\"mass\": 1}]",
     "[]",
     "no_particles.json: /particles: must have at least 1 element(s), got [] (an array of "
     "particles)"},
    {"spring_index_out_of_range", "[0, 1]", "[0, 2]",
     "spring_index_out_of_range.json: /springs/0/particles/1: particle index out of range, got "
     "2 " RANGE_FIX},
    {"spring_index_negative", "[0, 1]", "[-1, 1]",
     "spring_index_negative.json: /springs/0/particles/0: particle index out of range, got "
     "-1 " RANGE_FIX},
    {"spring_index_fractional", "[0, 1]", "[0, 0.5]",
     "spring_index_fractional.json: /springs/0/particles/1: must be an integer particle index, "
     "got 0.5 " ENDS_FIX},
    {"spring_of_three", "[0, 1]", "[0, 1, 1]",
     "spring_of_three.json: /springs/0/particles: must be an array of 2 particle indices, got "
     "[0,1,1] " ENDS_FIX},
    {"spring_to_itself", "[0, 1]", "[1, 1]",
     "spring_to_itself.json: /springs/0/particles: a spring must join two different particles, "
     "got [1,1] " ENDS_FIX},
    {"spring_of_coincident_particles", "[1.1, 0, 0]", "[0, 0, 0]",
     "spring_of_coincident_particles.json: /springs/0/particles: the two particles start at the "
     "same position, got [0,1] (move one of them)"},
    {"pin_out_of_range", "\"pins\": [0]", "\"pins\": [0, 7]",
     "pin_out_of_range.json: /pins/1: particle index out of range, got 7 " RANGE_FIX},
    {"pin_twice", "\"pins\": [0]", "\"pins\": [0, 1, 0]",
     "pin_twice.json: /pins/2: particle is already pinned, got 0 (list each pinned particle "
     "once)"},
    {"constant_force_out_of_range", "\"pins\"",
     "\"forces\": {\"constant\": [{\"particle\": 2, \"force\": [1, 0, 0]}]}, \"pins\"",
     "constant_force_out_of_range.json: /forces/constant/0/particle: particle index out of "
     "range, got 2 " RANGE_FIX},
    {"energy_factor_below_one", "\"pins\"", "\"guard\": {\"energy_factor\": 0.5}, \"pins\"",
     "energy_factor_below_one.json: /guard/energy_factor: must be >= 1, or <= 0 to turn the "
     "energy check off, got 0.5 (allowed energy growth factor, e.g. 10; <= 0 turns the check "
     "off)"},
    {"zero_gravitational_constant", "\"pins\"",
     "\"forces\": {\"gravitation\": {\"constant\": 0}}, \"pins\"",
     "zero_gravitational_constant.json: /forces/gravitation/constant: must be > 0, got 0 "
     "(gravitational constant G in N·m²/kg², > 0, default 6.674e-11)"},
    {"overflowing_number", "\"dt\": 0.001", "\"dt\": 1e999",
     "overflowing_number.json: malformed JSON: number overflow parsing '1e999' (numbers must be "
     "finite, with magnitude below 1.8e308)"},
    {"root_not_an_object", base, "[1, 2]",
     "root_not_an_object.json: must be an object, got [1,2] (a scene is an object; see "
     "meshes/scene/README.md)"},
};

INSTANTIATE_TEST_SUITE_P(Loader, BadScene, ::testing::ValuesIn(bad_cases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(SceneFiles, MalformedJsonGivesLineAndColumn) {
  // The comma after 0.001 is missing. nlohmann reports the last byte it read: the closing '"'
  // of the unexpected "duration", line 3 column 12 (the same position its own message gives).
  const fs::path file = write("missing_comma.json", "{\n  \"dt\": 0.001\n  \"duration\": 2\n}\n");
  EXPECT_EQ(load_error(file),
            "missing_comma.json:3:12: malformed JSON: syntax error while parsing object - "
            "unexpected string literal; expected '}' (keys in double quotes, commas between "
            "items, no trailing comma, no comments)");
  const std::string trailing = load_error(write("trailing.json", "{\"dt\": 1,}"));
  EXPECT_EQ(trailing.rfind("trailing.json:1:10: malformed JSON: ", 0), 0u) << trailing;
  const std::string truncated = load_error(write("truncated.json", "{\"dt\": [1,\n"));
  EXPECT_EQ(truncated.rfind("truncated.json:2:1: malformed JSON: ", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("unexpected end of input"), std::string::npos) << truncated;
  const std::string empty = load_error(write("empty.json", ""));
  EXPECT_EQ(empty.rfind("empty.json:1:1: malformed JSON: ", 0), 0u) << empty;
}

TEST_F(SceneFiles, MissingFileDirectoryAndUnreadableFile) {
  const fs::path missing = dir_ / "nope.json";
  EXPECT_EQ(load_error(missing), "nope.json: no such file, got \"" + missing.string() +
                                     "\" (check the path; the shipped scenes are in "
                                     "compare/scenes/)");
  fs::create_directory(dir_ / "folder.json");
  EXPECT_EQ(load_error(dir_ / "folder.json"),
            "folder.json: is a directory, not a scene file, got \"" +
                (dir_ / "folder.json").string() + "\" (give the path of a .json file)");
}

TEST_F(SceneFiles, UnreadableFile) {
  const fs::path locked = write("locked.json", base);
  fs::permissions(locked, fs::perms::none);
  if (std::ifstream(locked).good()) {
    GTEST_SKIP() << "running as root: a mode-000 file is still readable";
  }
  EXPECT_EQ(load_error(locked), "locked.json: cannot open: Permission denied, got \"" +
                                    locked.string() + "\" (check the file's permissions)");
}

TEST(UnreadableScene, ReadErrorAfterOpening) {
  // Linux's /proc/self/mem opens but fails to read at offset 0 (unmapped): EIO, even for root.
  if (!fs::exists("/proc/self/mem")) GTEST_SKIP() << "no /proc/self/mem on this system";
  EXPECT_EQ(load_error("/proc/self/mem"),
            "mem: cannot read: Input/output error, got \"/proc/self/mem\" (check the file and the "
            "disk)");
}

// ---------------------------------------------------------------------------------------------
// Overrides (--set)

TEST_F(SceneFiles, OverridesReplaceCreateAndAppend) {
  const fs::path file = write("base.json", base);
  const std::vector<std::string> overrides = {
      "/springs/0/stiffness=400",                             // number
      "/integrator=rk4",                                      // not JSON: taken as a string
      "/name=\"quoted name\"",                                // a JSON string
      "/forces/gravity/acceleration=[0, -1, 0]",              // creates /forces and /gravity
      "/particles/-={\"position\": [0, 2, 0], \"mass\": 3}",  // appends a particle
      "/pins/1=2",                                            // index == size appends
  };
  const Scene scene = load_scene(file, overrides);
  EXPECT_EQ(scene.model.springs.at(0).stiffness, 400.0);
  EXPECT_EQ(scene.settings.integrator, Integrator::rk4);
  EXPECT_EQ(scene.name, "quoted name");
  EXPECT_EQ(*scene.model.gravity, Eigen::Vector3d(0, -1, 0));
  ASSERT_EQ(scene.model.size(), 3);
  EXPECT_EQ(scene.model.mass[2], 3.0);
  EXPECT_TRUE(scene.model.is_pinned(2));
  // Later overrides win.
  EXPECT_EQ(load_scene(file, std::vector<std::string>{"/dt=0.1", "/dt=0.01"}).settings.dt, 0.01);
}

TEST_F(SceneFiles, OverriddenValuesAreValidatedLikeTheFile) {
  const fs::path file = write("base.json", base);
  EXPECT_EQ(load_error(file, {"/springs/0/stiffness=-5"}),
            "base.json: /springs/0/stiffness: must be > 0, got -5 " K_FIX);
  EXPECT_EQ(load_error(file, {"/dt=abc"}),
            "base.json: /dt: must be a number, got \"abc\" (time step h in s, > 0, e.g. 1e-3)");
  EXPECT_EQ(load_error(file, {"/stiffness=1"}),
            "base.json: /stiffness: unknown key, got 1 (allowed keys: $schema, name, integrator, "
            "dt, duration, frame_rate, particles, pins, springs, mesh, forces, collision, "
            "colliders, push_out_of_colliders, solver, guard, bodies)");
}

TEST_F(SceneFiles, MalformedOverrides) {
  const fs::path file = write("base.json", base);
  EXPECT_EQ(load_error(file, {"/dt"}),
            "base.json: --set /dt: missing '=' (write --set POINTER=VALUE, e.g. --set /dt=1e-4)");
  EXPECT_EQ(load_error(file, {"dt=1"}),
            "base.json: --set dt=1: not a JSON pointer, got \"dt\" (a pointer starts with '/', "
            "e.g. /springs/0/stiffness; write ~1 for '/' and ~0 for '~')");
  EXPECT_EQ(load_error(file, {"/a~2b=1"}),
            "base.json: --set /a~2b=1: not a JSON pointer, got \"/a~2b\" (a pointer starts with "
            "'/', e.g. /springs/0/stiffness; write ~1 for '/' and ~0 for '~')");
  EXPECT_EQ(load_error(file, {"/dt/x=1"}),
            "base.json: --set /dt/x=1: /dt is not an object or an array, got 0.001 (--set can "
            "only set a member of an object or an element of an array)");
  EXPECT_EQ(load_error(file, {"/springs/3/stiffness=1"}),
            "base.json: --set /springs/3/stiffness=1: /springs has no element 3 (it has 1 "
            "element(s), numbered from 0; the index - appends one)");
  EXPECT_EQ(load_error(file, {"/springs/x=1"}),
            "base.json: --set /springs/x=1: /springs has no element x (it has 1 element(s), "
            "numbered from 0; the index - appends one)");
  EXPECT_EQ(load_error(file, {"/dt=1e999"}),
            "base.json: --set /dt=1e999: number out of range, got \"1e999\" (numbers must be "
            "finite, with magnitude below 1.8e308)");
}

}  // namespace
