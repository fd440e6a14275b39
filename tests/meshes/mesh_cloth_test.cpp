// Cloth networks: spring counts by formula, masses, stiffness from a modulus, pins, and a cloth
// loaded from OBJ that hangs from two corners and settles.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_test_support.hpp"
#include "ressort/meshes/cloth.hpp"
#include "ressort/meshes/import.hpp"
#include "ressort/meshes/load_network.hpp"
#include "ressort/stability.hpp"
#include "ressort/world.hpp"

namespace {

using mesh_test::error_of;
using mesh_test::models_dir;
using mesh_test::shared;
using namespace ressort::meshes;

/// Every kind built, k = 100 N/m.
NetworkOptions all_kinds() {
  NetworkOptions o;
  o.structural = SpringKindOptions{100.0, 0.0, 0.0};
  o.shear = SpringKindOptions{100.0, 0.0, 0.0};
  o.bending = SpringKindOptions{100.0, 0.0, 0.0};
  return o;
}

struct Counts {
  int structural, shear, bending;
};

/// A grid of m × m cells ((m+1)² vertices). Quads: sides 2m(m+1), both diagonals of each cell
/// 2m², skip-one along rows and columns 2(m+1)(m−1). Triangles with every diagonal the same way:
/// sides plus one diagonal per cell 2m(m+1) + m²; one shear spring per interior edge, that is
/// every edge but the 4m on the boundary, 3m² − 2m; skip-one along rows, columns and the
/// diagonal lines 2(m+1)(m−1) + (m−1)².
Counts grid_counts(int m, bool quads) {
  if (quads) return {2 * m * (m + 1), 2 * m * m, 2 * (m + 1) * (m - 1)};
  return {2 * m * (m + 1) + m * m, 3 * m * m - 2 * m, 2 * (m + 1) * (m - 1) + (m - 1) * (m - 1)};
}

TEST(Cloth, ShippedGridsHaveTheSpringCountsOfTheirFormulas) {
  for (const int n : {16, 32, 64}) {
    for (const bool quads : {false, true}) {
      const std::string file = std::string(quads ? "cloth_quad_" : "cloth_tri_") +
                               std::to_string(n) + "x" + std::to_string(n) + ".obj";
      const Network net = load_network(models_dir / file, all_kinds());
      const Counts c = grid_counts(n - 1, quads);
      EXPECT_EQ(net.size(), n * n) << file;
      EXPECT_EQ(net.spring_count(SpringKind::structural), c.structural) << file;
      EXPECT_EQ(net.spring_count(SpringKind::shear), c.shear) << file;
      EXPECT_EQ(net.spring_count(SpringKind::bending), c.bending) << file;
      EXPECT_EQ(net.topology.boundary_edges, 4 * (n - 1)) << file;
    }
  }
  // The quad 64×64 grid is the benchmark's network: 23,938 springs (README, "Results").
  EXPECT_EQ(load_network(models_dir / "cloth_quad_64x64.obj", all_kinds()).model.springs.size(),
            23938u);
}

TEST(Cloth, BulletClothCountsByHand) {
  RESSORT_REQUIRE_SHARED_MESHES();
  const Network net = load_network(shared("bullet3/cloth_z_up.obj"), all_kinds());
  // 5×5 vertices, 4×4 cells, each cut by a diagonal running the same way (the file's layout).
  EXPECT_EQ(net.size(), 25);
  EXPECT_EQ(net.spring_count(SpringKind::structural), 56);
  EXPECT_EQ(net.spring_count(SpringKind::shear), 56 - 16);              // interior edges
  EXPECT_EQ(net.spring_count(SpringKind::bending), 2 * 5 * 3 + 3 * 3);  // rows, columns, diagonals
}

TEST(Cloth, RestLengthsAreTheMeshAndKindsCanBeLeftOut) {
  NetworkOptions o;
  o.structural = SpringKindOptions{50.0, 0.0, 0.2};
  const Network net = load_network(models_dir / "cloth_tri_16x16.obj", o);
  ASSERT_EQ(net.model.springs.size(), static_cast<std::size_t>(grid_counts(15, false).structural));
  for (const ressort::Spring& s : net.model.springs) {
    EXPECT_EQ(s.rest_length, (net.rest.col(s.j) - net.rest.col(s.i)).norm());
    EXPECT_EQ(s.stiffness, 50.0);
    EXPECT_EQ(s.damping, 0.2);
  }
  EXPECT_EQ(net.spring_count(SpringKind::shear), 0);
  EXPECT_EQ(net.spring_count(SpringKind::bending), 0);
}

TEST(Cloth, TotalMassIsExactAndLumpedByArea) {
  NetworkOptions o = all_kinds();
  o.mass.total = 0.3;
  const Network tri = load_network(models_dir / "cloth_tri_16x16.obj", o);
  // Sum of 256 doubles: round-off only.
  EXPECT_NEAR(tri.model.mass.sum(), 0.3, 1e-15);
  // Triangles, diagonal (i, j)–(i+1, j+1): vertex (0, 0) touches 2 triangles, (15, 0) one, an
  // interior vertex 6; each gets a third of each triangle's area (equal areas to float precision).
  const double one = tri.model.mass[15];  // vertex i + 16 j = (15, 0)
  EXPECT_NEAR(tri.model.mass[0] / one, 2.0, 1e-6);
  EXPECT_NEAR(tri.model.mass[17] / one, 6.0, 1e-6);

  NetworkOptions d = all_kinds();
  d.mass.density = 0.2;  // kg/m² over the 1 m² sheet
  const Network quad = load_network(models_dir / "cloth_quad_16x16.obj", d);
  EXPECT_NEAR(quad.model.mass.sum(), 0.2, 0.2 * 1e-6);  // area from float coordinates
  // Quads: a quarter of the cell to each corner; a corner touches 1 cell, an edge vertex 2, an
  // interior vertex 4.
  EXPECT_NEAR(quad.model.mass[17] / quad.model.mass[0], 4.0, 1e-6);
  EXPECT_NEAR(quad.model.mass[1] / quad.model.mass[0], 2.0, 1e-6);
  EXPECT_NEAR(quad.model.mass[0], 0.2 / (4 * 15 * 15), 1e-9);
}

TEST(Cloth, StiffnessFromAModulus) {
  NetworkOptions o;
  o.structural = SpringKindOptions{0.0, 1e6, 0.0};  // E = 1 MPa
  o.thickness = 1e-3;                               // 1 mm
  const Network net = load_network(models_dir / "cloth_quad_16x16.obj", o);
  // k = E t A / (n L²) = 1e6 · 1e-3 · 1 m² / (480 · (1/15 m)²) = 468.75 N/m; coordinates are
  // floats (relative 6e-8), so L² and A carry about 1e-7.
  for (const ressort::Spring& s : net.model.springs)
    EXPECT_NEAR(s.stiffness, 468.75, 468.75 * 1e-6);
  // The energy identity behind the formula: Σ k_e L_e² = E t A.
  double sum = 0.0;
  for (const ressort::Spring& s : net.model.springs)
    sum += s.stiffness * s.rest_length * s.rest_length;
  EXPECT_NEAR(sum, 1e6 * 1e-3 * net.area, 1e-9 * sum);
}

TEST(Cloth, PinsByIndexBoxNearestPointAndGroup) {
  NetworkOptions o = all_kinds();
  o.pins.indices = {5};
  o.pins.boxes.push_back(
      Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0.49), Eigen::Vector3d(1, 1, 1)));
  o.pins.nearest.push_back(
      Eigen::Vector3d(-0.6, 0.1, -0.6));  // nearest: vertex 0 at (−0.5, 0, −0.5)
  const Network net = load_network(models_dir / "cloth_tri_16x16.obj", o);
  int pinned = 0;
  for (int i = 0; i < net.size(); ++i) pinned += net.model.is_pinned(i);
  EXPECT_EQ(pinned, 16 + 2);  // the row z = 0.5 (16 vertices), vertex 5 and vertex 0
  EXPECT_TRUE(net.model.is_pinned(0));
  EXPECT_TRUE(net.model.is_pinned(5));
  EXPECT_TRUE(net.model.is_pinned(16 * 15 + 3));

  NetworkOptions g = all_kinds();
  g.pins.groups = {"cloth"};  // the whole sheet (`o cloth` in the file)
  const Network all = load_network(models_dir / "cloth_tri_16x16.obj", g);
  for (int i = 0; i < all.size(); ++i) EXPECT_TRUE(all.model.is_pinned(i));
}

