// Bodies that touch, checked by the independent exact count of intersecting triangle pairs
// (compare/intersections.hpp, CGAL's exact predicates): a jelly thrown through a hanging cloth at
// 20 and 50 m/s never crosses it, and a cube dropped on another rests on it without
// intersecting (engine/README.md, "Collisions between bodies").
#include <gtest/gtest.h>

#include <vector>

#include "ressort/compare/intersections.hpp"
#include "ressort/ressort.hpp"
#include "world_fixtures.hpp"
#include "world_intersections.hpp"

namespace ressort {
namespace {

using Eigen::Vector3d;

using test::intersections;

TEST(Intersections, CountsCrossingTrianglesAndNotNeighbours) {
  compare::SurfaceMesh a, b;
  a.vertices.resize(3, 4);
  a.vertices << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0;  // a unit square in z = 0, two triangles
  a.triangles = {{0, 1, 2}, {1, 3, 2}};
  b.vertices.resize(3, 3);
  b.vertices << 0.2, 0.2, 0.2, 0.2, 0.3, 0.2, -1, 0, 1;  // a vertical triangle through it
  b.triangles = {{0, 1, 2}};
  const std::vector<compare::SurfaceMesh> both{a, b}, alone{a};
  EXPECT_EQ(compare::intersecting_triangle_pairs(alone), 0);  // neighbours share an edge
  EXPECT_EQ(compare::intersecting_triangle_pairs(both), 1);
  b.vertices.row(2).array() += 2.0;  // lifted clear
  EXPECT_EQ(compare::intersecting_triangle_pairs(std::vector<compare::SurfaceMesh>{a, b}), 0);
}

// A 16×16 cloth hanging from two corners in the plane z = 0, and a jelly cube thrown along −z at
// it. The cloth's surface is checked against the cube's after every step.
void throw_through_cloth(double speed) {
  WorldSettings s;
  s.dt = 2.5e-4;
  s.integrator = Integrator::semi_implicit_euler;
  World world(s, Vector3d(0, -9.81, 0));
  BodyDef cloth = test::cloth_def(16, 1.0, 0.0, 500.0, 0.05);
  // Stand it up: (x, y, z) → (x, z + 1, y) puts it in the plane z = 0 between y = 0.5 and 1.5.
  for (int i = 0; i < cloth.size(); ++i) {
    const Vector3d p = cloth.positions.col(i);
    cloth.positions.col(i) = Vector3d(p.x(), p.z() + 1.0, p.y());
  }
  cloth.pins = {0, 15};
  BodyDef jelly = test::jelly_cube_def(3, 0.2, {-0.1, 0.9, 0.1}, 0.5);
  jelly.velocities = Eigen::Matrix3Xd::Zero(3, jelly.size());
  jelly.velocities.row(2).setConstant(-speed);
  for (BodyDef* d : {&cloth, &jelly}) {
    d->collision.with_bodies = true;
    d->collision.thickness = 0.005;
  }
  cloth.collision.self = true;  // it wraps around the cube: its folds must not cross either
  const BodyId c = world.add_body(cloth), j = world.add_body(jelly);
  const int steps = static_cast<int>(0.05 / s.dt);
  for (int k = 0; k < steps; ++k) {
    const StepStatus& st = world.step();
    ASSERT_TRUE(st.ok()) << st.message();
    ASSERT_EQ(intersections(world, {c, j}), 0) << "at step " << k + 1 << ", " << speed << " m/s";
  }
  // It did hit the cloth: the cloth was carried along −z.
  EXPECT_LT(world.state(c).x.row(2).mean(), -0.01);
}

TEST(BodyContact, AJellyThrownAtAClothAt20MetresPerSecondNeverCrossesIt) {
  throw_through_cloth(20.0);
}
TEST(BodyContact, AJellyThrownAtAClothAt50MetresPerSecondNeverCrossesIt) {
  throw_through_cloth(50.0);
}

// Two cubes of 1 kg, one dropped 6 cm onto the other, on a floor: no pair of their triangles
// intersects at any step, and the floor ends up carrying the weight of both.
TEST(BodyContact, ACubeDroppedOnAnotherRestsOnItWithoutIntersecting) {
  WorldSettings s;
  s.dt = 5e-4;
  s.integrator = Integrator::semi_implicit_euler;
  World world(s, Vector3d(0, -9.81, 0));
  world.add_collider(Collider{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()});
  BodyDef lower = test::jelly_cube_def(3, 0.2, {-0.1, 0.0, -0.1}, 1.0, 2000.0, 5.0);
  BodyDef upper = test::jelly_cube_def(3, 0.2, {-0.05, 0.26, -0.08}, 1.0, 2000.0, 5.0);
  for (BodyDef* d : {&lower, &upper}) {
    d->collision.with_bodies = true;
    d->collision.thickness = 0.005;
    d->collision.surface = {0.5, 0.4, 0.0};
  }
  const BodyId a = world.add_body(lower), b = world.add_body(upper);
  // N, summed over the last 400 steps: the contact forces on both bodies, in which the impulses
  // between them cancel (equal and opposite, momentum kept to 1e-12), leaving the floor's.
  double floor_force = 0.0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(world.step().ok());
    ASSERT_EQ(intersections(world, {a, b}), 0) << "at step " << k + 1;
    if (k >= 3600)
      floor_force += world.contact_forces(a).row(1).sum() + world.contact_forces(b).row(1).sum();
  }
  // The floor carries both: its mean reaction over the last 0.2 s is their weight within 1% (the
  // rocking left, ~6 mm/s, moves the load by well under that).
  EXPECT_NEAR(floor_force / 400.0, 2.0 * 9.81, 0.01 * 2.0 * 9.81);
  // Resting on it: the upper cube's centre above the lower's top face by about half its side
  // (its overhanging part droops over the edge, so its lowest point is not the measure), and
  // still.
  const double top = world.state(a).x.row(1).maxCoeff();
  const double centre = world.state(b).x.row(1).mean();
  EXPECT_GT(centre, top + 0.08);
  EXPECT_LT(centre, top + 0.11);
  EXPECT_LT(world.state(b).v.rowwise().mean().norm(), 1e-2);
}

}  // namespace
}  // namespace ressort
