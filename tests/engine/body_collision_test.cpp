// Collisions between bodies and within a body (engine/README.md, "Collisions between bodies"):
// the narrow-phase geometry against closed forms, that a world without collisions pays nothing,
// exact momentum conservation, and Coulomb friction between two bodies on an incline.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "collide/geometry.hpp"
#include "ressort/ressort.hpp"
#include "world_fixtures.hpp"

namespace ressort {
namespace {

using collide::coplanarity_times;
using collide::edge_edge;
using collide::point_triangle;
using Eigen::Vector3d;
using test::cloth_def;
using test::jelly_cube_def;

TEST(CollisionGeometry, PointAboveATriangleIsAtItsHeight) {
  const auto r = point_triangle({0.25, 0.25, 0.3}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(r.distance, 0.3);
  EXPECT_NEAR(r.weights[0], 0.5, 1e-15);
  EXPECT_NEAR(r.weights[1], 0.25, 1e-15);
  EXPECT_NEAR(r.weights[2], 0.25, 1e-15);
  EXPECT_TRUE(r.normal.isApprox(Vector3d::UnitZ()));
  // Beyond the edge x + y = 1: the closest point is on that edge.
  const auto e = point_triangle({1, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(e.distance, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(e.weights[1], 0.5, 1e-15);
}

TEST(CollisionGeometry, SkewSegmentsAreTheirCommonPerpendicularApart) {
  const auto r = edge_edge({-1, 0, 0}, {1, 0, 0}, {0.5, -1, 0.2}, {0.5, 1, 0.2});
  EXPECT_NEAR(r.distance, 0.2, 1e-15);
  EXPECT_NEAR(r.s, 0.75, 1e-15);
  EXPECT_NEAR(r.t, 0.5, 1e-15);
  EXPECT_TRUE(r.normal.isApprox(-Vector3d::UnitZ()));
}

// A point falling through a triangle's plane: coplanar exactly at τ = (z0 − 0) / (z0 − z1).
TEST(CollisionGeometry, CoplanarityCubicFindsTheCrossingTime) {
  std::array<double, 3> times{};
  const std::array<Vector3d, 4> x{Vector3d(0.2, 0.2, 0.3), Vector3d(0, 0, 0), Vector3d(1, 0, 0),
                                  Vector3d(0, 1, 0)};
  const std::array<Vector3d, 4> d{Vector3d(0, 0, -0.4), Vector3d::Zero(), Vector3d::Zero(),
                                  Vector3d::Zero()};
  ASSERT_EQ(coplanarity_times(x, d, times), 1);
  EXPECT_NEAR(times[0], 0.75, 1e-11);  // the bisection's bracket, 1e-12
  // A rotating triangle (cubic in τ): every sign change is a root; check f there is ~0.
  const std::array<Vector3d, 4> d2{Vector3d(0, 0, -0.6), Vector3d(0, 0, 0.5), Vector3d(0, 0, -0.5),
                                   Vector3d(0.3, 0.1, 0.8)};
  const int n = coplanarity_times(x, d2, times);
  ASSERT_GE(n, 1);
  for (int k = 0; k < n; ++k) {
    std::array<Vector3d, 4> y;
    for (std::size_t i = 0; i < 4; ++i) y[i] = x[i] + times[static_cast<std::size_t>(k)] * d2[i];
    EXPECT_NEAR((y[1] - y[0]).dot((y[2] - y[0]).cross(y[3] - y[0])), 0.0, 1e-11);
  }
}

WorldSettings settings_at(double dt) {
  WorldSettings s;
  s.dt = dt;
  s.integrator = Integrator::semi_implicit_euler;
  return s;
}

// No collision term unless a body turns it on: two cubes that overlap pass through each other,
// and each moves bit for bit as it does alone.
TEST(BodyCollisions, OffByDefaultBodiesPassThroughAndPayNothing) {
  BodyDef a = jelly_cube_def(3, 0.2, {0, 0, 0});
  BodyDef b = jelly_cube_def(3, 0.2, {0.1, 0.05, 0});
  a.velocities = Eigen::Matrix3Xd::Zero(3, a.size());
  a.velocities.row(0).setConstant(1.0);
  World both(settings_at(1e-3)), alone(settings_at(1e-3));
  const BodyId ia = both.add_body(a);
  both.add_body(b);
  const BodyId solo = alone.add_body(a);
  for (int k = 0; k < 200; ++k) {
    both.step();
    alone.step();
  }
  EXPECT_TRUE(test::same_bits(both.state(ia), alone.state(solo)));
}

// Two cubes collide head-on and off-centre without gravity: every impulse is equal and opposite
// over the particles carrying its contact points (Σ α_j = 0), and springs are internal, so the
// total momentum only sees round-off: 1e-12 relative leaves 1e4 of headroom over 2000 steps of
// ~1e-16 relative error each.
TEST(BodyCollisions, TwoBodiesCollidingConserveLinearMomentum) {
  BodyDef a = jelly_cube_def(3, 0.2, {0, 0, 0}, 1.0);
  BodyDef b = jelly_cube_def(3, 0.2, {0.3, 0.07, 0.05}, 2.5);
  for (BodyDef* d : {&a, &b}) {
    d->collision.with_bodies = true;
    d->collision.thickness = 0.01;
    d->collision.surface = {0.4, 0.3, 0.2};
  }
  a.velocities = Eigen::Matrix3Xd::Zero(3, a.size());
  a.velocities.row(0).setConstant(2.0);
  a.velocities.row(1).setConstant(0.3);
  b.velocities = Eigen::Matrix3Xd::Zero(3, b.size());
  b.velocities.row(0).setConstant(-1.0);
  World world(settings_at(2.5e-4), std::nullopt);
  const BodyId ia = world.add_body(a), ib = world.add_body(b);
  auto momentum = [&]() {
    Vector3d p = Vector3d::Zero();
    for (BodyId id : {ia, ib}) p += world.state(id).v * world.model(id).mass;
    return p;
  };
  const Vector3d p0 = momentum();
  const double vx_before = world.state(ia).v.row(0).mean();
  for (int k = 0; k < 2000; ++k) world.step();
  EXPECT_LE((momentum() - p0).norm(), 1e-12 * p0.norm());
  // They did meet: cube a lost its approach speed to b.
  EXPECT_LT(world.state(ia).v.row(0).mean(), 0.5 * vx_before);
  // And no particle of a ended inside b's extent along x.
  EXPECT_LT(world.state(ia).x.row(0).maxCoeff(), world.state(ib).x.row(0).minCoeff());
}

// The tilting table: a small patch rests on a rigid floor (a body whose particles are all pinned)
// while gravity turns slowly from the floor's normal to an angle α from it (0.5 s, quasi-static:
// the block's springs follow without a transient), then stays there for 0.5 s. Coulomb's law
// with the pair's coefficients √(μ_A μ_B) — μs = 0.4, μd = 0.3 — says the block
// holds for tan α ≤ μs − 0.05 and slides for tan α ≥ μs + 0.05 with acceleration
// g (sin α − μd cos α).
struct Tilt {
  double slip;          // m, of the block along the slope in the last 0.5 s
  double v0;            // m/s, its velocity when the turn ended
  double acceleration;  // m/s², the slide's by Coulomb's law
};
Tilt tilt_table(double tan_alpha) {
  const double alpha = std::atan(tan_alpha), g = 9.81, h = 5e-4;
  BodyDef floor;
  floor.positions.resize(3, 4);
  floor.positions << -3, 3, -3, 3, 0, 0, 0, 0, -1, -1, 1, 1;
  floor.triangles = {{0, 2, 1}, {1, 2, 3}};
  floor.pins = {0, 1, 2, 3};
  floor.collision.with_bodies = true;
  floor.collision.thickness = 0.004;
  floor.collision.surface = {0.64, 0.36, 0.0};  // with the block's 0.25 / 0.25: μs 0.4, μd 0.3
  // A stiff 3×3 patch: a flat block, so that every contact carries the same share of the load.
  // (A tall elastic cube tips its load onto its front row; with μd < tan α < μs the back rows
  // slip first and the slip cascades to the front — engine/README.md, "Collisions between
  // bodies", on friction.)
  BodyDef block = cloth_def(3, 0.1, 0.004, 4000.0, 1.0);
  block.collision.with_bodies = true;
  block.collision.thickness = 0.004;
  block.collision.surface = {0.25, 0.25, 0.0};
  World world(settings_at(h), Vector3d(0, -g, 0));
  world.add_body(floor);
  const BodyId b = world.add_body(block);
  // Mean x position or velocity of the patch's 9 particles.
  auto bottom = [&](const Eigen::Matrix3Xd& m) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < 3; ++l) sum += m(0, 3 * i + l);
    return sum / 9.0;
  };
  const int turn = 1000, hold = 1000;
  for (int k = 1; k <= turn; ++k) {
    const double theta = alpha * k / turn;
    world.set_gravity(Vector3d(g * std::sin(theta), -g * std::cos(theta), 0.0));
    world.step();
  }
  const double before = bottom(world.state(b).x), v0 = bottom(world.state(b).v);
  for (int k = 0; k < hold; ++k) world.step();
  return {bottom(world.state(b).x) - before, v0, g * (std::sin(alpha) - 0.3 * std::cos(alpha))};
}

TEST(BodyCollisions, FrictionBetweenBodiesHoldsBelowAndSlidesAboveTheStaticLimit) {
  // Below: a sticking contact cancels the bottom's tangential velocity at every step, so it does
  // not creep at all: 1e-9 m is round-off on positions of 1e-1 m over 1000 steps.
  const Tilt hold = tilt_table(0.4 - 0.05);
  EXPECT_LT(std::abs(hold.slip), 1e-9) << hold.slip;
  // Above: it slides with the dynamic coefficient, d = v0 t + ½ a t² over the last 0.5 s (v0 from
  // the end of the turn, when it had started to slide). 3%: the bottom layer's slip speed
  // oscillates with the block's springs as friction drags it.
  const Tilt slide = tilt_table(0.4 + 0.05);
  const double expected = slide.v0 * 0.5 + 0.5 * slide.acceleration * 0.25;
  EXPECT_GT(slide.v0, 0.0);
  EXPECT_NEAR(slide.slip, expected, 0.03 * expected) << slide.v0;
}

// The issue's case: a jelly cube on a pinned cloth sheet, tilted by turning gravity as above.
// With μd = μs (0.4 for the pair: 0.64 and 0.25 on each side) the slip cascade of a tall elastic
// cube cannot start a slide below μs, so the static threshold is what is measured: the cube's
// bottom layer holds at tan α = μs − 0.05 and slides at μs + 0.05.
double jelly_on_cloth_slip(double tan_alpha) {
  const double alpha = std::atan(tan_alpha), g = 9.81, h = 5e-4;
  BodyDef sheet = cloth_def(9, 1.0, 0.0, 500.0, 0.05);  // 9×9 particles, all pinned
  for (int i = 0; i < sheet.size(); ++i) sheet.pins.push_back(i);
  sheet.collision.with_bodies = true;
  sheet.collision.thickness = 0.004;
  sheet.collision.surface = {0.64, 0.64, 0.0};
  BodyDef jelly = jelly_cube_def(3, 0.1, {-0.05, 0.004, -0.05}, 0.5, 4000.0, 1.0);
  jelly.collision.with_bodies = true;
  jelly.collision.thickness = 0.004;
  jelly.collision.surface = {0.25, 0.25, 0.0};
  World world(settings_at(h), Vector3d(0, -g, 0));
  world.add_body(sheet);
  const BodyId b = world.add_body(jelly);
  auto bottom_x = [&]() {  // the bottom layer: particles (i, 0, l), index 9 i + l
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < 3; ++l) sum += world.state(b).x(0, 9 * i + l);
    return sum / 9.0;
  };
  for (int k = 1; k <= 1000; ++k) {
    const double theta = alpha * k / 1000;
    world.set_gravity(Vector3d(g * std::sin(theta), -g * std::cos(theta), 0.0));
    world.step();
  }
  const double before = bottom_x();
  for (int k = 0; k < 1000; ++k) world.step();
  return bottom_x() - before;
}

TEST(BodyCollisions, AJellyCubeOnAPinnedClothHoldsBelowAndSlidesAboveTheStaticLimit) {
  // Held: below 10 µm in 0.5 s — the cube's back rows, which carry less of its weight, slip by
  // fractions of a micrometre before the front takes the load (2e-7 m measured), four orders
  // below a slide; sliding: at least 1 cm in the last 0.5 s (it accelerates at
  // g (sin α − μ cos α) ≈ 0.45 m/s², ≥ 5.6 cm from rest).
  EXPECT_LT(std::abs(jelly_on_cloth_slip(0.4 - 0.05)), 1e-5);
  EXPECT_GT(jelly_on_cloth_slip(0.4 + 0.05), 0.01);
}

TEST(BodyCollisions, SelfCollisionThicknessMustBeBelowHalfTheShortestEdge) {
  BodyDef cloth = cloth_def(5, 1.0);  // edges 0.25 m (diagonals longer)
  cloth.collision.self = true;
  cloth.collision.thickness = 0.2;
  World world(settings_at(1e-3));
  try {
    world.add_body(cloth);
    FAIL() << "accepted";
  } catch (const DefinitionError& e) {
    EXPECT_EQ(e.issue().path, "/collision/thickness");
    EXPECT_NE(std::string(e.what()).find("half the shortest surface edge (0.125 m)"),
              std::string::npos)
        << e.what();
  }
  cloth.collision.thickness = 0.01;
  EXPECT_NO_THROW(world.add_body(cloth));
}

}  // namespace
}  // namespace ressort
