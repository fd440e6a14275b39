// Hanging chain with spring damping: implicit Euler on a stiff chain and the static elongations
// (each spring carries the weight hanging below it: elongation = (n − 1 − s) m g / k).
#include <gtest/gtest.h>

#include <cmath>

#include "networks.hpp"

namespace ressort {
namespace {

constexpr int kN = 20;
constexpr double kM = 0.01, kG = 9.81;

// Runs until every speed is below `speed` (m/s) or `max_steps`; returns the worst relative error
// of the spring elongations against the static solution.
double settle_and_compare(World& w, double k, double speed, std::int64_t max_steps) {
  for (std::int64_t n = 0; n < max_steps; ++n) {
    EXPECT_TRUE(w.step().ok()) << w.status().message();
    if (n % 100 == 0 && w.state().v.colwise().norm().maxCoeff() < speed) break;
  }
  double worst = 0.0;
  for (const Spring& s : w.model().springs) {
    const double elongation = (w.state().x.col(s.j) - w.state().x.col(s.i)).norm() - s.rest_length;
    const double expected = (kN - 1 - s.i) * kM * kG / k;
    worst = std::max(worst, std::abs(elongation / expected - 1.0));
  }
  return worst;
}

// k/m = 1e8 (k = 1e6 N/m, m = 0.01 kg): ω_max ≈ 2e4 rad/s, so leapfrog needs h < 2/ω_max ≈ 1e-4 s.
// Implicit Euler at 100 times that, h = 1e-2 s, stays stable and settles to the static
// elongations within 1e-6 relative (the bound; the residual after settling is set by the
// CG tolerance 1e-10 and the 1e-12 m/s speed threshold).
TEST(HangingChain, ImplicitEulerStableAtHundredTimesLeapfrogLimit) {
  const double k = 1e6;
  World probe = test::hanging_chain(kN, kM, k, 1.0, Integrator::leapfrog, 1e-5);
  const double leapfrog_limit = *stable_step(Integrator::leapfrog, probe.omega_max());
  EXPECT_NEAR(leapfrog_limit, 1e-4, 0.01e-4);  // 2/ω_max with ω_max → 2√(k/m) for a long chain

  World w = test::hanging_chain(kN, kM, k, 1.0, Integrator::implicit_euler, 100.0 * leapfrog_limit);
  EXPECT_LT(settle_and_compare(w, k, 1e-12, 20000), 1e-6);
  EXPECT_GT(w.solver_stats().solves, 0);
  EXPECT_EQ(w.solver_stats().unconverged, 0);
}

// Semi-implicit Euler on the scene's chain (k = 100 N/m) with c = 1 N·s/m, h = 1e-3 s (stable:
// with damping from the old velocity the limit is y < 2(√(1+ζ²) − ζ) ≈ 0.83, here y ≈ 0.2).
TEST(HangingChain, SemiImplicitEulerSettlesToStaticElongation) {
  const double k = 100.0;
  World w = test::hanging_chain(kN, kM, k, 1.0, Integrator::semi_implicit_euler, 1e-3);
  EXPECT_LT(settle_and_compare(w, k, 1e-10, 400000), 1e-6);
}

TEST(HangingChain, ImplicitEulerSettlesToStaticElongationAtSceneStiffness) {
  const double k = 100.0;
  World w = test::hanging_chain(kN, kM, k, 1.0, Integrator::implicit_euler, 1e-2);
  EXPECT_LT(settle_and_compare(w, k, 1e-10, 100000), 1e-6);
}

}  // namespace
}  // namespace ressort
