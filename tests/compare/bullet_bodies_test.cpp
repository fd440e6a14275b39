// Several bodies in Bullet 3.24 (compare/README.md §15): one soft body per scene body, contact
// between bodies and within a body through VF_DD and setSelfCollision, friction combined as
// ressort does, faces from a lattice's boundary; a scene of one body without contact is its
// network bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "networks.hpp"
#include "ressort/compare/bullet_bodies.hpp"
#include "ressort/compare/bullet_network.hpp"
#include "ressort/compare/intersections.hpp"
#include "world_fixtures.hpp"

namespace ressort::compare {
namespace {

using Eigen::Vector3d;

using test::mentions;

/// A scene of `defs`, in order, their networks concatenated as Scene::model holds them, with
/// gravity g and `colliders`.
scene::Scene scene_of(const std::vector<BodyDef>& defs, const Vector3d& g,
                      const std::vector<Collider>& colliders = {}, double dt = 1e-3) {
  scene::Scene s;
  s.name = "bodies";
  s.settings.dt = dt;
  s.duration = 1.0;
  s.frame_rate = 60.0;
  int total = 0;
  for (const BodyDef& d : defs) total += d.size();
  s.model.mass.resize(total);
  s.model.pinned.assign(static_cast<std::size_t>(total), false);
  s.initial.x.resize(3, total);
  s.initial.v.resize(3, total);
  int first = 0;
  for (std::size_t b = 0; b < defs.size(); ++b) {
    const Model m = to_model(defs[b]);
    const State st = initial_state(defs[b]);
    const int n = defs[b].size();
    s.model.mass.segment(first, n) = m.mass;
    for (int i = 0; i < n; ++i)
      s.model.pinned[static_cast<std::size_t>(first + i)] = m.is_pinned(i);
    for (Spring sp : m.springs) {
      sp.i += first;
      sp.j += first;
      s.model.springs.push_back(sp);
    }
    s.initial.x.middleCols(first, n) = st.x;
    s.initial.v.middleCols(first, n) = st.v;
    scene::SceneBody& body = s.bodies.emplace_back();
    body.name = "body " + std::to_string(b);
    body.own = defs[b];  // its particles and springs are read from the scene (SceneBody)
    body.first_particle = first;
    body.particle_count = n;
    body.first_spring = s.model.springs.size() - m.springs.size();
    body.spring_count = m.springs.size();
    first += n;
  }
  s.model.gravity = g;
  s.model.colliders = colliders;
  return s;
}

std::int64_t intersections(const scene::Scene& scene, const Eigen::Matrix3Xd& x,
                           SurfaceKind kind = SurfaceKind::drawn) {
  return intersecting_triangle_pairs(surface_meshes(scene, x, kind));
}

/// Each undirected edge of `faces` and how many faces have it.
std::map<std::pair<int, int>, int> edge_uses(const std::vector<std::array<int, 3>>& faces) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return uses;
}

// The lattice's boundary is found from the springs alone: for the fixture cube, whose drawn
// surface is that boundary, the same squares (two triangles each), closed, wound outwards.
TEST(BulletBodies, LatticeBoundaryIsTheCubesSurface) {
  for (int n : {2, 3, 4}) {
    const BodyDef cube = test::jelly_cube_def(n, 0.2, Vector3d(0.1, 0.2, 0.3));
    const auto faces = lattice_boundary_faces(cube);
    ASSERT_EQ(faces.size(), cube.triangles.size()) << n;
    const Vector3d centre = cube.positions.rowwise().mean();
    std::set<int> on_faces, on_surface;
    for (const auto& f : faces) {
      const Vector3d a = cube.positions.col(f[0]), b = cube.positions.col(f[1]),
                     c = cube.positions.col(f[2]);
      EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre), 0.0);  // outwards
      on_faces.insert(f.begin(), f.end());
    }
    for (const auto& t : cube.triangles) on_surface.insert(t.begin(), t.end());
    EXPECT_EQ(on_faces, on_surface) << n;
    for (const auto& [edge, uses] : edge_uses(faces)) EXPECT_EQ(uses, 2);  // closed
  }
}

