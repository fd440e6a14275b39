// World::force_evaluations(): the F(x, v) evaluations each scheme makes per step, the cost
// column of the work-precision study. Exact counts (integers), from the schemes' definitions
// (engine/README.md §3): rk4 four stages, midpoint and Heun two, the others one. Every explicit
// scheme reuses an evaluation from the step before (Störmer–Verlet and leapfrog their a(x); the
// others the a(x, v) of the accepted state that the guard's force pass computed, §16), so it pays
// one extra evaluation to start; implicit Euler evaluates F once per step.
#include <gtest/gtest.h>

#include "networks.hpp"

namespace ressort::test {
namespace {

std::int64_t per_step(Integrator i) {
  switch (i) {
    case Integrator::rk4:
      return 4;
    case Integrator::midpoint:
    case Integrator::heun:
      return 2;
    default:
      return 1;
  }
}

TEST(ForceEvaluations, CountsTheEvaluationsOfEachScheme) {
  for (const Integrator integrator : all_integrators()) {
    World world = Oscillator{}.world(integrator, 1e-3);
    EXPECT_EQ(world.force_evaluations(), 0);
    for (int n = 0; n < 10; ++n) ASSERT_TRUE(world.step().ok());
    const bool multistep = integrator != Integrator::implicit_euler;
    const std::int64_t expected = 10 * per_step(integrator) + (multistep ? 1 : 0);
    EXPECT_EQ(world.force_evaluations(), expected) << integrator_name(integrator);
    // Diagnostics are not steps: they are not counted.
    (void)world.residual();
    (void)world.contact_forces();
    EXPECT_EQ(world.force_evaluations(), expected) << integrator_name(integrator);
    // A restart (new step size) costs the explicit schemes one more start-up evaluation.
    world.set_dt(5e-4);
    ASSERT_TRUE(world.step().ok());
    EXPECT_EQ(world.force_evaluations(), expected + per_step(integrator) + (multistep ? 1 : 0))
        << integrator_name(integrator);
  }
}

}  // namespace
}  // namespace ressort::test
