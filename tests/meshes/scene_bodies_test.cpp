// Scenes of several bodies ("bodies") and the "collision" section: the two-body test scene
// loads with each body in its place, the joined model re-bases every index, bad bodies give
// their one-line message under /bodies/k, --set overrides reach a body's keys, and the world of
// the scene holds every body (meshes/scene/README.md, "Bodies").
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ressort/scene/scene_loader.hpp"
#include "ressort/scene/scene_world.hpp"
#include "scene_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ressort;
using ressort::scene::load_scene;
using ressort::scene::Scene;
using ressort::scene::SceneError;

const fs::path test_scenes = RESSORT_TEST_SCENES_DIR;
const fs::path models = RESSORT_MODELS_DIR;

using scene_test::BadCase;
using scene_test::load_error;

// ---------------------------------------------------------------------------------------------
// The two-body test scene: a particle block (8 particles) above a mesh cloth (16 × 16)

TEST(TwoBodyScene, HoldsAParticleBodyThenAMeshBody) {
  const Scene s = load_scene(test_scenes / "two_bodies.json");
  ASSERT_EQ(s.bodies.size(), 2u);
  const scene::SceneBody& block = s.bodies[0];
  const scene::SceneBody& cloth = s.bodies[1];
  EXPECT_EQ(block.name, "block");
  EXPECT_EQ(cloth.name, "cloth");
  EXPECT_EQ(block.first_particle, 0);
  EXPECT_EQ(cloth.first_particle, 8);
  EXPECT_EQ(block.size(), 8);
  EXPECT_EQ(cloth.size(), 16 * 16);
  EXPECT_FALSE(block.mesh);
  ASSERT_TRUE(cloth.mesh);
  EXPECT_EQ(s.mesh, cloth.mesh);  // Scene::mesh: the first mesh body's network
  // The mesh body carries its surface for contact and drawing: 15 × 15 cells of two triangles,
  // over its particles (a cloth needs no embedding).
  EXPECT_TRUE(block.triangles().empty());
  EXPECT_EQ(cloth.triangles().size(), 2u * 15 * 15);
  EXPECT_EQ(&cloth.triangles(), &cloth.mesh->triangles);  // held once, by the mesh
  EXPECT_EQ(scene::body_def(s, 1).surface_size(), cloth.size());
  for (const scene::SceneBody* b : {&block, &cloth}) {
    const CollisionSettings& c = b->own.collision;
    EXPECT_TRUE(c.with_bodies) << b->name;
    EXPECT_FALSE(c.self) << b->name;
    EXPECT_EQ(c.thickness, 0.005) << b->name;
    EXPECT_EQ(c.surface.static_friction, 0.5) << b->name;
    EXPECT_EQ(c.surface.dynamic_friction, 0.4) << b->name;
    EXPECT_EQ(c.group, 1u) << b->name;
    EXPECT_EQ(c.mask, 0xffffffffu) << b->name;
  }
  EXPECT_TRUE(scene::needs_body_world(s));
  EXPECT_TRUE(scene::bodies_collide(s));
}

