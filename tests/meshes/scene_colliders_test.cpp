// Colliders in scene files: every shape and surface key is read, defaults apply, and each bad
// collider gives its one-line message naming the JSON pointer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ressort/scene/scene_loader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ressort;
using namespace ressort::scene;

const fs::path incline_scene = fs::path(RESSORT_SCENES_DIR) / "incline.json";

std::string load_error(const std::vector<std::string>& overrides) {
  try {
    load_scene(incline_scene, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(loaded)";
}

Collider only_collider(const std::vector<std::string>& overrides = {}) {
  const Scene scene = load_scene(incline_scene, overrides);
  EXPECT_EQ(scene.model.colliders.size(), 1u);
  return scene.model.colliders.at(0);
}

TEST(SceneColliders, InclineSceneHasTheIssueValues) {
  const Collider c = only_collider();
  const auto* plane = std::get_if<Plane>(&c.shape);
  ASSERT_NE(plane, nullptr);
  const double a = 20.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(plane->normal.x(), std::sin(a), 1e-15);
  EXPECT_NEAR(plane->normal.y(), std::cos(a), 1e-15);
  EXPECT_EQ(plane->offset, 0.0);
  EXPECT_EQ(c.surface.static_friction, 0.5);
  EXPECT_EQ(c.surface.dynamic_friction, 0.3);
  EXPECT_EQ(c.surface.restitution, 0.0);
  EXPECT_EQ(c.velocity, Eigen::Vector3d::Zero());
}

TEST(SceneColliders, EveryShapeIsRead) {
  const auto with = [](const std::string& json) {
    return std::vector<std::string>{"/colliders/0=" + json};
  };
  const Plane p = std::get<Plane>(
      only_collider(with(R"({"plane": {"normal": [0, 2, 0], "point": [0, -1, 0]}})")).shape);
  EXPECT_EQ(p.normal, Eigen::Vector3d::UnitY());  // normalized
  EXPECT_EQ(p.offset, -1.0);
  const Sphere s = std::get<Sphere>(
      only_collider(with(R"({"sphere": {"center": [1, 2, 3], "radius": 0.5}})")).shape);
  EXPECT_EQ(s.center, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.radius, 0.5);
  const Box b = std::get<Box>(
      only_collider(
          with(
              R"({"box": {"center": [0, 1, 0], "half_extents": [1, 2, 3], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}}})"))
          .shape);
  EXPECT_EQ(b.half_extents, Eigen::Vector3d(1, 2, 3));
  EXPECT_LT((b.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  const Capsule c = std::get<Capsule>(
      only_collider(with(R"({"capsule": {"a": [2, 0, 0], "b": [2, 1, 0], "radius": 0.25}})"))
          .shape);  // beside the block at the origin, which must not start inside it
  EXPECT_EQ(c.b, Eigen::Vector3d(2, 1, 0));
  EXPECT_EQ(c.radius, 0.25);
  const Collider moving = only_collider(
      with(R"({"plane": {"normal": [0, 1, 0]}, "velocity": [1, 0, 0], "restitution": 0.7})"));
  EXPECT_EQ(moving.velocity, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(moving.surface.restitution, 0.7);
  EXPECT_EQ(moving.surface.static_friction, 0.0);  // frictionless unless said
}

TEST(SceneColliders, BadCollidersGiveOneLineMessages) {
  const struct {
    std::vector<std::string> overrides;
    std::string message;
  } cases[] = {
      {{"/colliders/0/dynamic_friction=0.6"},
       "incline.json: /colliders/0/dynamic_friction: must be <= static_friction (0.5), got 0.6 "
       "(μd <= μs: lower dynamic_friction or raise static_friction)"},
      {{"/colliders/0/restitution=1.5"},
       "incline.json: /colliders/0/restitution: must be <= 1 (a bounce cannot add energy), got 1.5 "
       "(restitution e in [0, 1], default 0)"},
      {{"/colliders/0/sphere={\"center\": [0, 0, 0], \"radius\": 1}"},
       "incline.json: /colliders/0: has two shapes, incline and sphere"},
      {{"/colliders/0={\"static_friction\": 0.5}"}, "incline.json: /colliders/0: has no shape"},
      {{"/colliders/0/incline/angle_deg=90"},
       "incline.json: /colliders/0/incline/angle_deg: must be in [0, 90) degrees, got 90"},
      {{"/colliders/0={\"plane\": {\"normal\": [0, 0, 0]}}"},
       "incline.json: /colliders/0/plane/normal: must not be the zero vector, got [0,0,0]"},
      {{"/colliders/0={\"sphere\": {\"center\": [0, 0, 0], \"radius\": -1}}"},
       "incline.json: /colliders/0/sphere/radius: must be > 0, got -1"},
      {{"/colliders/0/friction=0.5"}, "incline.json: /colliders/0/friction: unknown key"},
  };
  for (const auto& c : cases) {
    const std::string message = load_error(c.overrides);
    EXPECT_EQ(message.rfind(c.message, 0), 0u) << message << "\nexpected to start with\n"
                                               << c.message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// A body that starts inside a collider (engine/README.md §8.6): jelly_drop.json's 6×6×6 lattice
// cube of 0.2 m centred on the floor, half of it below, is refused naming the collider, the body
// and how many particles; with push_out_of_colliders those particles start on the floor, directly
// above where they were, and the others where they were, bit for bit.
TEST(SceneColliders, ABodyStartingInsideAColliderIsRefusedOrPushedOut) {
  const fs::path jelly = fs::path(RESSORT_SCENES_DIR) / "jelly_drop.json";
  const std::vector<std::string> centred = {"/mesh/translation/1=0"};
  try {
    load_scene(jelly, centred);
    ADD_FAILURE() << "loaded";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("jelly_drop.json: /colliders/0: 108 of the 216 particles of body "
                      "'jelly_drop' start inside this collider (the deepest 0.1 m below its "
                      "surface)",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("set /push_out_of_colliders to true"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  std::vector<std::string> free = centred;
  free.push_back("/colliders=[]");
  const Scene before = load_scene(jelly, free);
  std::vector<std::string> pushed = centred;
  pushed.push_back("/push_out_of_colliders=true");
  const Scene after = load_scene(jelly, pushed);
  ASSERT_EQ(after.initial.x.cols(), before.initial.x.cols());
  int moved = 0;
  for (Eigen::Index i = 0; i < before.initial.x.cols(); ++i) {
    const Eigen::Vector3d x0 = before.initial.x.col(i), x = after.initial.x.col(i);
    if (x0.y() >= 0.0) {
      EXPECT_EQ(x, x0) << i;
    } else {
      ++moved;
      // The floor's normal is +y: x − d n changes y only, to y − (y − 0) = 0 exactly.
      EXPECT_EQ(x, Eigen::Vector3d(x0.x(), 0.0, x0.z())) << i;
    }
    EXPECT_EQ(scene::body_def(after, 0).positions.col(i), x) << i;
  }
  EXPECT_EQ(moved, 108);

  // Resting exactly on the floor is not inside (the cube's bottom at y = 0).
  const std::vector<std::string> resting = {"/mesh/translation/1=0.1"};
  EXPECT_NO_THROW(load_scene(jelly, resting));

  // Pushed out of a ceiling at y = 0.55 into a floor at y = 0.58: still inside the ceiling.
  const std::vector<std::string> overlap = {
      "/colliders/0={\"plane\": {\"normal\": [0, -1, 0], \"point\": [0, 0.55, 0]}}",
      "/colliders/1={\"plane\": {\"normal\": [0, 1, 0], \"point\": [0, 0.58, 0]}}",
      "/push_out_of_colliders=true"};
  try {
    load_scene(jelly, overlap);
    ADD_FAILURE() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/colliders/0: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("are still inside this collider"), std::string::npos)
        << e.what();
  }
}

}  // namespace
