// World::checkpoint() and World::restore() (engine/README.md §12, "Checkpoints"): a world
// restored from a checkpoint into a freshly built one takes the same steps bit for bit as the
// world it came from, with every integrator, while contacts with a floor come and go, and
// while a jelly cube rests and slides on a cloth (contact between bodies: the collision solver's
// pairs and warm starts are in the checkpoint); what a checkpoint does not hold is refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "networks.hpp"
#include "ressort/checkpoint.hpp"
#include "world_fixtures.hpp"

namespace ressort {
namespace {

// A 6×6 cloth pinned at one corner 1 cm above a floor (friction), swirling down onto it:
// Störmer–Verlet's and leapfrog's history restart at every contact step and run between them,
// implicit Euler's warm start and constrained re-solve are in play.
World cloth_on_floor(Integrator integrator) {
  Model model;
  State s;
  s.x = test::add_cloth_grid(model, 6, 0.5, 0.01, 0.1, 20.0, 0.01, /*bending=*/true);
  s.v = Eigen::Matrix3Xd::Zero(3, s.x.cols());
  for (int i = 0; i < s.x.cols(); ++i) s.v.col(i) = Eigen::Vector3d(-s.x(2, i), -0.5, s.x(0, i));
  model.pinned.assign(static_cast<std::size_t>(s.x.cols()), false);
  model.pinned[0] = true;
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  model.colliders.push_back(Collider{Plane{Eigen::Vector3d::UnitY(), 0.0}, {0.5, 0.4, 0.0}});
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = 2.5e-4;  // hω_max = 0.04: explicit Euler's energy grows by 1.7 in 300 steps
  return World(std::move(model), std::move(s), settings);
}

bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && (a.array() == b.array()).all();
}

TEST(WorldCheckpoint, ARestoredWorldStepsAsTheOriginalBitForBit) {
  for (Integrator i : all_integrators()) {
    SCOPED_TRACE(std::string(integrator_name(i)));
    World a = cloth_on_floor(i);
    // Before the cloth lands (at about step 60): Störmer–Verlet's and leapfrog's history is
    // valid, and in the checkpoint.
    ASSERT_TRUE(test::run(a, 30));
    EXPECT_EQ(a.contact_count(), 0);
    const Checkpoint c = a.checkpoint();
    int contacts = 0;
    for (int n = 0; n < 270; ++n) {
      ASSERT_TRUE(a.step().ok());
      contacts += a.contact_count();
    }
    EXPECT_GT(contacts, 0);  // the floor is touched after the checkpoint

    World b = cloth_on_floor(i);  // built again, at t = 0, then restored
    b.restore(c);
    EXPECT_EQ(b.time(), c.time);
    EXPECT_EQ(b.step_count(), 30);
    ASSERT_TRUE(test::run(b, 270));
    EXPECT_TRUE(same_bits(a.state().x, b.state().x));
    EXPECT_TRUE(same_bits(a.state().v, b.state().v));
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.step_count(), b.step_count());
    EXPECT_TRUE(same_bits(a.contact_forces(), b.contact_forces()));
    EXPECT_EQ(a.solver_stats().total_iterations, b.solver_stats().total_iterations);
  }
}

// A 3×3×3 jelly cube (0.5 kg, 8 cm) 6 mm above a pinned 9×9 cloth sheet, thrown sideways
// along it: it lands at step 80 (the pair keeps 4 mm) and slides with friction, in resting
// contact from there on, so that the pairs' warm-started impulses carry from step to step (the
// checkpoint at step 200). Both bodies collide with bodies; h = 2.5e-4 s.
World jelly_on_sheet(Integrator integrator) {
  BodyDef sheet = test::cloth_def(9, 1.0, 0.0, 500.0, 0.05);
  for (int i = 0; i < sheet.size(); ++i) sheet.pins.push_back(i);
  BodyDef jelly = test::jelly_cube_def(3, 0.08, {-0.04, 0.006, -0.04}, 0.5, 500.0, 0.5);
  jelly.velocities = Eigen::Matrix3Xd::Zero(3, jelly.size());
  jelly.velocities.row(0).setConstant(0.3);
  jelly.velocities.row(2).setConstant(0.1);
  for (BodyDef* d : {&sheet, &jelly}) {
    d->collision.with_bodies = true;
    d->collision.thickness = 0.004;
    d->collision.surface = {0.4, 0.3, 0.0};
  }
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = 2.5e-4;
  World world(settings, Eigen::Vector3d(0.0, -9.81, 0.0));
  world.add_body(sheet);
  world.add_body(jelly);
  return world;
}

bool same_stats(const CollisionStats& a, const CollisionStats& b) {
  return a.proximity == b.proximity && a.contact_sweeps == b.contact_sweeps && a.ccd == b.ccd &&
         a.ccd_passes == b.ccd_passes && a.zone_rounds == b.zone_rounds &&
         a.zone_particles == b.zone_particles;
}