TEST(TwoBodyScene, TheModelIsBothBodiesOneAfterTheOther) {
  const Scene s = load_scene(test_scenes / "two_bodies.json");
  // The bodies' definitions, their springs and particles read back from the scene's model.
  const BodyDef block = scene::body_def(s, 0);
  const BodyDef cloth = scene::body_def(s, 1);
  EXPECT_EQ(s.bodies[0].first_spring, 0u);
  EXPECT_EQ(s.bodies[1].first_spring, s.bodies[0].spring_count);
  EXPECT_EQ(s.bodies[1].first_spring + s.bodies[1].spring_count, s.model.springs.size());
  ASSERT_EQ(s.model.size(), 8 + 256);
  ASSERT_EQ(s.initial.x.cols(), 8 + 256);
  EXPECT_EQ(s.initial.x.leftCols(8), block.positions);
  EXPECT_EQ(s.initial.x.rightCols(256), cloth.positions);
  EXPECT_EQ(s.initial.v, Eigen::Matrix3Xd::Zero(3, 264));
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.model.mass[i], 0.05) << i;
  EXPECT_EQ(s.model.mass.tail(256), cloth.masses);
  // Springs: the block's as written, then the cloth's with both ends moved past the block.
  ASSERT_EQ(s.model.springs.size(), block.springs.size() + cloth.springs.size());
  for (std::size_t k = 0; k < block.springs.size(); ++k) {
    EXPECT_EQ(s.model.springs[k].i, block.springs[k].i) << k;
    EXPECT_EQ(s.model.springs[k].j, block.springs[k].j) << k;
  }
  for (std::size_t k = 0; k < cloth.springs.size(); ++k) {
    const Spring& joined = s.model.springs[block.springs.size() + k];
    EXPECT_EQ(joined.i, cloth.springs[k].i + 8) << k;
    EXPECT_EQ(joined.j, cloth.springs[k].j + 8) << k;
    EXPECT_EQ(joined.stiffness, cloth.springs[k].stiffness) << k;
    EXPECT_EQ(joined.rest_length, cloth.springs[k].rest_length) << k;
  }
  // Pins: the cloth's four corners, re-based; none in the block.
  ASSERT_EQ(cloth.pins.size(), 4u);
  int pinned = 0;
  for (int i = 0; i < s.model.size(); ++i) pinned += s.model.is_pinned(i) ? 1 : 0;
  EXPECT_EQ(pinned, 4);
  for (const int p : cloth.pins) EXPECT_TRUE(s.model.is_pinned(8 + p)) << p;
  // Loads: the block's particle 7 stays 7, the cloth's particle 120 is 128.
  ASSERT_EQ(s.model.constant_forces.size(), 2u);
  EXPECT_EQ(s.model.constant_forces[0].particle, 7);
  EXPECT_EQ(s.model.constant_forces[0].force, Eigen::Vector3d(0, -0.1, 0));
  EXPECT_EQ(s.model.constant_forces[1].particle, 128);
  EXPECT_EQ(cloth.constant_forces.at(0).particle, 120);  // the body keeps its own numbering
  ASSERT_TRUE(s.model.gravity);
  EXPECT_EQ(*s.model.gravity, Eigen::Vector3d(0, -9.81, 0));
  EXPECT_EQ(s.model.viscous_drag, 0.0);
  EXPECT_FALSE(s.model.gravitation);
}

// A scene of one body: its world steps the scene's model, its state in the scene's numbering
// is the world's own (no copy), and ω_max from the scene alone is the world's, bit for bit.
TEST(OneBodyScene, ItsStateIsTheWorldsAndItsOmegaMaxTheSameWithoutAWorld) {
  const Scene s = load_scene(fs::path(RESSORT_SCENES_DIR) / "hanging_cloth.json");
  ASSERT_EQ(s.bodies.size(), 1u);
  const World world = scene::make_world(s, s.settings);
  State storage;
  EXPECT_EQ(&scene::scene_state(s, world, storage), &world.state());
  EXPECT_EQ(storage.x.cols(), 0);
  EXPECT_EQ(scene::scene_omega_max(s), world.omega_max());
}

TEST(TwoBodyScene, ItsWorldHasBothBodiesAndReadsInTheScenesNumbering) {
  const Scene s = load_scene(test_scenes / "two_bodies.json");
  World world = scene::make_world(s, s.settings);
  const std::vector<BodyId> ids = world.bodies();
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(world.state(ids[0]).x, s.initial.x.leftCols(s.bodies[0].size()));
  EXPECT_EQ(world.triangles(ids[1]).size(), 450u);
  EXPECT_EQ(scene::scene_state(s, world).x, s.initial.x);
  for (int n = 0; n < 20; ++n) ASSERT_TRUE(world.step().ok()) << n;
  const State state = scene::scene_state(s, world);
  EXPECT_EQ(state.x.leftCols(8), world.state(ids[0]).x);
  EXPECT_EQ(state.v.rightCols(256), world.state(ids[1]).v);
  EXPECT_EQ(state.step, 20);
  // Bodies exchange no potential energy: the scene's energy is the sum of the bodies', term by
  // term (two terms of a few joules: a sum of two rounds once).
  const Energy a = world.energy(ids[0]), b = world.energy(ids[1]);
  const Energy total = scene::scene_energy(s, world);
  EXPECT_EQ(total.kinetic, a.kinetic + b.kinetic);
  EXPECT_EQ(total.gravity, a.gravity + b.gravity);
  EXPECT_EQ(total.elastic, a.elastic + b.elastic);
  EXPECT_EQ(total.external, a.external + b.external);
  EXPECT_EQ(scene::scene_omega_max(s, world),
            std::max(world.omega_max(ids[0]), world.omega_max(ids[1])));
  // From the scene alone, before a world is built (run's warning): the same bits.
  EXPECT_EQ(scene::scene_omega_max(s), scene::scene_omega_max(s, world));
  {
    State storage;
    EXPECT_EQ(&scene::scene_state(s, world, storage), &storage);  // joined: into the storage
    EXPECT_EQ(storage.x, state.x);
  }

  // Started from another state: every body from its own columns.
  State start = s.initial;
  start.x.row(0).array() += 1.0;
  start.v.col(3) = Eigen::Vector3d(0, 0, 2);
  const World moved = scene::make_world(s, s.settings, start);
  EXPECT_EQ(scene::scene_state(s, moved).x, start.x);
  EXPECT_EQ(moved.state(moved.bodies()[0]).v.col(3), Eigen::Vector3d(0, 0, 2));
}

