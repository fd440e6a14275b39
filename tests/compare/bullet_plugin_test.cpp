// The Ressort soft-body solver plugin inside Bullet (compare/README.md §16, issue 14): the same
// cloth stepped by the plugin in a btSoftRigidDynamicsWorld and by ressort::World alone, a box
// resting on a trampoline, a sphere rolling across a cloth draped on a floor, bodies added and
// removed while the world runs, two runs of two cloths under one box.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <BulletSoftBody/btSoftBodyHelpers.h>

#include "plugin_scene.hpp"
#include "ressort/bullet/soft_body_solver.hpp"
#include "ressort/ressort.hpp"

namespace {

using namespace ressort;
using Eigen::Vector3d;

// h = 1/1024 s: btSoftRigidDynamicsWorld hands btSoftBodySolver::predictMotion a float(timeStep)
// (compare/README.md §16.4), so the plugin's step is Bullet's rounded to float; 1/1024 is exact in
// float, and the plugin's step is then bit for bit the reference's.
constexpr double kStep = 1.0 / 1024.0;
const btVector3 kGravity(0, -9.81, 0);

double diagonal(const Eigen::Matrix3Xd& x) {
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

Eigen::Matrix3Xd nodes(const btSoftBody& soft) {
  Eigen::Matrix3Xd x(3, soft.m_nodes.size());
  for (int i = 0; i < soft.m_nodes.size(); ++i)
    x.col(i) = Vector3d(soft.m_nodes[i].m_x.x(), soft.m_nodes[i].m_x.y(), soft.m_nodes[i].m_x.z());
  return x;
}

// 1. An 8×8 cloth of 1 m pinned at two corners, swinging under gravity for 0.5 s without any
// rigid body or collider, with every integrator: the plugin's nodes (m_x, read from the
// btSoftBody as a renderer would) against ressort::World stepping the same definition. Node
// masses of 1/64 kg are powers of two, so 1/m_im gives back the mass exactly, and rest lengths
// are written into m_rl (plugin_scene.hpp): the runs then take the same arithmetic, and the
// bound 1e-12 of the cloth's size (the issue's) leaves room only for round-off. k = 10 N/m keeps
// explicit Euler, whose energy grows by (1 + (hω)²) per step, within its guard for 512 steps.
TEST(BulletPlugin, ClothMatchesRessortAloneForEveryIntegrator) {
  const BodyDef cloth = test::grid_cloth(8, 1.0, 1.0, 1.0 / 64.0, 10.0, 0.01, {0, 7});
  for (const Integrator integrator : all_integrators()) {
    SCOPED_TRACE(std::string(integrator_name(integrator)));
    bullet::SolverSettings settings;
    settings.integrator = integrator;
    settings.policy = BlowUpPolicy::refuse;
    settings.links = {10.0, 0.01};
    bullet::SoftBodySolver plugin(settings);
    test::BulletWorld bullet(&plugin, kGravity);
    btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));

    WorldSettings reference;
    reference.integrator = integrator;
    reference.dt = kStep;
    World alone(reference, Vector3d(0, -9.81, 0));
    const BodyId body = alone.add_body(cloth);
    const double size = diagonal(cloth.positions);
    double worst = 0.0;
    for (int step = 1; step <= 512; ++step) {
      bullet.world->stepSimulation(kStep,
                                   0);  // exactly one step of kStep (compare/README.md §3.14)
      alone.step();
      const Eigen::Matrix3Xd d = nodes(*soft) - alone.state(body).x;
      worst = std::max(worst, std::sqrt(d.colwise().squaredNorm().mean()) / size);
    }
    EXPECT_TRUE(plugin.status(soft).ok()) << plugin.status(soft).message();
    EXPECT_TRUE(alone.status().ok()) << alone.status().message();
    // The cloth moved: a run that did not step would agree as well.
    EXPECT_GT((alone.state(body).x - cloth.positions).norm(), 0.1);
    EXPECT_LE(worst, 1e-12);
    std::printf("%-20s max RMS distance / size %.3g\n",
                std::string(integrator_name(integrator)).c_str(), worst);
  }
}