// A lattice jelly from a mesh: its drawn surface rides the lattice (embedding), so Bullet gets the
// lattice's boundary, a closed surface over its particles; surface_frames gives the drawn surface
// (embedding applied) or Bullet's faces per body and frame.
TEST(BulletBodies, EmbeddedJellyCollidesThroughItsLatticeBoundary) {
  const auto jelly = test::shipped_scene("jelly_drop.json");
  if (!jelly) GTEST_SKIP() << "jelly_drop.json not shipped";
  const BodyDef def = scene::body_def(*jelly, 0);
  ASSERT_GT(def.embedding.rows(), 0);
  const auto faces = bullet_faces(def);
  ASSERT_FALSE(faces.empty());
  for (const auto& [edge, uses] : edge_uses(faces)) EXPECT_EQ(uses, 2);
  // Every drawn vertex lies within the lattice's box (it rides the kept cells).
  const SurfaceMesh drawn = surface_meshes(*jelly, jelly->initial.x).front();
  EXPECT_EQ(drawn.vertices.cols(), def.embedding.rows());
  const Eigen::Vector3d lo = jelly->initial.x.rowwise().minCoeff(),
                        hi = jelly->initial.x.rowwise().maxCoeff();
  EXPECT_TRUE((drawn.vertices.colwise() - lo).minCoeff() >= -1e-12);
  EXPECT_TRUE((-(drawn.vertices.colwise() - hi)).minCoeff() >= -1e-12);
  Trajectory tr;
  tr.x = {jelly->initial.x, jelly->initial.x};
  const auto frames = surface_frames(*jelly, tr, SurfaceKind::bullet);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].front().triangles.size(), faces.size());
  EXPECT_EQ(frames[1].front().vertices.cols(), def.size());
  EXPECT_EQ(intersecting_triangle_pairs(frames[0]), 0);
  // With contact on, the plan says it collides through the lattice and why.
  scene::Scene on = *jelly;
  on.bodies.front().own.collision.self = true;
  const BulletMapping m = plan_bullet_mapping(on, on.settings.dt, BulletMode::deformable_implicit);
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_TRUE(m.bodies[0].faces_from_lattice);
  EXPECT_EQ(m.bodies[0].faces.size(), faces.size());
  EXPECT_TRUE(mentions(m.limitations, "lattice's boundary"));
}

// A scene of one body without contact is planned and built as its network: the same plan and,
// in every mode, the same trajectory bit for bit.
TEST(BulletBodies, OneBodyWithoutContactIsItsNetworkBitForBit) {
  const auto cloth = test::shipped_scene("hanging_cloth.json");
  if (!cloth) GTEST_SKIP() << "hanging_cloth.json not shipped";
  for (BulletMode mode : all_bullet_modes()) {
    BulletNetwork net(cloth->model, cloth->initial, cloth->settings.dt, mode);
    BulletNetwork scene(*cloth, cloth->settings.dt, mode);
    ASSERT_EQ(scene.mapping().bodies.size(), 1u);
    EXPECT_EQ(scene.mapping().limitations, net.mapping().limitations);
    for (int n = 0; n < 40; ++n) {
      net.step();
      scene.step();
    }
    EXPECT_TRUE(test::same_bits(net.state(), scene.state())) << bullet_mode_name(mode);
    EXPECT_EQ(scene.body_contacts(), 0);
  }
}