TEST(WorldCheckpoint, BodiesInContactRestoreToTheSameStepsBitForBit) {
  for (Integrator i : all_integrators()) {
    SCOPED_TRACE(std::string(integrator_name(i)));
    World a = jelly_on_sheet(i);
    ASSERT_TRUE(test::run(a, 199));
    const std::int64_t before = a.collision_stats().proximity;
    ASSERT_TRUE(a.step().ok());
    // In contact at the checkpoint: the last step had proximity contacts, and their impulses of
    // that step (the next one's warm start) are in it.
    EXPECT_GT(a.collision_stats().proximity, before);
    const Checkpoint c = a.checkpoint();
    EXPECT_EQ(c.collision.bodies, (std::vector<int>{0, 1}));
    EXPECT_TRUE(c.collision.candidates_valid);
    const auto warm = [&](const std::vector<CollisionPair>& pairs) {
      return std::count_if(pairs.begin(), pairs.end(), [&](const CollisionPair& p) {
        return p.solve == c.collision.solves && p.normal > 0.0;
      });
    };
    EXPECT_GT(warm(c.collision.vertex_triangle) + warm(c.collision.edge_edge), 0);
    ASSERT_TRUE(test::run(a, 200));

    World b = jelly_on_sheet(i);  // built again, at t = 0, then restored
    b.restore(c);
    EXPECT_TRUE(same_stats(b.collision_stats(), c.collision.stats));
    ASSERT_TRUE(test::run(b, 200));
    const std::vector<BodyId> ia = a.bodies(), ib = b.bodies();
    ASSERT_EQ(ia.size(), 2u);
    for (std::size_t k = 0; k < ia.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_TRUE(same_bits(a.state(ia[k]).x, b.state(ib[k]).x));
      EXPECT_TRUE(same_bits(a.state(ia[k]).v, b.state(ib[k]).v));
      EXPECT_TRUE(same_bits(a.contact_forces(ia[k]), b.contact_forces(ib[k])));
    }
    EXPECT_EQ(a.step_count(), b.step_count());
    EXPECT_TRUE(same_stats(a.collision_stats(), b.collision_stats()));
    EXPECT_EQ(a.solver_stats().total_iterations, b.solver_stats().total_iterations);
    // The jelly is still on the sheet (it has not slid off its 1 m side nor fallen through).
    const Eigen::Matrix3Xd& x = a.state(ia[1]).x;
    EXPECT_GT(x.row(1).minCoeff(), 0.0);
    EXPECT_LT(x.row(1).minCoeff(), 0.01);
  }
}

// Collision pairs that are not of the restoring world's surfaces are refused, changing nothing.
TEST(WorldCheckpoint, CollisionPairsOfOtherSurfacesAreRefused) {
  World a = jelly_on_sheet(Integrator::semi_implicit_euler);
  ASSERT_TRUE(test::run(a, 100));
  const Checkpoint c = a.checkpoint();
  ASSERT_FALSE(c.collision.vertex_triangle.empty());
  World b = jelly_on_sheet(Integrator::semi_implicit_euler);
  const State before = b.state(b.bodies()[1]);
  Checkpoint boxes = c;
  boxes.collision.loose_boxes.pop_back();
  EXPECT_THROW(b.restore(boxes), std::invalid_argument);
  Checkpoint pair = c;
  pair.collision.vertex_triangle.front().primitives[1] = 1 << 20;
  EXPECT_THROW(b.restore(pair), std::invalid_argument);
  Checkpoint body = c;
  body.collision.bodies = {0, 2};
  EXPECT_THROW(b.restore(body), std::invalid_argument);
  Checkpoint collided = c;
  collided.bodies[1].collided.clear();
  EXPECT_THROW(b.restore(collided), std::invalid_argument);
  EXPECT_TRUE(same_bits(b.state(b.bodies()[1]).x, before.x));
  EXPECT_EQ(b.step_count(), 0);
  b.restore(c);  // the checkpoint itself is fine
  EXPECT_EQ(b.step_count(), 100);
}

TEST(WorldCheckpoint, WhatItDoesNotHoldIsRefused) {
  World a = cloth_on_floor(Integrator::leapfrog);
  ASSERT_TRUE(test::run(a, 10));
  const Checkpoint c = a.checkpoint();
  World other = cloth_on_floor(Integrator::rk4);
  const State before = other.state();
  EXPECT_THROW(other.restore(c), std::invalid_argument);  // another integrator
  EXPECT_TRUE(same_bits(other.state().x, before.x));      // and nothing changed
  Checkpoint fewer = c;
  fewer.bodies[0].state.x.conservativeResize(3, 3);
  World same = cloth_on_floor(Integrator::leapfrog);
  EXPECT_THROW(same.restore(fewer), std::invalid_argument);  // arrays of another size
  a.set_force(a.bodies().front(), 3, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_THROW(static_cast<void>(a.checkpoint()), std::logic_error);  // an input
}

}  // namespace
}  // namespace ressort