// 1b. The same with Bullet's frame stepping: stepSimulation(1/64 s, 16, 1/1024 s) takes 16
// internal steps per frame (Bullet interpolates only rigid bodies' motion states between them;
// the nodes are the last internal step's), so after 32 frames the cloth is where 512 steps of
// ressort::World put it, bit for bit with implicit Euler and rk4 (bound 1e-12 of the size).
TEST(BulletPlugin, FrameSubstepsAreInternalSteps) {
  const BodyDef cloth = test::grid_cloth(8, 1.0, 1.0, 1.0 / 64.0, 10.0, 0.01, {0, 7});
  for (const Integrator integrator : {Integrator::rk4, Integrator::implicit_euler}) {
    bullet::SolverSettings settings;
    settings.integrator = integrator;
    settings.links = {10.0, 0.01};
    bullet::SoftBodySolver plugin(settings);
    test::BulletWorld bullet(&plugin, kGravity);
    btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));
    WorldSettings reference;
    reference.integrator = integrator;
    reference.dt = kStep;
    World alone(reference, Vector3d(0, -9.81, 0));
    const BodyId body = alone.add_body(cloth);
    for (int frame = 0; frame < 32; ++frame) {
      EXPECT_EQ(bullet.world->stepSimulation(16 * kStep, 16, kStep), 16);
      for (int k = 0; k < 16; ++k) alone.step();
    }
    const Eigen::Matrix3Xd d = nodes(*soft) - alone.state(body).x;
    EXPECT_LE(std::sqrt(d.colwise().squaredNorm().mean()) / diagonal(cloth.positions), 1e-12);
    EXPECT_EQ(plugin.world(soft).step_count(), 512);
  }
}