// Two cloths side by side without contact are two soft bodies that move as the network of both:
// Bullet's solver runs over all nodes in order, so the split changes nothing.
TEST(BulletBodies, BodiesWithoutContactMoveAsTheirNetwork) {
  BodyDef a = test::cloth_def(8, 1.0, 1.0, 500.0, 0.05, -0.6);
  BodyDef b = test::cloth_def(8, 1.0, 1.0, 500.0, 0.05, 0.6);
  a.pins = {0, 7};
  b.pins = {0, 7};
  const scene::Scene two = scene_of({a, b}, Vector3d(0, -9.81, 0), {}, 1.0 / 240.0);
  for (BulletMode mode : {BulletMode::deformable_implicit, BulletMode::deformable_explicit}) {
    const double h = mode == BulletMode::deformable_implicit ? 1.0 / 240.0 : 1e-4;
    BulletNetwork net(two.model, two.initial, h, mode);
    BulletNetwork bodies(two, h, mode);
    ASSERT_EQ(bodies.mapping().bodies.size(), 2u);
    for (int n = 0; n < 100; ++n) {
      net.step();
      bodies.step();
    }
    EXPECT_TRUE(test::same_bits(net.state(), bodies.state())) << bullet_mode_name(mode);
    EXPECT_GT((bodies.state().x - two.initial.x).norm(), 1e-3);  // it moved
  }
}

// Friction: Bullet's node–face coefficient is kDF_A × kDF_B, so kDF = √μ gives ressort's
// √(μ_A μ_B), and the floor's friction is divided by kDF (exact when the bodies share μ).
TEST(BulletBodies, FrictionIsCombinedByTheGeometricMean) {
  const Collider floor{Plane{}, Surface{0.4, 0.4, 0.0}, Vector3d::Zero()};
  BodyDef lower = test::jelly_cube_def(3, 0.2, {-0.1, 0.0, -0.1});
  BodyDef upper = test::jelly_cube_def(3, 0.2, {-0.1, 0.3, -0.1});
  for (BodyDef* d : {&lower, &upper}) {
    d->collision.with_bodies = true;
    d->collision.surface = {0.5, 0.5, 0.0};
  }
  scene::Scene s = scene_of({lower, upper}, Vector3d(0, -9.81, 0), {floor});
  BulletMapping m = plan_bullet_mapping(s, 1e-3, BulletMode::deformable_implicit);
  ASSERT_EQ(m.bodies.size(), 2u);
  for (const BulletBodyPlan& p : m.bodies) {
    EXPECT_DOUBLE_EQ(p.friction, std::sqrt(0.5));
    EXPECT_DOUBLE_EQ(p.friction * p.friction, 0.5);     // the pair: √(μ_A μ_B) = 0.5
    EXPECT_DOUBLE_EQ(p.friction * m.friction[0], 0.4);  // with the floor: its μ
    EXPECT_EQ(p.margin, 0.5 * 0.005);                   // half the thickness
    EXPECT_EQ(p.faces.size(), lower.triangles.size());  // its own triangles
  }
  EXPECT_FALSE(mentions(m.limitations, "collider 0: μ"));
  // Different μ: the pair is still exact, the floor cannot be for both, and it is said.
  s.bodies[1].own.collision.surface = {0.2, 0.1, 0.3};
  m = plan_bullet_mapping(s, 1e-3, BulletMode::deformable_implicit);
  EXPECT_DOUBLE_EQ(m.bodies[0].friction * m.bodies[1].friction, std::sqrt(0.5 * 0.1));
  EXPECT_TRUE(mentions(m.limitations, "collider 0: μ = 0.4, but with body"));
  EXPECT_TRUE(mentions(m.limitations, "μs = 0.2 ≠ μd = 0.1"));
  EXPECT_TRUE(mentions(m.limitations, "restitution e = 0.3"));
  // Filters: ressort keeps them apart, Bullet cannot.
  s.bodies[1].own.collision.group = 2;
  s.bodies[0].own.collision.mask = 1;
  m = plan_bullet_mapping(s, 1e-3, BulletMode::deformable_implicit);
  EXPECT_TRUE(mentions(m.limitations, "their collision filters"));
  // The classic world: max(kDF_A, kDF_B), no self-collision.
  s.bodies[0].own.collision.self = true;
  m = plan_bullet_mapping(s, 1e-3, BulletMode::classic);
  EXPECT_DOUBLE_EQ(m.bodies[0].friction, 0.5);
  EXPECT_FALSE(m.bodies[0].self);
  EXPECT_TRUE(mentions(m.limitations, "self-collision: none in the classic world"));
}

