// The blow-up guard: NaN and runaway positions never reach state(), the world stops and says why.
#include <gtest/gtest.h>

#include <limits>

#include "networks.hpp"

namespace ressort {
namespace {

// A spring so stiff that one explicit step overflows to infinity and then NaN.
TEST(Guard, NonFiniteValuesStayOut) {
  Model model;
  model.mass = Eigen::Vector2d(1.0, 1.0);
  model.springs.push_back({0, 1, 1.0, 1e300, 0.0});
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2);
  x(0, 1) = 3.0;
  for (Integrator i : all_integrators()) {
    World w = test::make_world(model, x, Eigen::Matrix3Xd::Zero(3, 2), i, 1e10);
    StepStatus status;
    for (int n = 0; n < 50 && status.ok(); ++n) status = w.step();
    ASSERT_FALSE(status.ok()) << integrator_name(i);
    EXPECT_TRUE(w.state().x.allFinite() && w.state().v.allFinite()) << integrator_name(i);
    // A refused world stays refused, with the same diagnosis.
    const std::int64_t at = w.state().step;
    EXPECT_EQ(w.step().step, status.step);
    EXPECT_EQ(w.state().step, at);
  }
}

TEST(Guard, RunawayPositionIsOutOfBounds) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(1, 1.0);
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 1);
  v(2, 0) = 1e9;  // m/s: 1e10 m is crossed after 10 s
  WorldSettings settings;
  settings.dt = 1.0;
  World w(model, State{Eigen::Matrix3Xd::Zero(3, 1), v, 0.0, 0}, settings);
  StepStatus status;
  for (int n = 0; n < 20 && status.ok(); ++n) status = w.step();
  EXPECT_EQ(status.outcome, StepOutcome::out_of_bounds);
  EXPECT_EQ(status.step, 11);
  EXPECT_EQ(status.particle, 0);
  EXPECT_DOUBLE_EQ(w.state().x(2, 0), 1e10);
}

TEST(Guard, SetStateClearsARefusal) {
  const test::Oscillator osc;
  World w = osc.world(Integrator::leapfrog, 0.201);
  StepStatus status;
  for (int n = 0; n < 1000 && status.ok(); ++n) status = w.step();
  ASSERT_FALSE(status.ok());
  State s = w.state();
  w.set_dt(0.01);
  w.set_state(s);
  EXPECT_TRUE(w.status().ok());
  EXPECT_TRUE(test::run(w, 100));
}

// Off means off: a benchmark can time the bare step.
TEST(Guard, DisabledGuardChecksNothing) {
  const test::Oscillator osc;
  World w = osc.world(Integrator::explicit_euler, 0.5, /*guard=*/false);
  EXPECT_TRUE(test::run(w, 100));
  EXPECT_GT(w.energy().total(), 1e50);
}

// An infinite energy factor keeps only the refusal of an energy that overflowed: explicit Euler on
// the oscillator at h ω = 5 (|μ| = √26 per step) runs on while its energy grows, and is stopped
// at the first step whose energy is no longer finite, with positions and velocities still finite
// (the velocity squared overflows first: |v| passes 1.3e154 m/s). ressort run uses this when a
// scene turns its guard off.
TEST(Guard, InfiniteEnergyFactorRefusesOnlyAnOverflowedEnergy) {
  const test::Oscillator osc;
  World w = osc.world(Integrator::explicit_euler, 0.5);
  WorldSettings s = w.settings();
  s.guard.energy_factor = std::numeric_limits<double>::infinity();
  s.guard.max_coordinate = std::numeric_limits<double>::max();
  World unguarded(w.model(), w.state(), s);
  StepStatus status;
  int steps = 0;
  for (; steps < 1000 && status.ok(); ++steps) status = unguarded.step();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.outcome, StepOutcome::energy_growth);
  // Energy ≈ ½ k x² ~ 26^n / 2 J reaches 1.8e308 near n = 2 · 308 / log10(26) ≈ 218 steps.
  EXPECT_GT(steps, 200);
  EXPECT_LT(steps, 240);
  EXPECT_TRUE(std::isfinite(unguarded.energy().total()));
  EXPECT_GT(unguarded.energy().total(), 1e300);
}

// Coincident particles joined by a spring of rest length 1 m (ℓ = 0, no direction) and a pair of
// coincident gravitating particles: every integrator stays finite.
TEST(Guard, ZeroLengthSpringAndCoincidentMassesStayFinite) {
  Model model;
  model.mass = Eigen::Vector2d(1.0, 2.0);
  model.springs.push_back({0, 1, 1.0, 50.0, 0.5});
  model.gravitation = Gravitation{1.0, 0.0};
  for (Integrator i : all_integrators()) {
    World w = test::make_world(model, Eigen::Matrix3Xd::Zero(3, 2), Eigen::Matrix3Xd::Zero(3, 2), i,
                               1e-2);
    ASSERT_TRUE(w.step().ok()) << integrator_name(i) << ": " << w.status().message();
    EXPECT_TRUE(w.state().x.allFinite()) << integrator_name(i);
  }
}

}  // namespace
}  // namespace ressort