// 2. A 0.2 m, 1 kg box dropped from 2 cm onto a 15×15 trampoline of 1 m (0.225 kg, k = 5000 N/m,
// c = 0.5 N·s/m) pinned at its four corners, stepped with implicit Euler for 3 s.
TEST(BulletPlugin, BoxRestsOnATrampolineWithRessortsSag) {
  const int n = 15;
  const double node_mass = 0.001, k = 5000.0, c = 0.5, drag = 0.2, half = 0.1, box_mass = 1.0;
  const BodyDef cloth =
      test::grid_cloth(n, 1.0, 0.0, node_mass, k, c, {0, n - 1, n * (n - 1), n * n - 1});
  bullet::SolverSettings settings;
  settings.integrator = Integrator::implicit_euler;
  settings.links = {k, c};
  settings.drag = drag;
  bullet::SoftBodySolver plugin(settings);
  test::BulletWorld bullet(&plugin, kGravity, 0.005);
  const double margin = 0.005;
  btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, margin));
  btRigidBody* box = bullet.add_rigid(std::make_unique<btBoxShape>(btVector3(half, half, half)),
                                      box_mass, btVector3(0, half + margin + 0.02, 0), 0.5);

  const int steps = 4 * 1024, averaged = 256;
  Eigen::Matrix3Xd mean_force = Eigen::Matrix3Xd::Zero(3, cloth.size());
  int inside = 0;
  double deepest = 0.0;
  btVector3 rest_start(0, 0, 0);
  for (int step = 1; step <= steps; ++step) {
    bullet.world->stepSimulation(kStep, 0);
    bullet.world->getWorldInfo().m_sparsesdf.GarbageCollect();
    if (step == steps - averaged) rest_start = box->getCenterOfMassPosition();
    if (step > steps - averaged) mean_force += plugin.contact_forces(soft) / averaged;
    // No node inside the box (its own geometry, not Bullet's distance field): a node's position
    // in the box's frame must lie outside the 0.2 m cube, to 0.1 mm.
    const btTransform& pose = box->getWorldTransform();
    for (int i = 0; i < soft->m_nodes.size(); ++i) {
      const btVector3 p = pose.invXform(soft->m_nodes[i].m_x);
      const double d =
          std::min({half - std::abs(p.x()), half - std::abs(p.y()), half - std::abs(p.z())});
      deepest = std::max(deepest, d);
      if (d > 1e-4) ++inside;
    }
  }
  const double weight = box_mass * 9.81;
  const Vector3d support = mean_force.rowwise().sum();
  const Eigen::Matrix3Xd x = nodes(*soft);
  std::printf("box y %.6f v %.3g, support %.6f N (weight %.6f), contacts %d, lowest node %.6f\n",
              box->getCenterOfMassPosition().y(), box->getLinearVelocity().length(), -support.y(),
              weight, plugin.contact_count(soft), x.row(1).minCoeff());

  // Ressort alone, same cloth, loaded at the contact nodes by the plugin's mean contact forces
  // (reversed: what the box pushes on them), to equilibrium.
  BodyDef loaded = cloth;
  loaded.viscous_drag = drag;
  for (int i = 0; i < cloth.size(); ++i)
    if (mean_force.col(i).norm() > 0) loaded.constant_forces.push_back({i, mean_force.col(i)});
  WorldSettings reference;
  reference.integrator = Integrator::implicit_euler;
  reference.dt = kStep;
  World alone(reference, Vector3d(0, -9.81, 0));
  const BodyId body = alone.add_body(loaded);
  for (int step = 0; step < steps; ++step) alone.step();
  const double sag = -x.row(1).minCoeff(), sag_alone = -alone.state(body).x.row(1).minCoeff();
  std::printf("alone: %s\n", alone.status().message().c_str());
  std::printf("sag plugin %.6f m, alone %.6f m, error %.3g%%, residual %.3g\n", sag, sag_alone,
              100 * std::abs(sag - sag_alone) / sag_alone, alone.residual().force);
  std::printf("deepest node inside the box %.3g m\n", deepest);
  // Tolerances: the 2% for the sag and the support; the box's drift over the averaging
  // window (0.25 s) below 10 µm, i.e. at rest (its velocity right after the contact solve is
  // the g·h it loses to gravity in the next step, compare/README.md §16.3, so its position, not
  // its velocity, is what shows rest); and no node inside the box by more than 0.1 mm.
  EXPECT_TRUE(plugin.status(soft).ok()) << plugin.status(soft).message();
  EXPECT_TRUE(alone.status().ok()) << alone.status().message();
  EXPECT_LT((box->getCenterOfMassPosition() - rest_start).length(), 1e-5);
  EXPECT_NEAR(-support.y(), weight, 0.02 * weight);
  // The box loads the trampoline: it sags well below its own-weight sag (Ressort alone, unloaded).
  BodyDef unloaded = cloth;
  unloaded.viscous_drag = drag;
  World bare(reference, Vector3d(0, -9.81, 0));
  const BodyId bare_body = bare.add_body(unloaded);
  for (int step = 0; step < steps; ++step) bare.step();
  const double own_sag = -bare.state(bare_body).x.row(1).minCoeff();
  std::printf("own-weight sag %.6f m\n", own_sag);
  EXPECT_GT(sag, own_sag + 0.01);
  EXPECT_NEAR(sag, sag_alone, 0.02 * sag_alone);
  EXPECT_EQ(inside, 0);
}

// The sphere's mechanical energy: translation, rotation and gravity (zero at the origin, as
// ressort's), J.
double rigid_energy(const btRigidBody& body, const btVector3& g) {
  const btVector3 v = body.getLinearVelocity(), w = body.getAngularVelocity();
  const btVector3 Iw = body.getInvInertiaTensorWorld().inverse() * w;
  return 0.5 * v.length2() / body.getInvMass() + 0.5 * w.dot(Iw) -
         g.dot(body.getCenterOfMassPosition()) / body.getInvMass();
}

// What a run of the draped-cloth test below measured.
struct DrapedRoll {
  int steps = 0, finite = 0, touching = 0;
  double start = 0, highest = 0, rise = 0, end = 0;  // J
  double deepest = -1e9;  // largest depth of a node inside the sphere, m (< 0: none inside)
  double widest =
      -1e9;  // largest gap between the sphere and the band while rolling, m (≤ 0: in it)
  double above = 1e9;      // smallest height of the sphere's bottom over the nodes under it, m
  double floor_gap = 1e9;  // smallest height of the sphere's bottom over the floor, m
  double x = 0;            // the sphere's final x, m
};