struct Stack {
  double upper_centre = 0.0;   ///< the upper cube's mean height at the end, m
  double lower_top = 0.0;      ///< the lower cube's highest node at the end, m
  double shift = 0.0;          ///< horizontal distance between the cubes' centres at the end, m
  std::int64_t max_pairs = 0;  ///< most intersecting triangle pairs at a checked step
  std::int64_t contacts = 0;   ///< most body contacts Bullet found in one step
};

/// The stack of body_contact_test.cpp (two 1 kg cubes of side 0.2 m, the upper dropped from
/// 6 cm above the lower, on a floor), in Bullet's `mode` for 1 s with contact on or off.
Stack drop_cube_on_cube(BulletMode mode, bool contact) {
  const Collider floor{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()};
  BodyDef lower = test::jelly_cube_def(3, 0.2, {-0.1, 0.0, -0.1}, 1.0, 2000.0, 5.0);
  BodyDef upper = test::jelly_cube_def(3, 0.2, {-0.05, 0.26, -0.08}, 1.0, 2000.0, 5.0);
  for (BodyDef* d : {&lower, &upper}) {
    d->collision.with_bodies = contact;
    d->collision.thickness = 0.005;
    d->collision.surface = {0.5, 0.4, 0.0};
  }
  const double h = 5e-4;
  const scene::Scene s = scene_of({lower, upper}, Vector3d(0, -9.81, 0), {floor}, h);
  BulletNetwork net(s, h, mode);
  Stack r;
  for (int k = 1; k <= 2000; ++k) {
    net.step();
    r.contacts = std::max(r.contacts, net.body_contacts());
    if (k % 20 == 0) r.max_pairs = std::max(r.max_pairs, intersections(s, net.state().x));
  }
  const int n = lower.size();
  r.lower_top = net.state().x.row(1).head(n).maxCoeff();
  r.upper_centre = net.state().x.row(1).tail(n).mean();
  const Vector3d d =
      net.state().x.rightCols(n).rowwise().mean() - net.state().x.leftCols(n).rowwise().mean();
  r.shift = std::hypot(d.x(), d.z());
  return r;
}

// Two bodies collide in the deformable world: with VF_DD on both, the dropped cube comes to rest
// on the lower one (its centre about half its side plus the two half-thicknesses above the
// lower's top) without a pair of their triangles intersecting at any checked step; with contact
// off it falls through to the floor. The classic world (VF_SS, position corrections, links of an
// uncalibrated kLST, so a mushy cube) has the contact too, but throws the upper cube off the
// lower one (0.65 m aside after 1 s). Measured (h = 0.5 ms, 1 s): the printed lines,
// compare/README.md §15.
TEST(BulletBodies, ACubeDroppedOnACubeStaysAboveItOnlyWithContact) {
  for (BulletMode mode : all_bullet_modes()) {
    const Stack on = drop_cube_on_cube(mode, true), off = drop_cube_on_cube(mode, false);
    std::printf(
        "[ measured ] %s: contact on: upper centre %.4f m (%.4f m aside), lower top %.4f m, "
        "%lld contacts, %lld intersecting pairs at most; off: upper centre %.4f m, %lld pairs at "
        "most\n",
        std::string(bullet_mode_name(mode)).c_str(), on.upper_centre, on.shift, on.lower_top,
        static_cast<long long>(on.contacts), static_cast<long long>(on.max_pairs), off.upper_centre,
        static_cast<long long>(off.max_pairs));
    EXPECT_GT(on.contacts, 0) << bullet_mode_name(mode);
    EXPECT_EQ(on.max_pairs, 0) << bullet_mode_name(mode);
    EXPECT_EQ(off.contacts, 0);
    EXPECT_LT(off.upper_centre, 0.15) << bullet_mode_name(mode);  // through, onto the floor
    EXPECT_GT(off.max_pairs, 0);
    if (mode == BulletMode::classic) continue;
    EXPECT_GT(on.upper_centre, on.lower_top + 0.1) << bullet_mode_name(mode);
    EXPECT_LT(on.upper_centre, on.lower_top + 0.11) << bullet_mode_name(mode);
  }
}

