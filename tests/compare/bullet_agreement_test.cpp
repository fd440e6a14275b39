// The mapping is exact: the same network stepped by ressort and by Bullet 3.24's deformable world
// agrees to round-off where the two solve the same equations (issue 5, "What must be shown" 2–3;
// compare/README.md §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "networks.hpp"
#include "ressort/compare/bullet_network.hpp"
#include "ressort/compare/failure_monitor.hpp"
#include "ressort/compare/metrics.hpp"
#include "ressort/world.hpp"

namespace ressort::compare {
namespace {

WorldSettings ours(Integrator integrator, double h,
                   ImplicitLinearization linearization = ImplicitLinearization::baraff_witkin) {
  WorldSettings s;
  s.integrator = integrator;
  s.dt = h;
  s.solver.linearization = linearization;
  return s;
}

/// What stepping ressort and Bullet side by side measured.
struct Gap {
  double max_rms = 0.0;       ///< max over the checked steps of the RMS distance / D
  double displacement = 0.0;  ///< RMS distance / D of ressort's last state from the start
  double max_energy = 0.0;    ///< max |E_ressort − E_bullet| / |E_ressort(0)| (if nonzero)
};

/// Steps both `steps` times from `start`, comparing every `every` steps (every frame).
Gap step_side_by_side(const Model& model, const State& start, const WorldSettings& settings,
                      BulletMode mode, std::int64_t steps, std::int64_t every = 1) {
  World world(model, start, settings);
  BulletNetwork bullet(model, start, settings.dt, mode);
  const ErrorNorm norm = make_error_norm(model, start, {});
  const double e0 = std::abs(world.energy().total());
  Gap gap;
  for (std::int64_t n = 1; n <= steps; ++n) {
    EXPECT_TRUE(world.step().ok()) << world.status().message();
    bullet.step();
    if (n % every != 0 && n != steps) continue;
    EXPECT_TRUE(bullet.state().x.allFinite() && bullet.state().v.allFinite()) << "step " << n;
    gap.max_rms = std::max(gap.max_rms, rms_distance(norm, world.state().x, bullet.state().x));
    if (e0 > 0.0) {
      gap.max_energy =
          std::max(gap.max_energy, std::abs(world.energy().total() - bullet.energy().total()) / e0);
    }
  }
  gap.displacement = rms_distance(norm, world.state().x, start.x);
  return gap;
}

/// Two ressort runs and one Bullet run side by side (one Bullet run serves both comparisons).
std::pair<Gap, Gap> step_three(const Model& model, const State& start, const WorldSettings& a,
                               const WorldSettings& b, BulletMode mode, std::int64_t steps,
                               std::int64_t every) {
  World wa(model, start, a), wb(model, start, b);
  BulletNetwork bullet(model, start, a.dt, mode);
  const ErrorNorm norm = make_error_norm(model, start, {});
  Gap ga, gb;
  for (std::int64_t n = 1; n <= steps; ++n) {
    EXPECT_TRUE(wa.step().ok()) << wa.status().message();
    EXPECT_TRUE(wb.step().ok()) << wb.status().message();
    bullet.step_unobserved();
    if (n % every != 0 && n != steps) continue;
    bullet.sync();
    ga.max_rms = std::max(ga.max_rms, rms_distance(norm, wa.state().x, bullet.state().x));
    gb.max_rms = std::max(gb.max_rms, rms_distance(norm, wb.state().x, bullet.state().x));
  }
  ga.displacement = rms_distance(norm, wa.state().x, start.x);
  gb.displacement = rms_distance(norm, wb.state().x, start.x);
  return {ga, gb};
}

// Semi-implicit Euler and Bullet's deformable explicit world are both symplectic Euler on the
// same undamped spring, so they differ by round-off only: measured 8e-16 of D over 2000 steps.
// The bound, 1e-12 at every step, leaves room for 2000 steps of round-off (√2000 ε ≈
// 1e-14 as a random walk, 2000 ε ≈ 4e-13 in the worst case) and fails at the first real
// difference (one step of a different scheme moves the particle by ~h² ω² x ≈ 1e-5 of D).
// The energies, computed from Bullet's nodes and links, agree as well.
TEST(BulletAgreement, OscillatorSemiImplicitMatchesDeformableExplicit) {
  const scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "oscillator.json");
  const Gap gap = step_side_by_side(scene.model, scene.initial,
                                    ours(Integrator::semi_implicit_euler, scene.settings.dt),
                                    BulletMode::deformable_explicit, scene.step_count());
  EXPECT_LT(gap.max_rms, 1e-12);
  EXPECT_LT(gap.max_energy, 1e-12);
  EXPECT_GT(gap.displacement, 1e-2);  // the particle really moves (amplitude 0.1 m of 1.1 m)
}

// Bullet's implicit step is one Newton step of backward Euler linearized at x + h v, which is
// ressort's implicit Euler with ImplicitLinearization::predicted_position: measured 1.6e-15 of D
// over 2000 steps (Bullet's CG converges in one iteration on this one-particle system). Bound:
// the 1e-9.
TEST(BulletAgreement, OscillatorPredictedMatchesDeformableImplicit) {
  const scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "oscillator.json");
  const Gap gap = step_side_by_side(scene.model, scene.initial,
                                    ours(Integrator::implicit_euler, scene.settings.dt,
                                         ImplicitLinearization::predicted_position),
                                    BulletMode::deformable_implicit, scene.step_count());
  EXPECT_LT(gap.max_rms, 1e-9);
  EXPECT_GT(gap.displacement, 1e-2);
}