// A 0.5 kg sphere of radius 0.15 m on a 1 m cloth lying free on a static floor (a box whose top
// face is y = 0): 32×32 nodes of 0.5 g (a = 3.2 cm), k = 2000 N/m, c = 0.2 N·s/m, drag
// 0.005 N·s/m, margin 5 mm, the nodes starting on the floor's band (y = margin), μ = 0.5
// everywhere, implicit Euler. The sphere is put down at x = −0.25 m and settled for 0.25 s (its
// motion damped by Bullet's rigid damping meanwhile), then rolled at 0.5 m/s in +x for `steps`
// steps, watched at every step.
DrapedRoll roll_on_a_draped_cloth(int contact_iterations, int steps) {
  const int n = 32;
  const double margin = 0.005, radius = 0.15, mass = 0.5, speed = 0.5;
  const BodyDef cloth = test::grid_cloth(n, 1.0, margin, 0.0005, 2000.0, 0.2, {});
  bullet::SolverSettings settings;
  settings.integrator = Integrator::implicit_euler;
  settings.links = {2000.0, 0.2};
  settings.drag = 0.005;
  settings.contact_iterations = contact_iterations;
  bullet::SoftBodySolver plugin(settings);
  test::BulletWorld bullet(&plugin, kGravity, 0.005);
  btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, margin));
  soft->m_cfg.kDF = 1.0;  // μ = kDF × the rigid body's friction (compare/README.md §16.3)
  bullet.add_rigid(std::make_unique<btBoxShape>(btVector3(2, 0.5, 2)), 0, btVector3(0, -0.5, 0),
                   0.5);
  btRigidBody* ball = bullet.add_rigid(std::make_unique<btSphereShape>(radius), mass,
                                       btVector3(-0.25, radius + 3 * margin, 0), 0.5);
  DrapedRoll run;
  const auto step = [&] {
    bullet.world->stepSimulation(kStep, 0);
    bullet.world->getWorldInfo().m_sparsesdf.GarbageCollect();
    const Eigen::Matrix3Xd x = nodes(*soft);
    const btVector3 p = ball->getCenterOfMassPosition();
    const Vector3d centre(p.x(), p.y(), p.z());
    double nearest = 1e9, under = -1e9;
    for (int i = 0; i < x.cols(); ++i) {
      const Vector3d d = x.col(i) - centre;
      nearest = std::min(nearest, d.norm());
      if (std::hypot(d.x(), d.z()) < 0.25 * radius) under = std::max(under, x(1, i));
    }
    run.deepest = std::max(run.deepest, radius - nearest);
    run.widest = std::max(run.widest, nearest - radius - margin);
    run.above = std::min(run.above, p.y() - radius - under);
    run.floor_gap = std::min(run.floor_gap, p.y() - radius);
    return x.allFinite() && std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
  };
  ball->setDamping(0.99, 0.99);
  for (int s = 0; s < 256; ++s) step();
  ball->setDamping(0, 0);
  ball->setLinearVelocity(btVector3(speed, 0, 0));
  ball->setAngularVelocity(btVector3(0, 0, -speed / radius));  // rolling without slipping
  const auto total = [&] {
    return plugin.world(soft).energy().total() + rigid_energy(*ball, kGravity);
  };
  step();
  run.widest = -1e9;  // in contact from here on (put down from 1 cm above the band)
  run.start = run.highest = total();
  double lowest = run.start;
  run.steps = steps;
  for (int s = 1; s <= steps; ++s) {
    run.finite += step();
    bool ball_contact = false;
    for (int c = 0; c < soft->m_rcontacts.size(); ++c)
      ball_contact = ball_contact || soft->m_rcontacts[c].m_cti.m_colObj == ball;
    run.touching += ball_contact;
    const double e = total();
    lowest = std::min(lowest, e);
    run.rise = std::max(run.rise, e - lowest);  // growth since the lowest energy so far
    run.highest = std::max(run.highest, e);
  }
  run.end = total();
  run.x = ball->getCenterOfMassPosition().x();
  return run;
}