// ---------------------------------------------------------------------------------------------
// Scenes written by the tests

/// Two particle bodies the cases edit: body 0 a pinned pair, body 1 ("pair") another pair with a
/// load, pinned at its particle 1.
constexpr const char* two = R"({
  "integrator": "semi-implicit-euler", "dt": 0.001, "duration": 1, "frame_rate": 10,
  "forces": {"gravity": {"acceleration": [0, -9.81, 0]}},
  "bodies": [
    {"particles": [{"position": [0, 0, 0], "mass": 1}, {"position": [1, 0, 0], "mass": 2}],
     "pins": [0], "springs": [{"particles": [0, 1], "stiffness": 100}]},
    {"name": "pair",
     "particles": [{"position": [0, 2, 0], "mass": 3}, {"position": [1, 2, 0], "mass": 4}],
     "pins": [1], "springs": [{"particles": [1, 0], "stiffness": 50}],
     "forces": {"constant": [{"particle": 0, "force": [1, 0, 0]}]}}
  ]
})";

/// A fresh directory per test, removed afterwards.
class BodyFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("ressort_bodies_") + info->test_suite_name() + "_" +
                       info->name() + "_" + std::to_string(::getpid());
    std::replace(name.begin(), name.end(), '/', '_');  // parameterized names contain '/'
    dir_ = fs::temp_directory_path() / name;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  /// `two` with the first `from` replaced by `to`, written to <name>.json.
  fs::path variant(const std::string& name, const std::string& from, const std::string& to) const {
    std::string text = two;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "the two-body scene has no " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write(name + ".json", text);
  }

  fs::path dir_;
};

TEST_F(BodyFiles, TheJoinedModelRebasesEveryIndex) {
  const Scene s = load_scene(write("two.json", two));
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[0].name, "body0");  // no "name": body<k>
  EXPECT_EQ(s.bodies[1].name, "pair");
  EXPECT_EQ(s.bodies[1].first_particle, 2);
  ASSERT_EQ(s.model.size(), 4);
  EXPECT_EQ(s.model.mass, Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_TRUE(s.model.is_pinned(0));
  EXPECT_FALSE(s.model.is_pinned(1));
  EXPECT_FALSE(s.model.is_pinned(2));
  EXPECT_TRUE(s.model.is_pinned(3));  // body 1's particle 1
  ASSERT_EQ(s.model.springs.size(), 2u);
  EXPECT_EQ(s.model.springs[1].i, 3);
  EXPECT_EQ(s.model.springs[1].j, 2);
  EXPECT_EQ(s.model.springs[1].stiffness, 50.0);
  EXPECT_EQ(s.model.springs[1].rest_length, 1.0);  // the initial distance, within its body
  ASSERT_EQ(s.model.constant_forces.size(), 1u);
  EXPECT_EQ(s.model.constant_forces[0].particle, 2);
  EXPECT_EQ(s.initial.x.col(3), Eigen::Vector3d(1, 2, 0));
  // The bodies' own definitions keep their local indices, as World::add_body takes them.
  EXPECT_EQ(s.bodies[1].own.pins, std::vector<int>{1});
  EXPECT_EQ(scene::body_def(s, 1).springs.at(0).i, 1);
  EXPECT_FALSE(s.mesh);
  EXPECT_TRUE(scene::needs_body_world(s));
  EXPECT_FALSE(scene::bodies_collide(s));
}

