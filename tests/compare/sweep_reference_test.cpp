// The sweep's reference of a scene with contacts (issue 15, compare/README.md §11): contact
// events located in the rk4 sequence, then Richardson's extrapolation with the order measured
// from three members. Against the rk4 sequence alone (the reference before, --contact-reference
// rk4) on a small jelly dropped on a floor: its reported bound is at least 10× lower, every error
// moves by no more than the two references' bounds allow, and semi-implicit Euler is measured
// first order down to points below 1e-4. A scene without contacts keeps its reference bit for
// bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "ressort/compare/convergence.hpp"
#include "ressort/compare/sweep.hpp"
#include "ressort/scene/scene_loader.hpp"

namespace ressort::compare {
namespace {

/// jelly_drop.json made small for test time: a 3×3×3 lattice (27 particles) whose bottom starts
/// 2 cm above the floor (it lands at t ≈ 0.064 s at 0.63 m/s, sticks, rebounds elastically and
/// settles), 0.25 s.
scene::Scene small_jelly_drop() {
  const std::vector<std::string> sets = {"/mesh/lattice_resolution=3", "/mesh/translation/1=0.12",
                                         "/duration=0.25"};
  return scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "jelly_drop.json", sets);
}

/// Semi-implicit Euler at 1 ms … 62.5 µs (four halvings: one order), one timing run.
SweepOptions semi_implicit_sweep(const scene::Scene& scene, ContactReference reference) {
  SweepOptions o;
  o.runs = {RunSpec{Engine::ressort, Integrator::semi_implicit_euler}};
  o.dt_max = scene.settings.dt;
  o.halvings = 4;
  o.repeats = 1;
  o.threads = 1;
  o.contact_reference = reference;
  return o;
}

TEST(SweepReference, ContactSceneBoundIsTenTimesBelowTheRk4SequenceAndOrdersAreOne) {
  const scene::Scene scene = small_jelly_drop();
  ASSERT_FALSE(scene.model.colliders.empty());
  // The two sweeps are independent: one per core.
  auto before = std::async(std::launch::async, [&] {
    return run_sweep(scene, semi_implicit_sweep(scene, ContactReference::rk4));
  });
  const Sweep after = run_sweep(scene, semi_implicit_sweep(scene, ContactReference::extrapolated));
  const Sweep old = before.get();
  ASSERT_EQ(old.reference.kind, ReferenceKind::rk4) << old.reference.description;
  ASSERT_EQ(after.reference.kind, ReferenceKind::rk4) << after.reference.description;
  EXPECT_NE(after.reference.description.find("Richardson's extrapolation"), std::string::npos)
      << after.reference.description;
  // The requirement: at least 10× below the old bound (measured: 1.45e-6 → 4.5e-9).
  EXPECT_GT(after.reference.error_bound, 0.0);
  EXPECT_LT(10.0 * after.reference.error_bound, old.reference.error_bound)
      << "before: " << old.reference.description << "\nafter: " << after.reference.description;

  // Both references bound their own errors, so a run's error against one differs from its error
  // against the other by at most the sum of the bounds (triangle inequality, max over frames).
  // The old bound is the last halving change d of a first-order sequence, whose error is
  // d (1/2^p + 1/4^p + …) = d / (2^p − 1): ≤ 2 d for orders p ≥ 0.6, hence the 2.
  ASSERT_EQ(old.points.size(), after.points.size());
  for (std::size_t k = 0; k < old.points.size(); ++k) {
    ASSERT_TRUE(old.points[k].err_max && after.points[k].err_max) << k;
    EXPECT_LE(std::abs(*old.points[k].err_max - *after.points[k].err_max),
              2.0 * old.reference.error_bound + after.reference.error_bound)
        << "dt = " << old.points[k].dt;
  }

  // Semi-implicit Euler is first order with contacts (the projection is, engine/README.md §8.3).
  // ±0.2: the bound on a mean over 4 halvings of engine/README.md §10, as for the oscillator.
  const std::vector<ConvergenceOrder> orders = convergence_orders(after.points);
  ASSERT_EQ(orders.size(), 1u);
  ASSERT_TRUE(orders[0].order_max && orders[0].order_final) << orders[0].note;
  EXPECT_EQ(orders[0].halvings, kOrderHalvings);
  EXPECT_NEAR(*orders[0].order_max, 1.0, 0.2);
  EXPECT_NEAR(*orders[0].order_final, 1.0, 0.2);
  // Points below 1e-4 are measured (before, contact scenes had none there: jelly_drop's bound
  // of 4.5e-5 hid every error below 4.5e-4).
  int below = 0;
  for (const SweepPoint& p : after.points)
    if (is_measured(p) && *p.err_max < 1e-4) ++below;
  EXPECT_GE(below, 2);
}

// A scene without contacts: the same reference as before (the rk4 sequence alone), bit for bit,
// whichever contact reference is asked for.
TEST(SweepReference, SceneWithoutContactsKeepsTheRk4Reference) {
  const std::vector<std::string> sets = {"/duration=0.2"};
  const scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "hanging_chain.json", sets);
  ASSERT_TRUE(scene.model.colliders.empty());
  SweepOptions o = semi_implicit_sweep(scene, ContactReference::extrapolated);
  o.halvings = 2;
  const Sweep extrapolated = run_sweep(scene, o);
  o.contact_reference = ContactReference::rk4;
  const Sweep rk4 = run_sweep(scene, o);
  EXPECT_EQ(extrapolated.reference.description, rk4.reference.description);
  EXPECT_EQ(extrapolated.reference.description.rfind("ressort rk4 at h = ", 0), 0u)
      << extrapolated.reference.description;
  EXPECT_EQ(extrapolated.reference.dt, rk4.reference.dt);
  EXPECT_EQ(extrapolated.reference.error_bound, rk4.reference.error_bound);
  ASSERT_EQ(extrapolated.points.size(), rk4.points.size());
  for (std::size_t k = 0; k < rk4.points.size(); ++k) {
    EXPECT_EQ(extrapolated.points[k].err_max, rk4.points[k].err_max) << k;
    EXPECT_EQ(extrapolated.points[k].err_final, rk4.points[k].err_final) << k;
  }
}

}  // namespace
}  // namespace ressort::compare