// 3. The sphere rolling across a draped cloth (roll_on_a_draped_cloth, 1 s), with the
// default 8 contact sweeps. The cloth lies between a heavy dynamic body and a static one, the
// case the shock propagation of compare/README.md §16.3 is for: without it the sphere (1000
// times a node's mass) pressed its nodes into the floor's band and sank to 1.7 mm over the
// floor; 512 sweeps were needed for the height this run gets with 8 (§16.6). Checked at every
// step and why the bounds are what they are:
// - both finite;
// - in contact: the sphere never more than 0.1 mm outside the band of the nearest node
//   (measured 0.03 mm: it hops over the rows of nodes, since resting between four of them it
//   sinks r − √(r² − a²/2) = 1.7 mm into their band and rolling over a row lifts it by that),
//   and among Bullet's contacts at 99% of the steps (measured 1018 of 1024; 630 without shock
//   propagation);
// - never through the cloth: no node inside the sphere (0.1 mm allowed; measured: the nearest
//   4.8 mm outside), its bottom above the nodes under it (within r/4 of its centre; measured
//   3.2 mm), and above the floor by at least 7.5 mm: the nodes rest at the band's 5 mm, the
//   sphere a band higher less the 1.7 mm sink (8.3 mm; measured 8.2 mm);
// - no growth of the total mechanical energy (cloth, the sphere's translation, rotation and
//   gravity) over its value at the start nor at any time over its lowest value so far, by more
//   than 1 mJ (0.1% of the run's 0.89 J): the contacts are inelastic and the cloth damped, so it
//   may only fall; what can give some back is the rigid body's symplectic Euler, whose discrete
//   energy oscillates by up to M |g| h |v| per step (2.4 mJ at |v| = 0.5 m/s, less for the small
//   vertical speeds of the hops). Measured: no rise over the start, 0.23 mJ over the lowest.
TEST(BulletPlugin, SphereRollsAcrossADrapedCloth) {
  const DrapedRoll r = roll_on_a_draped_cloth(8, 1024);
  std::printf(
      "start %.6f J, highest %.6f J, largest rise %.3g J, end %.6f J; ball at x %.4f; touching "
      "%d of %d steps, widest gap %.3g m; deepest node inside %.3g m; bottom over the nodes "
      "under it %.4f m, over the floor %.4f m\n",
      r.start, r.highest, r.rise, r.end, r.x, r.touching, r.steps, r.widest, r.deepest, r.above,
      r.floor_gap);
  EXPECT_EQ(r.finite, r.steps);
  EXPECT_LE(r.widest, 1e-4);
  EXPECT_GE(r.touching, 0.99 * r.steps);
  EXPECT_LE(r.deepest, 1e-4);
  EXPECT_GT(r.above, 0.0);
  EXPECT_GE(r.floor_gap, 7.5e-3);
  EXPECT_LE(r.highest, r.start + 1e-3);
  EXPECT_LE(r.rise, 1e-3);
  EXPECT_LT(r.end, r.start);
  EXPECT_GT(r.x, 0.0);  // it rolled across, from x = −0.25 m
}

// 4. Bodies added and removed while the world runs are picked up at the next step; a body's own
// inputs (btSoftBody::addForce, a node moved by the program) reach the Ressort state; per-link
// materials take effect.
TEST(BulletPlugin, FollowsBodiesAndInputsWhileTheWorldRuns) {
  const BodyDef cloth = test::grid_cloth(4, 1.0, 1.0, 1.0 / 16.0, 100.0, 0.1, {0, 3});
  bullet::SoftBodySolver plugin;
  test::BulletWorld bullet(&plugin, kGravity);
  btSoftBody* first = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));
  bullet.world->stepSimulation(kStep, 0);
  ASSERT_TRUE(plugin.contains(first));
  EXPECT_EQ(plugin.world(first).model().size(), 16);
  EXPECT_EQ(plugin.world(first).model().springs.size(), cloth.springs.size());
  EXPECT_EQ(plugin.world(first).triangles(plugin.world(first).bodies().front()).size(), 18u);

  btSoftBody* second = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));
  EXPECT_FALSE(plugin.contains(second));
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_TRUE(plugin.contains(second));
  // The first body stepped twice, the second once: the worlds are the bodies' own.
  EXPECT_EQ(plugin.world(first).step_count(), 2);
  EXPECT_EQ(plugin.world(second).step_count(), 1);

  // A force (N) on a free node for one step: Δv = F h / m on top of gravity's.
  const Vector3d before = plugin.world(second).state().v.col(5);
  second->addForce(btVector3(1.0, 0, 0), 5);
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_NEAR(plugin.world(second).state().v(0, 5) - before.x(), 1.0 * kStep * 16.0, 1e-3);
  EXPECT_TRUE(second->m_nodes[5].m_f.isZero());

  // A node the program moves is where the next step starts from.
  second->m_nodes[10].m_x += btVector3(0, 0.1, 0);
  const double moved = second->m_nodes[10].m_x.y();
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_NEAR(second->m_nodes[10].m_x.y(), moved, 1e-3);

  // Per-link stiffness, N/m.
  plugin.set_link_material(second, 2, {300.0, 0.0});
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_EQ(plugin.world(second).model().springs[2].stiffness, 300.0);
  EXPECT_EQ(plugin.world(second).model().springs[3].stiffness, 1000.0);  // settings().links

  bullet.world->removeSoftBody(first);
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_FALSE(plugin.contains(first));
  EXPECT_TRUE(plugin.contains(second));
  EXPECT_THROW(plugin.world(first), std::out_of_range);
  bullet.world->addSoftBody(first);  // back in: mapped afresh from its nodes
  bullet.world->stepSimulation(kStep, 0);
  EXPECT_TRUE(plugin.contains(first));
  EXPECT_EQ(plugin.world(first).step_count(), 1);
}