TEST_F(BodyFiles, ABodiesListOfOneGivesTheSceneOfOneBody) {
  const Scene listed = load_scene(write("listed.json", R"({
    "integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "bodies": [{"name": "chain", "particles": [{"position": [0, 0, 0], "mass": 1},
                                               {"position": [1, 0, 0], "mass": 2}],
                "pins": [0], "springs": [{"particles": [0, 1], "stiffness": 7}],
                "forces": {"viscous_drag": {"coefficient": 0.5}}}]})"));
  const Scene plain = load_scene(write("plain.json", R"({
    "integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [0, 0, 0], "mass": 1}, {"position": [1, 0, 0], "mass": 2}],
    "pins": [0], "springs": [{"particles": [0, 1], "stiffness": 7}],
    "forces": {"viscous_drag": {"coefficient": 0.5}}})"));
  ASSERT_EQ(listed.bodies.size(), 1u);
  EXPECT_EQ(listed.bodies[0].name, "chain");
  EXPECT_EQ(plain.bodies[0].name, "plain");  // a scene of one body: the scene's name
  EXPECT_EQ(listed.model.mass, plain.model.mass);
  EXPECT_EQ(listed.model.pinned, plain.model.pinned);
  EXPECT_EQ(listed.model.springs.at(0).rest_length, plain.model.springs.at(0).rest_length);
  EXPECT_EQ(listed.model.viscous_drag, 0.5);
  EXPECT_EQ(listed.initial.x, plain.initial.x);
  EXPECT_FALSE(scene::needs_body_world(listed));  // the study world, as for `plain`
}

TEST_F(BodyFiles, EveryBodyWithTheSameDragGivesTheModelThatDrag) {
  std::string text = two;
  text.replace(text.find("\"pins\": [0]"), 11,
               "\"pins\": [0], \"forces\": {\"viscous_drag\": {\"coefficient\": 0.25}}");
  text.replace(text.find("\"forces\": {\"constant\""), 21,
               "\"forces\": {\"viscous_drag\": {\"coefficient\": 0.25}, \"constant\"");
  const Scene s = load_scene(write("drag.json", text));
  EXPECT_EQ(s.model.viscous_drag, 0.25);
  EXPECT_EQ(s.bodies[1].own.viscous_drag, 0.25);
}

TEST_F(BodyFiles, ASceneOfOneBodyTakesACollisionSection) {
  const Scene s = load_scene(write("self.json", R"({
    "integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [0, 0, 0], "mass": 1}, {"position": [1, 0, 0], "mass": 2}],
    "collision": {"self": true, "thickness": 0.01, "static_friction": 0.6,
                  "dynamic_friction": 0.3, "restitution": 0.2, "group": 2, "mask": 6}})"));
  const CollisionSettings& c = s.bodies.at(0).own.collision;
  EXPECT_FALSE(c.with_bodies);
  EXPECT_TRUE(c.self);
  EXPECT_EQ(c.thickness, 0.01);
  EXPECT_EQ(c.surface.static_friction, 0.6);
  EXPECT_EQ(c.surface.dynamic_friction, 0.3);
  EXPECT_EQ(c.surface.restitution, 0.2);
  EXPECT_EQ(c.group, 2u);
  EXPECT_EQ(c.mask, 6u);
  // A body that collides with itself is stepped in the world of bodies, not the study world.
  EXPECT_TRUE(scene::needs_body_world(s));
  // Without the section: off, CollisionSettings' defaults.
  const Scene off = load_scene(write("off.json", R"({
    "integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10,
    "particles": [{"position": [0, 0, 0], "mass": 1}]})"));
  EXPECT_FALSE(off.bodies.at(0).own.collision.with_bodies);
  EXPECT_EQ(off.bodies.at(0).own.collision.thickness, CollisionSettings{}.thickness);
  EXPECT_FALSE(scene::needs_body_world(off));
}

