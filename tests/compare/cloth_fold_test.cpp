// A cloth meeting itself (engine/README.md, "Collisions between bodies"): draped over a thin rod
// and dropped upright onto a floor, where it piles up in folds. The exact count of intersecting
// triangle pairs (compare/intersections.hpp) must be zero at every frame (every 10 ms), with
// semi-implicit Euler and with implicit Euler.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ressort/compare/intersections.hpp"
#include "ressort/ressort.hpp"
#include "world_fixtures.hpp"
#include "world_intersections.hpp"

namespace ressort {
namespace {

using Eigen::Vector3d;

struct Fold {
  std::int64_t worst = 0;              // most intersecting pairs at any frame
  CollisionStats stats;                // what the collision handling did
  double kinetic = 0.0;                // J, at the end
  Vector3d centre = Vector3d::Zero();  // m, at the end
};

// A 32×32 cloth of 1 m and 0.1 kg (k = 100 N/m, c = 0.05 N·s/m), self-colliding with a 4 mm
// thickness (edges are 32 mm), on a floor with μs = 0.5; `upright` stands it in a vertical plane
// from 0.55 m up, otherwise it falls flat from 0.5 m across a rod (a capsule of radius 2 cm at
// x = 0.1 m, 0.25 m up, μs = 0.8) so that it drapes over it, its halves reaching the floor.
Fold run_fold(bool upright, Integrator integrator, double dt, double duration) {
  WorldSettings s;
  s.dt = dt;
  s.integrator = integrator;
  World world(s, Vector3d(0, -9.81, 0));
  world.add_collider(Collider{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()});
  BodyDef cloth = test::cloth_def(32, 1.0, 0.5, 100.0, 0.05);
  if (upright) {
    // (x, y, z) → (x, z + 0.55, y + a 1 cm ripple): a sheet that buckles as it lands.
    for (int i = 0; i < cloth.size(); ++i) {
      const Vector3d p = cloth.positions.col(i);
      cloth.positions.col(i) = Vector3d(p.x(), p.z() + 0.55, p.y() + 0.01 * std::sin(7.0 * p.x()));
    }
  } else {
    world.add_collider(Collider{Capsule{Vector3d(0.1, 0.25, -1), Vector3d(0.1, 0.25, 1), 0.02},
                                Surface{0.8, 0.4, 0.0}, Vector3d::Zero()});
  }
  cloth.collision.self = true;
  cloth.collision.thickness = 0.004;
  cloth.collision.surface = {0.3, 0.2, 0.0};
  const BodyId c = world.add_body(cloth);
  Fold f;
  const int frame = static_cast<int>(std::lround(0.01 / dt));
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 1; k <= steps; ++k) {
    const StepStatus& st = world.step();
    EXPECT_TRUE(st.ok()) << st.message();
    if (!st.ok()) break;
    if (k % frame == 0) f.worst = std::max(f.worst, test::intersections(world, {c}));
  }
  f.stats = world.collision_stats();
  f.kinetic = world.energy(c).kinetic;
  f.centre = world.state(c).x.rowwise().mean();
  return f;
}

// Dropped upright it lands in folds: thousands of self-contacts, no intersecting pair.
TEST(ClothFold, AClothDroppedUprightPilesUpWithoutCrossingItselfSemiImplicit) {
  const Fold f = run_fold(true, Integrator::semi_implicit_euler, 1e-4, 1.0);
  EXPECT_EQ(f.worst, 0);
  EXPECT_GT(f.stats.proximity, 1000);
  EXPECT_LT(f.centre.y(), 0.15);  // down on the floor
}
TEST(ClothFold, AClothDroppedUprightPilesUpWithoutCrossingItselfImplicit) {
  const Fold f = run_fold(true, Integrator::implicit_euler, 1e-3, 1.0);
  EXPECT_EQ(f.worst, 0);
  EXPECT_GT(f.stats.proximity, 100);
  EXPECT_LT(f.centre.y(), 0.15);
}

// Across the rod it drapes, its halves swinging against each other, and comes to rest hanging.
TEST(ClothFold, AClothDrapedOverARodComesToRestWithoutCrossingItselfSemiImplicit) {
  const Fold f = run_fold(false, Integrator::semi_implicit_euler, 1e-4, 1.5);
  EXPECT_EQ(f.worst, 0);
  EXPECT_GT(f.stats.proximity, 0);
  EXPECT_LT(f.kinetic, 1e-3);     // J; it fell from 0.5 m with 0.49 J of potential energy
  EXPECT_GT(f.centre.y(), 0.05);  // held by the rod
}
TEST(ClothFold, AClothDrapedOverARodComesToRestWithoutCrossingItselfImplicit) {
  const Fold f = run_fold(false, Integrator::implicit_euler, 1e-3, 1.5);
  EXPECT_EQ(f.worst, 0);
  EXPECT_LT(f.kinetic, 1e-3);
  EXPECT_GT(f.centre.y(), 0.05);
}

}  // namespace
}  // namespace ressort
