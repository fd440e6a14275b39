// What plan_bullet_mapping() decides, and that what Bullet cannot represent is said, not hidden.
#include <gtest/gtest.h>

#include <algorithm>

#include "networks.hpp"
#include "ressort/compare/bullet_mapping.hpp"
#include "ressort/compare/run_spec.hpp"

namespace ressort::compare {
namespace {

using test::mentions;

TEST(BulletMapping, OneStiffnessIsExact) {
  const test::Cloth cloth(8);
  for (BulletMode mode : {BulletMode::deformable_implicit, BulletMode::deformable_explicit}) {
    const BulletMapping m = plan_bullet_mapping(cloth.model, cloth.start, 1e-3, mode);
    EXPECT_TRUE(m.limitations.empty()) << bullet_mode_name(mode);
    EXPECT_EQ(m.stiffness, 1000.0);
    EXPECT_EQ(m.links.size(), cloth.model.springs.size());
  }
}

// Two stiffnesses with one damping: the second becomes Bullet's bending links; a third cannot
// be represented in the deformable world and is reported with what it was given.
TEST(BulletMapping, PerSpringStiffnessIsReported) {
  test::Cloth cloth(8, 1000.0, 0.0, 100.0);
  BulletMapping m =
      plan_bullet_mapping(cloth.model, cloth.start, 1e-3, BulletMode::deformable_implicit);
  EXPECT_EQ(m.bending_stiffness, 100.0);
  EXPECT_TRUE(m.limitations.empty());
  cloth.model.springs[0].stiffness = 7.0;
  m = plan_bullet_mapping(cloth.model, cloth.start, 1e-3, BulletMode::deformable_implicit);
  ASSERT_EQ(m.limitations.size(), 1u);
  EXPECT_NE(m.limitations[0].find("k = 7 N/m"), std::string::npos) << m.limitations[0];
  EXPECT_EQ(m.links[0].stiffness, 1000.0);
  // The classic world keeps every k (one material per link).
  m = plan_bullet_mapping(cloth.model, cloth.start, 1e-3, BulletMode::classic);
  EXPECT_EQ(m.links[0].stiffness, 7.0);
}

// μs ≠ μd: Bullet has one coefficient; resting at t = 0 picks μs, arriving picks μd.
TEST(BulletMapping, FrictionRegimeIsChosenAndReported) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(1, 1.0);
  model.gravity = Eigen::Vector3d(0, -9.81, 0);
  Collider floor;
  floor.shape = Plane{};
  floor.surface = {0.5, 0.3, 0.2};
  model.colliders.push_back(floor);
  State start;
  start.x = Eigen::Matrix3Xd::Zero(3, 1);
  start.v = Eigen::Matrix3Xd::Zero(3, 1);
  BulletMapping m = plan_bullet_mapping(model, start, 1e-3, BulletMode::deformable_implicit);
  EXPECT_EQ(m.friction[0], 0.5);
  EXPECT_TRUE(mentions(m.limitations, "μs = 0.5 ≠ μd = 0.3"));
  EXPECT_TRUE(mentions(m.limitations, "restitution"));
  EXPECT_TRUE(mentions(m.limitations, "collision margin"));
  start.x(1, 0) = 1.0;  // above the floor: it arrives moving
  m = plan_bullet_mapping(model, start, 1e-3, BulletMode::deformable_implicit);
  EXPECT_EQ(m.friction[0], 0.3);
}

TEST(BulletMapping, UnrepresentableForcesAreReported) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(2, 1.0);
  model.viscous_drag = 0.5;
  model.gravitation = Gravitation{};
  model.constant_forces.push_back({1, Eigen::Vector3d(1, 0, 0)});
  State start;
  start.x = Eigen::Matrix3Xd::Identity(3, 2);
  start.v = Eigen::Matrix3Xd::Zero(3, 2);
  const BulletMapping implicit =
      plan_bullet_mapping(model, start, 0.01, BulletMode::deformable_implicit);
  EXPECT_TRUE(mentions(implicit.limitations, "gravitation"));
  EXPECT_TRUE(mentions(implicit.limitations, "constant load"));
  EXPECT_TRUE(mentions(implicit.limitations, "discards m_cfg.drag"));
  EXPECT_EQ(implicit.drag, 0.0);
  const BulletMapping explicit_ =
      plan_bullet_mapping(model, start, 0.01, BulletMode::deformable_explicit);
  EXPECT_DOUBLE_EQ(explicit_.drag, 0.5 * 0.01 / 1.0);  // ν h / m̄
  const BulletMapping classic = plan_bullet_mapping(model, start, 0.01, BulletMode::classic);
  EXPECT_TRUE(classic.constant_loads);
  EXPECT_FALSE(mentions(classic.limitations, "constant load"));
}

TEST(RunSpec, ListsAreParsedOrRejectedWithOneLine) {
  std::string error;
  const auto ours = parse_integrator_list("rk4,implicit-euler-predicted", error);
  ASSERT_TRUE(ours);
  ASSERT_EQ(ours->size(), 2u);
  EXPECT_EQ((*ours)[1].id(), "ressort:implicit-euler-predicted");
  EXPECT_FALSE(parse_integrator_list("rk4,verlet", error));
  EXPECT_NE(error.find("unknown integrator \"verlet\""), std::string::npos) << error;
  EXPECT_FALSE(parse_integrator_list("rk4,,leapfrog", error));
  EXPECT_FALSE(parse_integrator_list("rk4,rk4", error));
  EXPECT_NE(error.find("twice"), std::string::npos) << error;
  EXPECT_FALSE(parse_bullet_list("deformable-implicit,softbody", error));
  EXPECT_NE(error.find("unknown mode \"softbody\""), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  const auto none = parse_bullet_list("none", error);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace ressort::compare
