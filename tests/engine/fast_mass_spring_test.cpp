// Fast mass-spring (Liu et al. 2013, engine/README.md §3.11): backward Euler as the minimization
// of g(x) = ½ |x − y|²_M + h² E(x) by local/global iterations. What it must satisfy exactly: each
// iteration lowers g; the iterates converge to backward Euler's solution; it is stable far beyond
// the explicit schemes' limit. (On one spring along a line it is backward Euler itself: the
// oscillator's exact factors and reference error, oscillator_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "networks.hpp"

namespace ressort {
namespace {

constexpr double kG = 9.81;

// A 16×16 cloth of 1 m, 1 kg, k = 1000 N/m, pinned at two corners, in gravity, started with a
// swirl so that springs turn during the step (the local step's directions change). Drag ν,
// no spring damping (backward Euler's equation is then exactly what the iterations solve).
World cloth(double h, int iterations, double drag, Integrator integrator) {
  Model model;
  State s;
  s.x = test::add_cloth_grid(model, 16, 1.0, 0.3, 1.0, 1000.0, 0.0, /*bending=*/true);
  s.v = Eigen::Matrix3Xd::Zero(3, s.x.cols());
  for (int i = 0; i < s.x.cols(); ++i)
    s.v.col(i) = Eigen::Vector3d(-s.x(2, i), 0.5, s.x(0, i));  // a turn about y, and a lift
  model.pinned.assign(static_cast<std::size_t>(s.x.cols()), false);
  model.pinned[0] = model.pinned[15] = true;
  model.gravity = Eigen::Vector3d(0.0, -kG, 0.0);
  model.viscous_drag = drag;
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = h;
  settings.solver.local_global_iterations = iterations;
  settings.guard.enabled = false;
  return World(std::move(model), std::move(s), settings);
}

// The inertial prediction y = x_n + h v_n + h² g (gravity is the only explicit force here) and
// the objective g(x) = ½ Σ m_i |x_i − y_i|² + h² Σ_s ½ k (ℓ − L0)² + ½ h ν Σ |x_i − x_n,i|².
double objective(const Model& model, const State& start, const State& end, double h) {
  double g = 0.0;
  for (int i = 0; i < model.size(); ++i) {
    if (model.is_pinned(i)) continue;
    const Eigen::Vector3d y = start.x.col(i) + h * start.v.col(i) + h * h * *model.gravity;
    g += 0.5 * model.mass[i] * (end.x.col(i) - y).squaredNorm();
    g += 0.5 * h * model.viscous_drag * (end.x.col(i) - start.x.col(i)).squaredNorm();
  }
  for (const Spring& s : model.springs) {
    const double stretch = (end.x.col(s.j) - end.x.col(s.i)).norm() - s.rest_length;
    g += h * h * 0.5 * s.stiffness * stretch * stretch;
  }
  return g;
}

// Backward Euler's residual |M (x − x_n − h v_n) − h² F(x, (x − x_n)/h)| over the free
// particles, relative to the step's weight term h² Σ m_i g.
double backward_euler_residual(const Model& model, const State& start, const State& end, double h) {
  Eigen::Matrix3Xd r = Eigen::Matrix3Xd::Zero(3, model.size());
  for (int i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d v = (end.x.col(i) - start.x.col(i)) / h;
    r.col(i) = model.mass[i] * (end.x.col(i) - start.x.col(i) - h * start.v.col(i)) -
               h * h * (model.mass[i] * *model.gravity - model.viscous_drag * v);
  }
  for (const Spring& s : model.springs) {
    const Eigen::Vector3d d = end.x.col(s.j) - end.x.col(s.i);
    const double l = d.norm();
    const Eigen::Vector3d f = s.stiffness * (l - s.rest_length) * d / l;  // on i
    r.col(s.i) -= h * h * f;
    r.col(s.j) += h * h * f;
  }
  double norm2 = 0.0, weight = 0.0;
  for (int i = 0; i < model.size(); ++i) {
    if (model.is_pinned(i)) continue;
    norm2 += r.col(i).squaredNorm();
    weight += model.mass[i] * h * h * kG;
  }
  return std::sqrt(norm2) / weight;
}

// Each local step minimizes g over the directions exactly and each global step over the
// positions exactly, so g never increases from one iteration to the next (Liu et al. 2013 §4):
// a step with k + 1 iterations ends at g no larger than with k, and the first at g no larger
// than at its start x_n + h v_n (the drift, §3.11). The k-iteration runs share their
// first k iterations bit for bit, so only round-off in g's sum (~1e-15 of it) can blur the order:
// 1e-12 relative.
TEST(FastMassSpring, EveryIterationLowersTheObjective) {
  for (const double h : {1.0 / 240.0, 1.0 / 30.0}) {
    // Before any iteration x = x_n + h v_n, where g is ½ |h² g|²_M + h² E(x) + the drag term.
    World start_world = cloth(h, 1, 0.01, Integrator::fast_mass_spring);
    const State& s0 = start_world.state();
    State drift = s0;
    for (int i = 0; i < drift.x.cols(); ++i)
      if (!start_world.model().is_pinned(i)) drift.x.col(i) += h * s0.v.col(i);
    double previous = objective(start_world.model(), s0, drift, h);
    for (int k = 1; k <= 30; ++k) {
      World w = cloth(h, k, 0.01, Integrator::fast_mass_spring);
      const State start = w.state();
      ASSERT_TRUE(w.step().ok());
      const double g = objective(w.model(), start, w.state(), h);
      EXPECT_LE(g, previous * (1.0 + 1e-12)) << "h = " << h << ", " << k << " iterations";
      previous = g;
    }
  }
}

// The iterates converge to backward Euler's solution: its residual falls with the iteration
// count, to round-off given enough of them. Measured at h = 1/240 s: 0.30 after 1 iteration,
// 1.8e-2 after 10, 3.4e-4 after 100, 5.1e-11 after 1,000, 2.8e-12 after 3,000 (linear
// convergence, the cloth's floppy modes slowest). Round-off alone leaves ε |x| / (h² g) ≈
// 2.2e-16 · 1 m / 1.7e-4 m ≈ 1.3e-12 in this relative residual, hence 1e-10 after 3,000.
TEST(FastMassSpring, IteratesConvergeToBackwardEuler) {
  const double h = 1.0 / 240.0;
  double previous = std::numeric_limits<double>::infinity();
  for (const int k : {1, 10, 100, 1000, 3000}) {
    World w = cloth(h, k, 0.01, Integrator::fast_mass_spring);
    const State start = w.state();
    ASSERT_TRUE(w.step().ok());
    const double r = backward_euler_residual(w.model(), start, w.state(), h);
    EXPECT_LT(r, previous) << k << " iterations";
    previous = r;
  }
  EXPECT_LT(previous, 1e-10);
}

// Far beyond the explicit limit: at h = 1/30 s this cloth's ω_max h is 53 (ω_max = 1,592 rad/s;
// semi-implicit Euler's limit is 2: it is refused within a few steps). Converged (200
// iterations), fast mass-spring is backward Euler, which dissipates here: the total energy falls
// at every step (measured: 3.16 J to −0.99 J in 2 s as the cloth swings down and damps). With 10
// iterations the step is not converged and nothing forbids a transient gain (measured: +3.9% in
// the first two steps, +0.9 J between 0.9 s and 1.5 s), but it stays bounded: each step ends at
// g(x') ≤ g(x_n + h v_n) (previous test), so its elastic energy is at most the drift's plus
// the non-stiff ½ h² |F_explicit|²_M⁻¹ (engine/README.md §3.11).
// Checked: finite, never above 1.2 E0, over 2 s (10 J of potential energy are available: the
// cloth's weight over its 1 m fall, so a loose bound would not hold a blow-up back).
TEST(FastMassSpring, StableFarBeyondTheExplicitLimit) {
  const double h = 1.0 / 30.0;
  World explicit_world = cloth(h, 10, 0.0, Integrator::semi_implicit_euler);
  EXPECT_GT(explicit_world.omega_max() * h, 50.0);
  WorldSettings guarded = explicit_world.settings();
  guarded.guard.enabled = true;
  World semi(explicit_world.model(), explicit_world.state(), guarded);
  EXPECT_FALSE(test::run(semi, 60));

  World converged = cloth(h, 200, 0.0, Integrator::fast_mass_spring);
  World truncated = cloth(h, 10, 0.0, Integrator::fast_mass_spring);
  const double e0 = converged.energy().total();
  double last = e0;
  for (int n = 0; n < 60; ++n) {
    ASSERT_TRUE(converged.step().ok());
    ASSERT_TRUE(truncated.step().ok());
    ASSERT_TRUE(truncated.state().x.allFinite());
    const double e = converged.energy().total();
    EXPECT_LE(e, last) << "step " << n;
    last = e;
    EXPECT_LE(truncated.energy().total(), 1.2 * e0) << "step " << n;
  }
}

// Spring damping is implicit (in the constant matrix D, isotropic): stable at a game's step
// however large h c/m is. The 64×64 hanging cloth of compare/scenes/hanging_cloth.json (1 kg,
// k = 1000 N/m, bending 100 N/m, c = 0.05 N·s/m on every spring) at h = 1/60 s has
// h c/m = 3.4 per spring; when the damping across the springs was taken back explicitly (an
// anti-damping term), the guard stopped this run at step 18, its energy up from 4.9 to 140 J
// (engine/README.md §3.11). Run with the guard on for 3 s: every step must be accepted, and
// the mechanical energy may not end above where it started (gravity and damping only).
TEST(FastMassSpring, DampedClothAtAGameStepIsAccepted) {
  constexpr int n = 64;
  Model model;
  State s;
  s.x = test::add_cloth_grid(model, n, 1.0, 0.0, 1.0, 1000.0, 0.05, /*bending=*/true);
  for (Spring& spring : model.springs)
    if (spring.rest_length > 1.9 / (n - 1)) spring.stiffness = 100.0;  // the bending springs
  for (int i = 0; i < n * n; ++i) std::swap(s.x(1, i), s.x(2, i));     // hung in the xy plane
  s.x.row(1) = -s.x.row(1).array();
  s.v = Eigen::Matrix3Xd::Zero(3, n * n);
  model.pinned.assign(static_cast<std::size_t>(n * n), false);
  model.pinned[0] = model.pinned[n - 1] = true;
  model.gravity = Eigen::Vector3d(0.0, -kG, 0.0);
  const double h = 1.0 / 60.0;
  EXPECT_GT(h * 0.05 / model.mass[1], 3.0);
  WorldSettings settings;
  settings.integrator = Integrator::fast_mass_spring;
  settings.dt = h;
  World world(std::move(model), std::move(s), settings);
  const double e0 = world.energy().total();
  for (int step = 0; step < 180; ++step) ASSERT_TRUE(world.step().ok()) << "step " << step;
  EXPECT_LE(world.energy().total(), e0);
}

}  // namespace
}  // namespace ressort
