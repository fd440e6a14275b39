// The undamped oscillator x'' = −ω² x: convergence orders, reference errors, exact per-step
// energy factors and discrete invariants (engine/README.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "networks.hpp"

namespace ressort {
namespace {

using test::error_at;

// Mean of log2(e(h)/e(h/2)) over `halvings` halvings starting at h0 (engine/README.md §10).
double measured_order(const test::Oscillator& osc, Integrator integrator, double h0, double T,
                      int halvings) {
  double sum = 0.0, previous = error_at(osc, integrator, h0, T);
  for (int k = 1; k <= halvings; ++k) {
    const double e = error_at(osc, integrator, h0 / std::pow(2.0, k), T);
    sum += std::log2(previous / e);
    previous = e;
  }
  return sum / halvings;
}

// The scene's oscillator (k = 100 N/m, m = 1 kg, ω = 10 rad/s) over 2 s, four halvings from
// test::first_step. Tolerance ±0.2 (the issue's); measured: 1.02 / 1.01 / 0.98 for the Euler
// methods, 2.00 for the second-order ones, 4.00 for rk4.
TEST(Oscillator, GlobalOrders) {
  const test::Oscillator osc;
  for (Integrator i : all_integrators()) {
    const double h0 = test::first_step(i);
    const double order = measured_order(osc, i, h0, 2.0, 4);
    EXPECT_NEAR(order, integrator_order(i), 0.2) << integrator_name(i);
  }
}

// engine/README.md §4, reference errors: ω = 1, x0 = 1, v0 = 0, T = 10, h = 0.01. Those figures
// are given to three digits, so they are matched to 1% (leapfrog shares Verlet's trajectory;
// midpoint, Heun and Taylor-2 coincide on linear problems).
TEST(Oscillator, ErrorsMatchPhysicsReference) {
  test::Oscillator osc;
  osc.k = 1.0;
  osc.x0 = 1.0;
  osc.L0 = 0.0;  // amplitude 1 m: keep the force linear through the origin
  const struct {
    Integrator integrator;
    double error;
  } reference[] = {
      {Integrator::explicit_euler, 5.13e-2},
      {Integrator::semi_implicit_euler, 2.74e-3},
      {Integrator::stormer_verlet, 3.62e-5},
      {Integrator::leapfrog, 3.62e-5},
      {Integrator::midpoint, 1.67e-4},
      {Integrator::heun, 1.67e-4},
      {Integrator::taylor2, 1.67e-4},
      {Integrator::rk4, 8.33e-10},
      {Integrator::implicit_euler, 4.88e-2},
      // One spring along a line: the local step's direction never changes, so fast mass-spring
      // is backward Euler exactly (engine/README.md §3.11), whatever its iteration count.
      {Integrator::fast_mass_spring, 4.88e-2},
  };
  for (const auto& r : reference) {
    EXPECT_NEAR(error_at(osc, r.integrator, 0.01, 10.0), r.error, 0.01 * r.error)
        << integrator_name(r.integrator);
  }
}

double oscillator_energy(const test::Oscillator& osc, const World& w) {
  const auto [x, v] = test::displacement(w);
  return 0.5 * (osc.m * v * v + osc.k * x * x);
}

// For the Runge–Kutta family the energy is multiplied by exactly |R(iy)|² each step, from any
// state. Checked over 20 steps at three step sizes. Tolerance 1e-9 relative: the factors are
// exact, what remains is round-off in the energy (~1e-15 per step).
TEST(Oscillator, ExactEnergyFactorsPerStep) {
  test::Oscillator osc;
  osc.v0 = 0.7;  // a generic state, not at a turning point
  osc.L0 = 0.0;  // linear at every amplitude: explicit Euler's energy grows 40-fold in 20 steps
  for (double y : {0.1, 0.5, 1.3}) {
    const double h = y / osc.omega(), y2 = y * y;
    const struct {
      Integrator integrator;
      double factor;
    } cases[] = {
        {Integrator::explicit_euler, 1.0 + y2},
        {Integrator::implicit_euler, 1.0 / (1.0 + y2)},
        {Integrator::fast_mass_spring, 1.0 / (1.0 + y2)},  // backward Euler here (§3.11)
        {Integrator::midpoint, 1.0 + y2 * y2 / 4.0},
        {Integrator::heun, 1.0 + y2 * y2 / 4.0},
        {Integrator::taylor2, 1.0 + y2 * y2 / 4.0},
        {Integrator::rk4, 1.0 - std::pow(y, 6) / 72.0 + std::pow(y, 8) / 576.0},
    };
    for (const auto& c : cases) {
      World w = osc.world(c.integrator, h, /*guard=*/false);
      for (int n = 0; n < 20; ++n) {
        const double before = oscillator_energy(osc, w);
        w.step();
        EXPECT_NEAR(oscillator_energy(osc, w) / before, c.factor, 1e-9 * c.factor)
            << integrator_name(c.integrator) << " y = " << y << " step " << n;
      }
    }
  }
}

// Semi-implicit Euler (kick then drift) conserves ω²x² − hω²xv + v²; leapfrog and Störmer–Verlet
// (with their synchronized velocity) conserve ω²x² + v²/(1 − y²/4). Exactly, in exact arithmetic:
// over 10⁵ steps only round-off moves them, 1e-12 relative. Störmer–Verlet gets 1e-11: its
// velocity is reconstructed from a position difference, Δx/h, which costs about one digit at
// these steps (the 1e-12 bound is for semi-implicit Euler and leapfrog).
TEST(Oscillator, SymplecticInvariantsAreConserved) {
  const test::Oscillator osc;
  const double w2 = osc.omega() * osc.omega();
  for (double y : {0.1, 1.5}) {
    const double h = y / osc.omega();
    auto semi = [&](const World& w) {
      const auto [x, v] = test::displacement(w);
      return w2 * x * x - h * w2 * x * v + v * v;
    };
    auto leap = [&](const World& w) {
      const auto [x, v] = test::displacement(w);
      return w2 * x * x + v * v / (1.0 - y * y / 4.0);
    };
    const struct {
      Integrator integrator;
      std::function<double(const World&)> invariant;
    } cases[] = {{Integrator::semi_implicit_euler, semi},
                 {Integrator::leapfrog, leap},
                 {Integrator::stormer_verlet, leap}};
    for (const auto& c : cases) {
      World w = osc.world(c.integrator, h, /*guard=*/false);
      const double q0 = c.invariant(w);
      double worst = 0.0;
      for (int n = 0; n < 100000; ++n) {
        w.step();
        worst = std::max(worst, std::abs(c.invariant(w) / q0 - 1.0));
      }
      const double bound = c.integrator == Integrator::stormer_verlet ? 1e-11 : 1e-12;
      EXPECT_LT(worst, bound) << integrator_name(c.integrator) << " y = " << y;
    }
  }
}

}  // namespace
}  // namespace ressort