TEST(Cloth, BadPinsAndOptionsAreRefusedWithAMessage) {
  const auto file = models_dir / "cloth_tri_16x16.obj";
  NetworkOptions o = all_kinds();
  o.pins.indices = {256};
  EXPECT_EQ(error_of([&] { load_network(file, o); }),
            "cloth_tri_16x16.obj: pin index 256 is out of range, the network has 256 particles "
            "(indices count from 0, as `ressort info` numbers them)");
  o = all_kinds();
  o.pins.groups = {"sleeve"};
  EXPECT_EQ(error_of([&] { load_network(file, o); }),
            "cloth_tri_16x16.obj: no group named 'sleeve' (the groups are: cloth)");
  o = all_kinds();
  o.pins.boxes.push_back(Eigen::AlignedBox3d(Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(6, 6, 6)));
  EXPECT_NE(error_of([&] { load_network(file, o); }).find("contains no particle"),
            std::string::npos);
  o = all_kinds();
  o.shear->modulus = 1e6;  // both a stiffness and a modulus
  EXPECT_EQ(error_of([&] { load_network(file, o); }),
            "cloth_tri_16x16.obj: shear springs need exactly one of a stiffness (N/m) and a "
            "modulus (Pa)");
  o = all_kinds();
  o.mass.total = -1.0;
  EXPECT_EQ(error_of([&] { load_network(file, o); }),
            "cloth_tri_16x16.obj: total mass must be > 0 kg, got -1");
}

