// World::checkpoint() and World::restore() (engine/README.md §12, "Checkpoints"): a world
// restored from a checkpoint into a freshly built one takes the same steps bit for bit as the
// world it came from, with every integrator, while contacts with a floor come and go; what a
// checkpoint does not hold is refused.
#include <gtest/gtest.h>

#include "networks.hpp"
#include "ressort/checkpoint.hpp"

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