// The hanging 32×32 cloth (k = 1000 N/m, h = 1/240 s, 2 s from rest, every frame at 30 /s).
// - Bullet's variant of ressort's implicit Euler against Bullet's implicit world: the same
//   equation; what is left is Bullet's CG, which stops at a relative residual ≈ 1.5e-8
//   (btConjugateGradient: r·z < ε d0), against 1e-10 for ressort's. Measured 1.2e-12 of D; the
//   issue's bound is 1e-9.
// - The default Baraff–Witkin linearization against Bullet: the equations differ by O(h²) per
//   step in Δv (tests/engine/implicit_linearization_test.cpp). Measured 4.9e-6 of D; the
//   issue's bound is 1e-4 (about 1% of the cloth's largest displacement).
// - A cloth that does not move at all is 7e-3 of D away after 2 s (asserted > 1e-3), so both
//   bounds test something.
TEST(BulletAgreement, HangingClothInCode) {
  const test::Cloth cloth;
  const double h = 1.0 / 240.0;
  const auto [predicted, baraff_witkin] =
      step_three(cloth.model, cloth.start,
                 ours(Integrator::implicit_euler, h, ImplicitLinearization::predicted_position),
                 ours(Integrator::implicit_euler, h), BulletMode::deformable_implicit, 480, 8);
  EXPECT_LT(predicted.max_rms, 1e-9);
  EXPECT_GT(predicted.displacement, 1e-3);
  EXPECT_LT(baraff_witkin.max_rms, 1e-4);
  EXPECT_GT(baraff_witkin.max_rms, 1e-8);  // a different equation: not round-off
}