TEST(Cloth, HangingClothFromObjSettlesWithoutNan) {
  // The 16×16 sheet turned upright (rotation 90° about x: the x–z plane becomes the x–y plane),
  // pinned at its two top corners, under gravity. Light axial damping (heavy damping would cut
  // the explicit stable step) and drag at a rate ν/m = 5 1/s settle it within 8 s.
  NetworkOptions o;
  o.structural = SpringKindOptions{200.0, 0.0, 0.01};
  o.shear = SpringKindOptions{50.0, 0.0, 0.005};
  o.bending = SpringKindOptions{5.0, 0.0, 0.001};
  o.mass.total = 0.1;
  o.import.placement.rotation_deg = Eigen::Vector3d(90, 0, 0);
  o.pins.nearest = {Eigen::Vector3d(-0.5, 0.5, 0), Eigen::Vector3d(0.5, 0.5, 0)};
  const Network net = load_network(models_dir / "cloth_tri_16x16.obj", o);
  ressort::Model model = net.model;
  model.gravity = Eigen::Vector3d(0, -9.81, 0);
  model.viscous_drag = 2e-3;  // N·s/m per particle of 0.1/256 kg

  const double omega = ressort::estimate_omega_max(model, net.rest).power_iteration;
  const double dt = 0.5 * *ressort::stable_step(ressort::Integrator::semi_implicit_euler, omega);
  ressort::State start{net.rest, Eigen::Matrix3Xd::Zero(3, net.size())};
  ressort::WorldSettings settings;
  settings.integrator = ressort::Integrator::semi_implicit_euler;
  settings.dt = dt;
  ressort::World world(model, start, settings);
  const int steps = static_cast<int>(std::ceil(8.0 / dt));  // 8 s of simulated time
  for (int n = 0; n < steps; ++n) ASSERT_TRUE(world.step().ok()) << world.status().message();
  EXPECT_TRUE(world.state().x.allFinite());
  // Static: net force below 1% of each particle's weight, speeds below 1 mm/s (residual is
  // |v|/(g·1 s)). The hanging shape has sagged: the bottom edge is below its rest height.
  const ressort::Residual r = world.residual();
  EXPECT_LT(r.force, 1e-2);
  EXPECT_LT(r.speed, 1e-3 / 9.81);
  const int bottom_middle = 16 * 15 + 7;  // row z = 0.5 of the file, now at y = −0.5
  EXPECT_LT(world.state().x(1, bottom_middle), net.rest(1, bottom_middle));
}

}  // namespace