struct Fold {
  std::int64_t max_pairs = 0;      ///< most intersecting triangle pairs at a checked step
  std::int64_t crossed = 0;        ///< checked steps with at least one pair
  std::int64_t checked = 0;        ///< steps checked
  std::int64_t max_contacts = 0;   ///< most self contacts Bullet found in one step
  std::int64_t contact_steps = 0;  ///< steps with at least one
};

/// A 24×24 cloth of 1 m (0.1 kg, k = 500 N/m, thickness 5 mm, μ = 0.6) dropped 2 cm onto a rod
/// of radius 1 cm along z (a capsule, μ = 0.6) with a column of nodes over it: its halves fall on
/// both sides and swing into each other under the rod. 0.6 s in the deformable explicit world at
/// h = 0.2 ms (stable for this cloth; the implicit world blows up when the cloth lands on the rod,
/// with or without contact between bodies, compare/README.md §15), with self-collision on or
/// off; the cloth's triangles are checked every 5 steps.
Fold drape_over_rod(bool self) {
  const Collider rod{Capsule{Vector3d(0, 0.5, -0.8), Vector3d(0, 0.5, 0.8), 0.01},
                     Surface{0.6, 0.6, 0.0}, Vector3d::Zero()};
  const int n = 24;
  BodyDef cloth = test::cloth_def(n, 1.0, 0.53, 500.0, 0.05, 0.5 / (n - 1));
  cloth.collision.self = self;
  cloth.collision.thickness = 0.005;
  cloth.collision.surface = {0.6, 0.6, 0.0};
  const double h = 2e-4;
  const scene::Scene s = scene_of({cloth}, Vector3d(0, -9.81, 0), {rod}, h);
  BulletNetwork net(s, h, BulletMode::deformable_explicit);
  Fold r;
  for (int k = 1; k <= 3000; ++k) {
    net.step();
    r.max_contacts = std::max(r.max_contacts, net.body_contacts());
    r.contact_steps += net.body_contacts() > 0 ? 1 : 0;
    if (k % 5 != 0) continue;
    const std::int64_t pairs = intersections(s, net.state().x);
    r.max_pairs = std::max(r.max_pairs, pairs);
    r.crossed += pairs > 0 ? 1 : 0;
    ++r.checked;
  }
  return r;
}

// Self-collision in the deformable world (VF_DD with setSelfCollision(true), faces and their
// tree): the cloth hung over a rod folds with its halves against each other. Without it they
// pass through each other; with it no pair of its triangles was found intersecting at any
// checked step (Bullet guarantees nothing of the kind: its self contacts are node–face only,
// found within 2 × margin at the start of the step, compare/README.md §15).
TEST(BulletBodies, ASelfCollidingClothFoldsOverARodWithoutCrossingItself) {
  const Fold on = drape_over_rod(true), off = drape_over_rod(false);
  std::printf(
      "[ measured ] self-collision on: %lld intersecting pairs at most, %lld of %lld checked "
      "steps with any, %lld contacts at most, in %lld steps; off: %lld pairs at most, %lld of "
      "%lld steps\n",
      static_cast<long long>(on.max_pairs), static_cast<long long>(on.crossed),
      static_cast<long long>(on.checked), static_cast<long long>(on.max_contacts),
      static_cast<long long>(on.contact_steps), static_cast<long long>(off.max_pairs),
      static_cast<long long>(off.crossed), static_cast<long long>(off.checked));
  EXPECT_GT(on.contact_steps, 0);
  EXPECT_EQ(on.max_pairs, 0);
  EXPECT_EQ(off.max_contacts, 0);
  EXPECT_GT(off.max_pairs, 10);
}