// The same checks on the shipped scene, with its own step, over its first 2 s, every frame.
// "The same network" needs a scene Bullet's deformable world can represent exactly (one k and c,
// plus a bending k with the same c; no viscous drag, which its implicit mode ignores): where
// plan_bullet_mapping() reports a limitation the bounds cannot hold and the test is skipped with
// the limitations. Coordinates within 1e-12 m of zero are snapped to it: the loader's 90°
// rotation leaves the cloth ±1.1e-16 m out of its plane, which seeds out-of-plane buckling of the
// compressed top edge; the buckling then amplifies Bullet's CG residual (~1.5e-8 per step)
// exponentially (measured 1.2e-3 of D in 4 s, 3e-6 already at 0.33 s). Exactly planar, the
// scene gives 9.1e-13 (predicted) and 3.7e-6 (Baraff–Witkin) over 2 s.
TEST(BulletAgreement, HangingClothScene) {
  const auto scene = test::shipped_scene("hanging_cloth.json");
  if (!scene) GTEST_SKIP() << "compare/scenes/hanging_cloth.json does not exist yet";
  const double h = scene->settings.dt;
  const BulletNetwork probe(scene->model, scene->initial, h, BulletMode::deformable_implicit);
  if (!probe.mapping().limitations.empty()) {
    std::string why;
    for (const std::string& l : probe.mapping().limitations) why += "\n  - " + l;
    GTEST_SKIP() << "hanging_cloth.json is not exactly representable in Bullet's deformable "
                    "world, so the issue's agreement bounds do not apply to it:"
                 << why;
  }
  const auto steps = std::llround(std::min(2.0, scene->duration) / h);
  const auto every = std::max<std::int64_t>(1, std::llround(1.0 / (scene->frame_rate * h)));
  State start = scene->initial;
  start.x = start.x.unaryExpr([](double c) { return std::abs(c) < 1e-12 ? 0.0 : c; });
  WorldSettings predicted = scene->settings;
  predicted.integrator = Integrator::implicit_euler;
  predicted.solver.linearization = ImplicitLinearization::predicted_position;
  WorldSettings bw = predicted;
  bw.solver.linearization = ImplicitLinearization::baraff_witkin;
  const auto [p, b] =
      step_three(scene->model, start, predicted, bw, BulletMode::deformable_implicit, steps, every);
  EXPECT_LT(p.max_rms, 1e-9);
  EXPECT_GT(p.displacement, 1e-3);
  EXPECT_LT(b.max_rms, 1e-4);
}

// Links flagged m_bbending take the spring force's bending_k: a 12×12 cloth with bending springs
// (kb = 100 N/m ≠ k = 1000 N/m) matches only if btDeformableMassSpringForce got its arguments
// in the order (k, c, conserve_angular, bending_k) — (k, c, kb) would make kb the bool and the
// bending stiffness k (compare/README.md §3.8). Spring damping c = 0.05 N·s/m checks that
// Bullet's variant keeps the damping direction of x. Same bound as the cloth above; 1 s.
TEST(BulletAgreement, BendingLinksAndDampingMatchImplicit) {
  const test::Cloth cloth(12, 1000.0, 0.05, 100.0);
  BulletNetwork probe(cloth.model, cloth.start, 1.0 / 240.0, BulletMode::deformable_implicit);
  EXPECT_EQ(probe.mapping().bending_stiffness, 100.0);
  EXPECT_TRUE(probe.mapping().limitations.empty());
  const Gap gap = step_side_by_side(
      cloth.model, cloth.start,
      ours(Integrator::implicit_euler, 1.0 / 240.0, ImplicitLinearization::predicted_position),
      BulletMode::deformable_implicit, 240);
  EXPECT_LT(gap.max_rms, 1e-9);
  EXPECT_GT(gap.displacement, 1e-3);
}

// Rest lengths survive the first step (Bullet resets them to the current distances unless
// m_bUpdateRtCst is cleared after updateConstants, compare/README.md §3.7), pinned nodes (mass 0)
// stay put, and the oscillator, built stretched (1.1 m for L0 = 1 m), really oscillates.
TEST(BulletAgreement, RestLengthsAndPinsAreKept) {
  const scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "oscillator.json");
  for (BulletMode mode : all_bullet_modes()) {
    BulletNetwork net(scene.model, scene.initial, scene.settings.dt, mode);
    for (int n = 0; n < 50; ++n) net.step();
    ASSERT_EQ(net.bullet_rest_lengths().size(), 1u);
    EXPECT_EQ(net.bullet_rest_lengths()[0], 1.0) << bullet_mode_name(mode);
    EXPECT_EQ(net.state().x.col(0), scene.initial.x.col(0)) << bullet_mode_name(mode);
    EXPECT_LT(net.state().x(0, 1), 1.09) << bullet_mode_name(mode);  // pulled back towards 1 m
  }
}