// README.md ("Ressort inside Bullet") shows compare/examples/trampoline.cpp verbatim; the
// example itself is built and run by the test BulletPlugin.example.
TEST(BulletPlugin, ReadmeShowsTheExampleVerbatim) {
  const auto read = [](const std::string& path) {
    std::ifstream in(std::string(RESSORT_SOURCE_DIR) + "/" + path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string example = read("compare/examples/trampoline.cpp");
  ASSERT_FALSE(example.empty());
  EXPECT_NE(read("README.md").find("```cpp\n" + example + "```\n"), std::string::npos);
}

// 5. Coulomb friction against a static object: a small stiff cloth (4×4 nodes, 0.3 m, 16 × 10 g)
// lying on a static box tilted by α, μ = kDF × friction = 0.4 (arctan μ = 21.8°), 1 s from rest,
// semi-implicit Euler. 3° below arctan μ it sticks: displacement along the slope below 0.1 mm (a
// sliding cloth would move ½ g (sin α − μ cos α) t², 11 cm at 3° above). 3° above it slides with
// the acceleration g (sin α − μ cos α): distance within 5% of ½ a t² (the cloth starts at rest on
// the surface, so the only departure is the first steps' settling into the margin band).
TEST(BulletPlugin, ClothSticksOrSlidesOnAnInclineAsCoulombSays) {
  const double mu = 0.4, limit = std::atan(mu);
  for (const double alpha : {limit - 3.0 * M_PI / 180.0, limit + 3.0 * M_PI / 180.0}) {
    SCOPED_TRACE(alpha * 180.0 / M_PI);
    const double margin = 0.005;
    BodyDef cloth = test::grid_cloth(4, 0.3, 0.0, 0.01, 2000.0, 0.5, {});
    // Onto the incline: rotated by α about z, then lifted to the margin above the box's top face.
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(alpha, Vector3d::UnitZ()).toRotationMatrix();
    const Vector3d up = tilt * Vector3d::UnitY();
    for (int i = 0; i < cloth.size(); ++i)
      cloth.positions.col(i) = tilt * cloth.positions.col(i) + margin * up;
    bullet::SolverSettings settings;
    settings.links = {2000.0, 0.5};
    bullet::SoftBodySolver plugin(settings);
    test::BulletWorld bullet(&plugin, kGravity, 0.005);
    btSoftBody* soft =
        bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, margin));
    soft->m_cfg.kDF = 1.0;
    btRigidBody* slope = bullet.add_rigid(std::make_unique<btBoxShape>(btVector3(3, 0.5, 3)), 0,
                                          btVector3(0, 0, 0), mu);
    btTransform pose;
    pose.setIdentity();
    pose.setRotation(btQuaternion(btVector3(0, 0, 1), alpha));
    pose.setOrigin(btVector3(-0.5 * up.x(), -0.5 * up.y(), 0));  // top face through the origin
    slope->setWorldTransform(pose);
    const Vector3d down_slope = tilt * Vector3d(-1, 0, 0);  // x rotated: −x goes down for α > 0
    const Vector3d start = nodes(*soft).rowwise().mean();
    for (int step = 0; step < 1024; ++step) bullet.world->stepSimulation(kStep, 0);
    const double moved = (nodes(*soft).rowwise().mean() - start).dot(down_slope);
    const double expected =
        std::max(0.0, 0.5 * 9.81 * (std::sin(alpha) - mu * std::cos(alpha)));  // ½ a t², t = 1 s
    std::printf("alpha %.2f deg: moved %.6f m down the slope, Coulomb %.6f m\n",
                alpha * 180.0 / M_PI, moved, expected);
    EXPECT_TRUE(plugin.status(soft).ok());
    if (expected == 0.0)
      EXPECT_LT(std::abs(moved), 1e-4);
    else
      EXPECT_NEAR(moved, expected, 0.05 * expected);
  }
}