// Bullet answers a node–face contact by changing the face's nodes' velocities with the node's
// inverse mass (btSoftBody::applyRepulsionForce), not their own: momentum is kept only between
// equal masses. A 1 kg cube at 2 m/s into a free 0.1 kg cloth (no gravity) bounces back off it,
// where ressort's contact carries the cloth along at the common speed with momentum exact.
TEST(BulletBodies, ContactsBetweenBodiesDoNotConserveMomentum) {
  BodyDef cloth = test::cloth_def(16, 1.0, 0.0, 500.0, 0.05);
  for (int i = 0; i < cloth.size(); ++i) {  // stand it up in the plane z = 0
    const Vector3d p = cloth.positions.col(i);
    cloth.positions.col(i) = Vector3d(p.x(), p.z(), p.y());
  }
  BodyDef jelly = test::jelly_cube_def(3, 0.2, {-0.1, -0.1, 0.02}, 1.0);
  jelly.velocities = Eigen::Matrix3Xd::Zero(3, jelly.size());
  jelly.velocities.row(2).setConstant(-2.0);
  for (BodyDef* d : {&cloth, &jelly}) {
    d->collision.with_bodies = true;
    d->collision.thickness = 0.005;
  }
  const double h = 1e-4;
  const scene::Scene s = scene_of({cloth, jelly}, Vector3d::Zero(), {}, h);
  for (BulletMode mode : {BulletMode::deformable_implicit, BulletMode::deformable_explicit}) {
    BulletNetwork net(s, h, mode);
    const auto momentum = [&] { return (net.state().v * s.model.mass).eval(); };
    const Vector3d p0 = momentum();
    std::int64_t contacts = 0;
    for (int k = 0; k < 1000; ++k) {
      net.step();
      contacts += net.body_contacts();
    }
    const Vector3d p1 = momentum();
    std::printf("[ measured ] %s: momentum along z %.4f -> %.4f kg·m/s, %lld contacts\n",
                std::string(bullet_mode_name(mode)).c_str(), p0.z(), p1.z(),
                static_cast<long long>(contacts));
    EXPECT_GT(contacts, 0);
    EXPECT_GT(p1.z(), 0.0) << bullet_mode_name(mode);  // the cube came back: not −2
  }
}

// Bullet shuffles the contacts of each step with a generator global to the process (btSoftBody.h:
// `static unsigned long seed`, advanced by applyRepulsionForce and never reset), so the same
// scene run twice in one process gives two trajectories once bodies touch.
TEST(BulletBodies, RunsWithBodyContactsDependOnTheRunsBefore) {
  const Collider floor{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()};
  BodyDef lower = test::jelly_cube_def(3, 0.2, {-0.1, 0.0, -0.1}, 1.0, 2000.0, 5.0);
  BodyDef upper = test::jelly_cube_def(3, 0.2, {-0.05, 0.26, -0.08}, 1.0, 2000.0, 5.0);
  for (BodyDef* d : {&lower, &upper}) d->collision.with_bodies = true;
  const scene::Scene s = scene_of({lower, upper}, Vector3d(0, -9.81, 0), {floor}, 5e-4);
  std::vector<Eigen::Matrix3Xd> ends;
  for (int run = 0; run < 2; ++run) {
    BulletNetwork net(s, 5e-4, BulletMode::deformable_implicit);
    for (int k = 0; k < 1000; ++k) net.step();
    ends.push_back(net.state().x);
  }
  const double gap = (ends[1] - ends[0]).cwiseAbs().maxCoeff();
  std::printf("[ measured ] the same run twice: %.3g m apart after 0.5 s\n", gap);
  EXPECT_GT(gap, 0.0);
}

}  // namespace
}  // namespace ressort::compare