TEST_F(BodyFiles, MeshBodiesCarryTheirSurfaceAndEmbedding) {
  // A lattice jelly first (its surface rides the lattice: an embedding), then a particle body.
  const Scene s = load_scene(write("jelly.json", R"({
    "integrator": "semi-implicit-euler", "dt": 0.001, "duration": 0.01, "frame_rate": 100,
    "bodies": [
      {"name": "jelly", "mesh": {"file": ")" + (models / "jelly_cube.obj").string() +
                                                     R"(",
                "body": "jelly", "lattice_resolution": 2, "springs": {"structural": {"stiffness": 100}},
                "mass": {"total": 1}, "translation": [0, 1, 0]},
       "collision": {"with_bodies": true}},
      {"name": "bead", "particles": [{"position": [0, 0, 0], "mass": 1}],
       "collision": {"with_bodies": true}}]})"));
  const scene::SceneBody& jelly = s.bodies.at(0);
  ASSERT_TRUE(jelly.mesh);
  EXPECT_EQ(s.mesh, jelly.mesh);
  EXPECT_EQ(jelly.size(), 27);  // 3³ lattice nodes
  EXPECT_EQ(scene::body_def(s, 0).triangles, jelly.mesh->triangles);
  EXPECT_EQ(jelly.own.embedding.rows(), jelly.mesh->embedding.rows());
  EXPECT_EQ(jelly.own.embedding.cols(), 27);
  EXPECT_EQ(s.bodies.at(1).first_particle, 27);
  World world = scene::make_world(s, s.settings);
  EXPECT_EQ(world.surface_vertex_count(world.bodies()[0]), jelly.mesh->embedding.rows());
  for (int n = 0; n < 10; ++n) ASSERT_TRUE(world.step().ok()) << n;
}

TEST_F(BodyFiles, OverridesReachTheBodies) {
  const fs::path file = write("two.json", two);
  const Scene s = load_scene(
      file, std::vector<std::string>{"/bodies/1/springs/0/stiffness=400",
                                     "/bodies/0/collision/thickness=0.01",
                                     "/bodies/1/collision={\"with_bodies\": true}",
                                     "/bodies/-={\"particles\": [{\"position\": [5, 5, 5], "
                                     "\"mass\": 1}]}"});
  EXPECT_EQ(s.model.springs.at(1).stiffness, 400.0);
  EXPECT_EQ(scene::body_def(s, 1).springs.at(0).stiffness, 400.0);
  EXPECT_EQ(s.bodies.at(0).own.collision.thickness, 0.01);  // the missing object is created
  EXPECT_TRUE(s.bodies.at(1).own.collision.with_bodies);
  ASSERT_EQ(s.bodies.size(), 3u);  // appended with "-"
  EXPECT_EQ(s.bodies[2].first_particle, 4);
  EXPECT_EQ(s.model.size(), 5);
  // An override is checked like the file, under the body's pointer.
  EXPECT_EQ(load_error(file, {"/bodies/1/springs/0/stiffness=-1"}),
            "two.json: /bodies/1/springs/0/stiffness: must be > 0, got -1 (spring stiffness k "
            "in N/m, > 0, e.g. 100)");
  EXPECT_EQ(load_error(file, {"/bodies/1/collision/restitution=2"}),
            "two.json: /bodies/1/collision/restitution: must be <= 1 (a bounce cannot add "
            "energy), got 2 (restitution e in [0, 1], default 0)");
}

TEST_F(BodyFiles, AMeshBodyNamesItsOwnPointers) {
  const std::string cloth = (models / "cloth_tri_16x16.obj").string();
  const std::string head =
      R"({"integrator": "rk4", "dt": 0.001, "duration": 1, "frame_rate": 10, "bodies": [)"
      R"({"particles": [{"position": [0, 5, 0], "mass": 1}]}, )";
  const std::string mesh = R"("springs": {"structural": {"stiffness": 100}}, "mass": {"total": 1})";
  EXPECT_EQ(
      load_error(write("missing.json", head + R"({"mesh": {"file": "nope.obj", )" + mesh + "}}]}")),
      "missing.json: /bodies/1/mesh/file: nope.obj: no such file (check the path: " +
          (dir_ / "nope.obj").string() + ")");
  EXPECT_EQ(
      load_error(write("both.json", head + R"({"pins": [0], "mesh": {"file": ")" + cloth + "\", " +
                                        mesh + "}}]}")),
      "both.json: /bodies/1/pins: a body with a \"mesh\" takes its particles, pins and springs "
      "from it, got [0] (remove it, or use /bodies/1/mesh/pins and /bodies/1/mesh/springs)");
  // Self-collision thicker than half the shortest edge (1/15 m) would push the cloth apart:
  // World::add_body's rule, under the body's pointer.
  EXPECT_EQ(load_error(
                write("thick.json", head + R"({"mesh": {"file": ")" + cloth + "\", " + mesh +
                                        R"(}, "collision": {"self": true, "thickness": 0.05}}]})")),
            "thick.json: /bodies/1/collision/thickness: must be below half the shortest surface "
            "edge (0.0333333 m) for self-collision, got 0.05 (a thinner collision thickness, or a "
            "finer mesh)");
}