// One run of the determinism test below: two 8×8 trampolines of 0.5 m (1/64 kg nodes, pinned at
// their corners) side by side, 2 cm apart, and a 0.3 m, 0.5 kg box dropped across both, 0.25 s
// of semi-implicit Euler. The cloths are added to the world left then right in every run, but
// their btSoftBody objects are allocated so that the left one's address is below the right
// one's when `left_lower` is set and above it otherwise (allocations are retried, the rejected
// ones kept alive so that the allocator cannot hand the same addresses back). Returns every
// node's position, then the box's position and orientation, and the contacts of each cloth.
struct TwoClothRun {
  std::vector<double> state;
  int left_contacts = 0, right_contacts = 0;
  bool left_lower = false;
};

TwoClothRun two_cloths_under_a_box(bool left_lower) {
  const BodyDef centred = test::grid_cloth(8, 0.5, 0.0, 1.0 / 64.0, 500.0, 0.1, {0, 7, 56, 63});
  BodyDef left = centred, right = centred;
  left.positions.row(0).array() -= 0.26;
  right.positions.row(0).array() += 0.26;
  bullet::SolverSettings settings;
  settings.links = {500.0, 0.1};
  settings.drag = 0.05;
  bullet::SoftBodySolver plugin(settings);
  test::BulletWorld bullet(&plugin, kGravity, 0.005);
  btSoftBodyWorldInfo& info = bullet.world->getWorldInfo();
  std::vector<std::unique_ptr<btSoftBody>> rejected;
  std::unique_ptr<btSoftBody> a, b;
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (attempt % 2 == 0) {
      a = test::soft_body(info, left, 0.005);
      b = test::soft_body(info, right, 0.005);
    } else {
      b = test::soft_body(info, right, 0.005);
      a = test::soft_body(info, left, 0.005);
    }
    if ((a.get() < b.get()) == left_lower) break;
    rejected.push_back(std::move(a));
    rejected.push_back(std::move(b));
  }
  TwoClothRun run;
  run.left_lower = a.get() < b.get();
  btSoftBody* l = bullet.add_soft(std::move(a));
  btSoftBody* r = bullet.add_soft(std::move(b));
  btRigidBody* box = bullet.add_rigid(std::make_unique<btBoxShape>(btVector3(0.15, 0.15, 0.15)),
                                      0.5, btVector3(0, 0.15 + 0.005 + 0.01, 0), 0.5);
  for (int step = 0; step < 256; ++step) {
    bullet.world->stepSimulation(kStep, 0);
    info.m_sparsesdf.GarbageCollect();
  }
  for (const btSoftBody* soft : {l, r})
    for (int i = 0; i < soft->m_nodes.size(); ++i)
      for (int c = 0; c < 3; ++c) run.state.push_back(soft->m_nodes[i].m_x[c]);
  const btTransform& pose = box->getWorldTransform();
  for (int c = 0; c < 3; ++c) run.state.push_back(pose.getOrigin()[c]);
  for (int c = 0; c < 4; ++c) run.state.push_back(pose.getRotation()[c]);
  run.left_contacts = plugin.contact_count(l);
  run.right_contacts = plugin.contact_count(r);
  return run;
}