// Bullet puts bodies slower than 0.04 m/s to sleep after 2 s unless deactivation is disabled:
// an oscillator of amplitude 1 mm (speed ≤ 1 cm/s) must keep matching semi-implicit Euler to
// round-off over 5 s (same bound and reason as the oscillator test above).
TEST(BulletAgreement, SlowBodyIsNotPutToSleep) {
  scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "oscillator.json");
  scene.initial.x(0, 1) = 1.001;
  const Gap gap =
      step_side_by_side(scene.model, scene.initial, ours(Integrator::semi_implicit_euler, 1e-3),
                        BulletMode::deformable_explicit, 5000);
  EXPECT_LT(gap.max_rms, 1e-12);
}

// Without gravity the implicit world still needs a btDeformableGravityForce (it otherwise reads
// an uninitialized vector); with g = 0 given explicitly the free particle stays at rest exactly.
TEST(BulletAgreement, ZeroGravityIsExactlyZero) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(1, 1.0);
  model.gravity = Eigen::Vector3d::Zero();
  State start;
  start.x = Eigen::Matrix3Xd::Zero(3, 1);
  start.v = Eigen::Matrix3Xd::Zero(3, 1);
  for (BulletMode mode : {BulletMode::deformable_implicit, BulletMode::deformable_explicit}) {
    BulletNetwork net(model, start, 1e-3, mode);
    for (int n = 0; n < 100; ++n) net.step();
    EXPECT_EQ(net.state().x.col(0), Eigen::Vector3d::Zero()) << bullet_mode_name(mode);
  }
}

// A defect of Bullet 3.24 that the comparison shows as it is (compare/README.md §6, "The
// deformable world's blow-up on cloth_on_floor.json"): in implicit mode the contact solve works
// on an explicit step of the springs, so stiff springs (h² k / m = 13.9) blow up when they land.
// The smallest reproduction: a 2×2 patch of that cloth (0.25 g particles, k = 200 N/m), its low
// edge 4.6 mm above a floor with friction, falling at 1.8 m/s. At h = 1/240 s the failure
// monitor stops it at step 4 (energy-rise; 0.0017 J to 0.47 J); at h = 1.5 ms (h² k / m = 1.8,
// the README's workaround) it lands and every check passes for 0.025 s. If the first half fails,
// Bullet has changed: the README's section is to be revised.
TEST(BulletAgreement, DeformableImplicitBlowsUpWhenStiffSpringsLandAsDocumented) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(4, 0.00025);
  model.gravity = Eigen::Vector3d(0, -9.81, 0);
  State start;
  start.x.resize(3, 4);
  start.x << 0.0, 0.025916, 0.0, 0.025916,  //
      0.0046, 0.00917, 0.0046, 0.00917,     //
      0.0, 0.0, 0.026316, 0.026316;
  start.v = Eigen::Matrix3Xd::Zero(3, 4);
  start.v.row(1).setConstant(-1.8);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      model.springs.push_back({i, j, (start.x.col(j) - start.x.col(i)).norm(), 200.0, 0.02});
  model.colliders.push_back(
      Collider{Plane{Eigen::Vector3d::UnitY(), 0.0}, {0.5, 0.5, 0.0}, Eigen::Vector3d::Zero()});
  const auto first_failure = [&](double h, int steps) {
    BulletNetwork net(model, start, h, BulletMode::deformable_implicit);
    FailureMonitor monitor(model, start);
    for (int n = 1; n <= steps; ++n) {
      net.step();
      if (!monitor.check(net.link_model(), net.state())) return std::pair{n, monitor.status()};
    }
    return std::pair{0, RunStatus::ok};
  };
  EXPECT_EQ(first_failure(1.0 / 240.0, 6), std::pair(4, RunStatus::energy_rise));
  EXPECT_EQ(first_failure(0.0015, 17), std::pair(0, RunStatus::ok));
}

}  // namespace
}  // namespace ressort::compare
