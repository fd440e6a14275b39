// Whole bodies on supports: a jelly block on an incline sticks or slides at the single block's
// threshold, a cloth drapes over a sphere and comes to rest outside it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "contact_networks.hpp"

namespace ressort {
namespace {

using test::kGravity;

// A 2×2×2 jelly: the 8 corners of a 0.1 m cube (0.125 kg each), every pair joined (12 edges, 12
// face and 4 body diagonals, k = 5000 N/m, c = 5 N·s/m), with its bottom face on incline(alpha),
// placed at rest in its settled shape: released at rest length it would fall into its own springs,
// and that loading transient is what a test of the static threshold must leave out (see below).
World placed_jelly(double alpha, Surface surface, Integrator integrator) {
  const double side = 0.1;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-alpha, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Model model;
  model.mass = Eigen::VectorXd::Constant(8, 0.125);
  model.gravity = Eigen::Vector3d(0, -kGravity, 0);
  Eigen::Matrix3Xd x(3, 8);
  for (int k = 0; k < 8; ++k)
    x.col(k) = R * (side * Eigen::Vector3d(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      model.springs.push_back({a, b, (x.col(b) - x.col(a)).norm(), 5000.0, 5.0});
  // Placement: settle for 2 s with μd = μs, so that contacts which reach the edge of the static
  // cone while the block takes its weight slip at the static limit and stop again, instead of
  // dropping to μd and never recovering (a 2×2 base has only two rows of contacts: once the
  // front row slides at μd, the back row alone cannot hold the block).
  Model settling = model;
  settling.colliders.push_back(Collider{incline(alpha),
                                        {surface.static_friction, surface.static_friction, 0.0},
                                        Eigen::Vector3d::Zero()});
  World settle = test::make_world(settling, x, Eigen::Matrix3Xd::Zero(3, 8), integrator, 1e-3);
  EXPECT_TRUE(test::run(settle, 2000));
  model.colliders.push_back(Collider{incline(alpha), surface, Eigen::Vector3d::Zero()});
  return World(std::move(model), settle.state(), settle.settings());
}

double com_travel_downhill(World& w, double alpha, double t) {
  const Eigen::Vector3d c0 = w.state().x.rowwise().mean();
  EXPECT_TRUE(test::run(w, std::llround(t / w.settings().dt))) << w.status().message();
  return (w.state().x.rowwise().mean() - c0).dot(test::downhill(alpha));
}

// 0.5° either side of arctan μs (the bound). Held: over 2 s the centre of mass moves less
// than 1 µm (the settled block only creeps by round-off of its contacts); sliding: it travels at
// least half of the rigid block's ½ g (sin α − μd cos α) t².
// Implicit Euler too: it decides stick or slide on its constrained solve's reactions
// (engine/README.md §8.3); when it decided on the unconstrained solve it slid at α_max − 0.5°.
TEST(ContactBodies, JellyBlockSticksAndSlidesAtTheSingleBlockThreshold) {
  const double mu_s = 0.5, mu_d = 0.3, t = 2.0;
  const double alpha_max = std::atan(mu_s);
  for (Integrator i : {Integrator::semi_implicit_euler, Integrator::stormer_verlet,
                       Integrator::leapfrog, Integrator::taylor2, Integrator::midpoint,
                       Integrator::heun, Integrator::rk4, Integrator::implicit_euler}) {
    const double below = alpha_max - test::degrees(0.5), above = alpha_max + test::degrees(0.5);
    World held = placed_jelly(below, {mu_s, mu_d, 0.0}, i);
    EXPECT_LT(std::abs(com_travel_downhill(held, below, t)), 1e-6) << integrator_name(i);

    World slid = placed_jelly(above, {mu_s, mu_d, 0.0}, i);
    const double rigid = 0.5 * kGravity * (std::sin(above) - mu_d * std::cos(above)) * t * t;
    EXPECT_GT(com_travel_downhill(slid, above, t), 0.5 * rigid) << integrator_name(i);
  }
}

// An 11×11 cloth (0.5 m square, 0.2 kg, structural and shear springs k = 200 N/m, c = 0.02 N·s/m,
// light air drag ν = 0.005 N·s/m) dropped from 0.1 m above a sphere of radius 0.2 m with
// friction: it comes to rest (residual below 1e-3 of each particle's weight, speeds below
// 1e-3 g·1 s: the documented --until-equilibrium defaults) with no particle inside the sphere
// (1e-12 m: the projection's round-off).
TEST(ContactBodies, ClothDrapesOverASphereAndComesToRest) {
  const int n = 11;
  const double side = 0.5, radius = 0.2;
  Model model;
  const Eigen::Matrix3Xd x =
      test::add_cloth_grid(model, n, side, radius + 0.1, 0.2, 200.0, 0.02, false);
  model.gravity = Eigen::Vector3d(0, -kGravity, 0);
  model.viscous_drag = 0.005;
  model.colliders.push_back(
      Collider{Sphere{Eigen::Vector3d::Zero(), radius}, {0.5, 0.4, 0.0}, Eigen::Vector3d::Zero()});
  // Every integrator at a step where it is stable: the stages of rk4, midpoint, Heun,
  // Störmer–Verlet and leapfrog see the supports (engine/README.md §8.3), so the draped cloth is
  // a fixed point of their steps too (before, they kept a residual of ~0.1 m g). Midpoint and
  // Heun at 0.5 ms: their damped stable step here is 0.82 ms. (Explicit Euler and taylor2 are
  // unstable at both.) Fast mass-spring holds its resting particles by reactions in its global
  // step (integrators/fast_mass_spring.hpp; before, it kept 0.59 m g), at its default 10
  // local/global iterations: started from x_n + h v_n, a body at rest is a fixed point of any
  // number of them (from y, ten kept 2.7e-3 m g here, above the criterion of §8.5).
  const std::pair<Integrator, double> runs[] = {{Integrator::semi_implicit_euler, 1e-3},
                                                {Integrator::implicit_euler, 1e-3},
                                                {Integrator::stormer_verlet, 1e-3},
                                                {Integrator::leapfrog, 1e-3},
                                                {Integrator::rk4, 1e-3},
                                                {Integrator::midpoint, 5e-4},
                                                {Integrator::heun, 5e-4},
                                                {Integrator::fast_mass_spring, 1e-3}};
  for (const auto& [i, h] : runs) {
    WorldSettings settings;
    settings.integrator = i;
    settings.dt = h;
    World w(model, State{x, Eigen::Matrix3Xd::Zero(3, n * n), 0.0, 0}, settings);
    bool rested = false;
    for (int step = 0; step < std::lround(10.0 / h) && !rested; ++step) {
      ASSERT_TRUE(w.step().ok()) << w.status().message();
      if (step % 100 == 0) {
        const Residual r = w.residual();
        rested = r.force < 1e-3 && r.speed < 1e-3;
      }
    }
    EXPECT_TRUE(rested) << integrator_name(i) << " t = " << w.state().t;
    const double deepest = ((w.state().x.colwise().norm().array()) - radius).minCoeff();
    EXPECT_GE(deepest, -1e-12) << integrator_name(i);
    EXPECT_GT(w.contact_count(), 0);
  }
}

// A lattice jelly of 6×6×6 = 216 particles (a 0.2 m cube, 8 kg: the size and mass of
// compare/scenes/jelly_drop.json) dropped 5 cm onto a floor with friction (μs 0.6, μd 0.5)
// comes to rest by the documented --until-equilibrium criterion (net force below 1e-3 of each
// particle's weight, speeds below 1e-3 g·1 s) within 3 s, with semi-implicit Euler (at 0.25 ms,
// inside its stable step), implicit Euler and fast mass-spring (at 1 ms), and no particle below
// the floor
// (1e-12 m: the projection's round-off). At rest on the floor the step must be a fixed point of
// the integrator with its supports, with the reactions the world reports.
TEST(ContactBodies, LatticeJellyDroppedOnAFloorComesToRest) {
  const int n = 6;
  const double side = 0.2, mass = 8.0, k = 5000.0, c = 2.0;
  Model model;
  model.mass = Eigen::VectorXd::Constant(n * n * n, mass / (n * n * n));
  model.gravity = Eigen::Vector3d(0, -kGravity, 0);
  Eigen::Matrix3Xd x(3, n * n * n);
  auto index = [&](int i, int j, int l) { return (i * n + j) * n + l; };
  const double a = side / (n - 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        x.col(index(i, j, l)) = Eigen::Vector3d(i * a, 0.05 + j * a, l * a);
  // Every pair within one cell of the lattice: edges, face and body diagonals.
  for (int p = 0; p < n * n * n; ++p)
    for (int q = p + 1; q < n * n * n; ++q) {
      const Eigen::Vector3d d = (x.col(q) - x.col(p)) / a;
      if (d.cwiseAbs().maxCoeff() < 1.5) model.springs.push_back({p, q, a * d.norm(), k, c});
    }
  model.colliders.push_back(
      Collider{Plane{Eigen::Vector3d::UnitY(), 0.0}, {0.6, 0.5, 0.0}, Eigen::Vector3d::Zero()});
  for (const auto& [i, h] : {std::pair{Integrator::semi_implicit_euler, 2.5e-4},
                             std::pair{Integrator::implicit_euler, 1e-3},
                             std::pair{Integrator::fast_mass_spring, 1e-3}}) {
    World w = test::make_world(model, x, Eigen::Matrix3Xd::Zero(3, n * n * n), i, h);
    bool rested = false;
    for (int step = 0; step < std::lround(3.0 / h) && !rested; ++step) {
      ASSERT_TRUE(w.step().ok()) << w.status().message();
      if (step % 10 == 0) {
        const Residual r = w.residual();
        rested = r.force < 1e-3 && r.speed < 1e-3;
      }
    }
    EXPECT_TRUE(rested) << integrator_name(i) << " t = " << w.state().t << " residual "
                        << w.residual().force << " m g, speed " << w.residual().speed;
    EXPECT_GE(w.state().x.row(1).minCoeff(), -1e-12) << integrator_name(i);
    EXPECT_EQ(w.contact_count(), n * n) << integrator_name(i);  // the whole bottom face
  }
}

}  // namespace
}  // namespace ressort