// 6. Determinism: the plugin steps and resolves its bodies in the order of the world's soft-body
// array (compare/README.md §16.1), not in the order of their addresses, which address-space
// randomization changes from one run of a program to the next. Two cloths under one rigid box
// are the case where that order shows: each cloth's contact impulses change the box's velocity
// that the other's contact solve then sees. Representative of two runs with different
// addresses: the two runs here give the cloths both address orders for the same world order, so
// a solver that went by address would resolve the two cloths in opposite orders (measured with
// the former std::map order: the runs differ). The box must rest on both cloths, else the order
// would not matter; the results must be equal bit for bit.
TEST(BulletPlugin, TwoClothsUnderOneBoxStepTheSameWhateverTheirAddresses) {
  const TwoClothRun first = two_cloths_under_a_box(true);
  const TwoClothRun second = two_cloths_under_a_box(false);
  ASSERT_TRUE(first.left_lower);
  ASSERT_FALSE(second.left_lower);
  EXPECT_GT(first.left_contacts, 0);
  EXPECT_GT(first.right_contacts, 0);
  ASSERT_EQ(first.state.size(), second.state.size());
  int differing = 0;
  for (std::size_t i = 0; i < first.state.size(); ++i)
    differing += first.state[i] != second.state[i];
  std::printf("contacts left %d right %d; coordinates differing between the runs: %d of %zu\n",
              first.left_contacts, first.right_contacts, differing, first.state.size());
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(first.state, second.state);
}

// Records the lines Bullet's debug drawing asks for.
struct LineRecorder : btIDebugDraw {
  std::vector<btVector3> ends;
  void drawLine(const btVector3& from, const btVector3& to, const btVector3&) override {
    ends.push_back(from);
    ends.push_back(to);
  }
  void drawContactPoint(const btVector3&, const btVector3&, btScalar, int,
                        const btVector3&) override {}
  void reportErrorWarning(const char*) override {}
  void draw3dText(const btVector3&, const char*) override {}
  void setDebugMode(int) override {}
  int getDebugMode() const override { return DBG_DrawWireframe; }
};

// 7. Bullet's own drawing of a soft body (btSoftBodyHelpers::Draw, what the debug drawer of
// btSoftRigidDynamicsWorld calls) draws the stepped cloth: every link it draws joins two nodes'
// positions as Ressort stepped them, and the node normals m_n are the unit normals of the faces
// around them.
TEST(BulletPlugin, BulletsDebugDrawingShowsTheSteppedCloth) {
  const BodyDef cloth = test::grid_cloth(6, 1.0, 1.0, 1.0 / 36.0, 50.0, 0.05, {0, 5});
  bullet::SoftBodySolver plugin;
  test::BulletWorld bullet(&plugin, kGravity);
  btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));
  for (int step = 0; step < 256; ++step) bullet.world->stepSimulation(kStep, 0);
  LineRecorder drawer;
  btSoftBodyHelpers::Draw(soft, &drawer, fDrawFlags::Links);
  ASSERT_EQ(drawer.ends.size(), 2 * cloth.springs.size());
  const Eigen::Matrix3Xd& x = plugin.world(soft).state().x;
  EXPECT_GT((x - cloth.positions).norm(), 0.1);  // it swung
  for (std::size_t l = 0; l < cloth.springs.size(); ++l) {
    const btVector3& a = drawer.ends[2 * l];
    const btVector3& b = drawer.ends[2 * l + 1];
    EXPECT_EQ(Vector3d(a.x(), a.y(), a.z()), Vector3d(x.col(cloth.springs[l].i)));
    EXPECT_EQ(Vector3d(b.x(), b.y(), b.z()), Vector3d(x.col(cloth.springs[l].j)));
  }
  // Normals: unit, and along Ressort's own surface normals (both area-weighted sums of the
  // adjacent faces' normals; Ressort's come as floats, so 1e-7 apart at best).
  std::vector<float> normals(3 * static_cast<std::size_t>(cloth.size()));
  plugin.world(soft).surface_normals(plugin.world(soft).bodies().front(), normals);
  for (int i = 0; i < cloth.size(); ++i) {
    const btVector3& n = soft->m_nodes[i].m_n;
    EXPECT_NEAR(n.length(), 1.0, 1e-12);
    const Vector3d ours(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    EXPECT_GT(Vector3d(n.x(), n.y(), n.z()).dot(ours), 0.999);
  }
}

}  // namespace
