// Damped oscillator x'' + 2ζω x' + ω² x = 0 (compare/scenes/damped_oscillator.json: c = 2 N·s/m,
// ζ = 0.1): the error against the exact solution of engine/README.md §5 shrinks at each
// method's order.
#include <gtest/gtest.h>

#include <cmath>

#include "networks.hpp"

namespace ressort {
namespace {

using test::error_at;

// Same protocol as the undamped orders (4 halvings, ±0.2): damping enters the velocity-dependent
// force, which Störmer–Verlet and leapfrog evaluate at the half-step velocity; they must stay
// second order all the same.
TEST(DampedOscillator, ErrorShrinksAtEachOrder) {
  test::Oscillator osc;
  osc.c = 2.0;
  ASSERT_DOUBLE_EQ(osc.zeta(), 0.1);
  for (Integrator i : all_integrators()) {
    const double h0 = test::first_step(i);
    double sum = 0.0, previous = error_at(osc, i, h0, 2.0);
    for (int k = 1; k <= 4; ++k) {
      const double e = error_at(osc, i, h0 / std::pow(2.0, k), 2.0);
      EXPECT_LT(e, previous) << integrator_name(i);
      sum += std::log2(previous / e);
      previous = e;
    }
    EXPECT_NEAR(sum / 4.0, integrator_order(i), 0.2) << integrator_name(i);
  }
}

// The damped energy decays: with c > 0 and a stable step, every method ends below E(0).
TEST(DampedOscillator, EnergyDecays) {
  test::Oscillator osc;
  osc.c = 2.0;
  for (Integrator i : all_integrators()) {
    World w = osc.world(i, 1e-3);
    const double e0 = w.energy().total();
    ASSERT_TRUE(test::run(w, 2000)) << integrator_name(i);
    // Exact decay over 2 s is about e^{−2ζωt} = e^{−4}; 0.05 leaves room for the oscillating
    // factor of the exact energy around that envelope.
    EXPECT_LT(w.energy().total(), 0.05 * e0) << integrator_name(i);
  }
}

}  // namespace
}  // namespace ressort