/// One bad two-body scene: the edit of `two` and the whole message it must give.
class BadBodies : public BodyFiles, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadBodies, GiveTheirOneLineMessage) {
  const BadCase& c = GetParam();
  EXPECT_EQ(load_error(variant(c.name, c.from, c.to)), c.message);
}

#define RANGE_FIX "(there are 2 particle(s), numbered 0 to 1)"
#define BOTH_FIX                                                                                   \
  "(move it into a body of /bodies, or remove /bodies; the keys of one body are particles, pins, " \
  "springs, mesh, forces and collision)"

const BadCase bad_body_cases[] = {
    // Both forms at once: a top-level body key beside "bodies".
    {"both_particles", "\"bodies\"",
     "\"particles\": [{\"position\": [0, 0, 0], \"mass\": 1}], \"bodies\"",
     "both_particles.json: /particles: a scene with \"bodies\" describes each body in that list, "
     "got [{\"mass\":1,\"position\":[0,0,0]}] " BOTH_FIX},
    {"both_mesh", "\"bodies\"", "\"mesh\": {\"file\": \"cloth.obj\"}, \"bodies\"",
     "both_mesh.json: /mesh: a scene with \"bodies\" describes each body in that list, got "
     "{\"file\":\"cloth.obj\"} " BOTH_FIX},
    {"both_pins", "\"bodies\"", "\"pins\": [0], \"bodies\"",
     "both_pins.json: /pins: a scene with \"bodies\" describes each body in that list, got "
     "[0] " BOTH_FIX},
    {"both_collision", "\"bodies\"", "\"collision\": {\"with_bodies\": true}, \"bodies\"",
     "both_collision.json: /collision: a scene with \"bodies\" describes each body in that list, "
     "got {\"with_bodies\":true} " BOTH_FIX},
    {"world_drag", "\"gravity\"", "\"viscous_drag\": {\"coefficient\": 1}, \"gravity\"",
     "world_drag.json: /forces/viscous_drag: is a body's force in a scene with \"bodies\", got "
     "{\"coefficient\":1} (move it to /bodies/k/forces/viscous_drag of the body it acts on)"},
    // The engine's validator, under the body's pointer.
    {"body_stiffness", "\"stiffness\": 50", "\"stiffness\": -5",
     "body_stiffness.json: /bodies/1/springs/0/stiffness: must be > 0, got -5 (spring stiffness k "
     "in N/m, > 0, e.g. 100)"},
    {"body_mass", "\"mass\": 4", "\"mass\": 0",
     "body_mass.json: /bodies/1/particles/1/mass: must be > 0, got 0 (mass in kg, > 0)"},
    {"body_spring_range", "[1, 0]", "[2, 0]",
     "body_spring_range.json: /bodies/1/springs/0/particles/0: particle index out of range, got "
     "2 " RANGE_FIX},
    {"body_pin_range", "\"pins\": [1]", "\"pins\": [3]",
     "body_pin_range.json: /bodies/1/pins/0: particle index out of range, got 3 " RANGE_FIX},
    {"body_load_range", "\"particle\": 0", "\"particle\": 2",
     "body_load_range.json: /bodies/1/forces/constant/0/particle: particle index out of range, "
     "got 2 " RANGE_FIX},
    {"body_friction", "\"name\": \"pair\",",
     "\"name\": \"pair\", \"collision\": {\"static_friction\": 0.2, \"dynamic_friction\": 0.5},",
     "body_friction.json: /bodies/1/collision/dynamic_friction: must be <= static_friction (0.2), "
     "got 0.5 (μd <= μs: lower dynamic_friction or raise static_friction)"},
    {"body_thickness", "\"name\": \"pair\",",
     "\"name\": \"pair\", \"collision\": {\"thickness\": 0},",
     "body_thickness.json: /bodies/1/collision/thickness: must be > 0, got 0 (distance kept "
     "between surfaces in m, > 0, e.g. 0.005)"},
    // Read for types and shapes.
    {"body_group", "\"name\": \"pair\",", "\"name\": \"pair\", \"collision\": {\"group\": -1},",
     "body_group.json: /bodies/1/collision/group: must be an integer in [0, 4294967295], got -1 "
     "(the groups the body belongs to, a 32-bit mask, default 1)"},
    {"body_collision_key", "\"name\": \"pair\",",
     "\"name\": \"pair\", \"collision\": {\"on\": true},",
     "body_collision_key.json: /bodies/1/collision/on: unknown key, got true (allowed keys: "
     "with_bodies, self, thickness, static_friction, dynamic_friction, restitution, group, mask)"},
    {"body_self_not_boolean", "\"name\": \"pair\",",
     "\"name\": \"pair\", \"collision\": {\"self\": 1},",
     "body_self_not_boolean.json: /bodies/1/collision/self: must be true or false, got 1 (true to "
     "collide with itself (elements sharing no vertex))"},
    {"body_unknown_key", "\"name\": \"pair\",", "\"name\": \"pair\", \"dt\": 0.01,",
     "body_unknown_key.json: /bodies/1/dt: unknown key, got 0.01 (allowed keys: name, particles, "
     "pins, springs, mesh, forces, collision)"},
    {"body_gravity", "\"forces\": {\"constant\"",
     "\"forces\": {\"gravity\": {\"acceleration\": [0, -1, 0]}, \"constant\"",
     "body_gravity.json: /bodies/1/forces/gravity: is the world's, not a body's: it acts on every "
     "body, got {\"acceleration\":[0,-1,0]} (move it to /forces/gravity at the top level of the "
     "scene)"},
    {"name_twice", "\"name\": \"pair\"", "\"name\": \"body0\"",
     "name_twice.json: /bodies/1/name: is the name of /bodies/0 too, got \"body0\" (give each "
     "body its own name)"},
    // What the joined model cannot say.
    {"different_drag", "\"forces\": {\"constant\"",
     "\"forces\": {\"viscous_drag\": {\"coefficient\": 0.1}, \"constant\"",
     "different_drag.json: /bodies/1/forces/viscous_drag: differs from the drag of /bodies/0, 0 "
     "N·s/m, got 0.1 (the scene's model has one viscous drag for every particle: give every body "
     "the same coefficient, or none)"},
    {"gravitation", "\"forces\": {\"constant\"", "\"forces\": {\"gravitation\": {}, \"constant\"",
     "gravitation.json: /bodies/1/forces/gravitation: is not supported in a scene of several "
     "bodies, got {} (pairwise gravitation acts within one network: give the gravitating "
     "particles a scene of their own)"},
};

INSTANTIATE_TEST_SUITE_P(Loader, BadBodies, ::testing::ValuesIn(bad_body_cases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.name);
                         });

TEST_F(BodyFiles, AnEmptyOrMissingBodiesListIsRefused) {
  const std::string head = R"({"integrator": "rk4", "dt": 0.01, "duration": 1, "frame_rate": 10, )";
  EXPECT_EQ(load_error(write("empty.json", head + R"("bodies": []})")),
            "empty.json: /bodies: must have at least 1 element(s), got [] (an array of bodies, "
            "each described as a scene of one body is, plus an optional \"name\")");
  EXPECT_EQ(load_error(write("object.json", head + R"("bodies": {}})")),
            "object.json: /bodies: must be an array, got {} (an array of bodies, each described "
            "as a scene of one body is, plus an optional \"name\")");
  EXPECT_EQ(load_error(write("nothing.json", head + R"("bodies": [{"name": "x"}]})")),
            "nothing.json: /bodies/0/particles: required key is missing (an array of particles "
            "{\"position\": [x, y, z], \"mass\": m})");
}

}  // namespace
