// The Ressort soft-body solver plugin inside Bullet (compare/README.md §16, issue 14): the same
// cloth stepped by the plugin in a btSoftRigidDynamicsWorld and by ressort::World alone, a box
// resting on a trampoline, a sphere rolling across a cloth on a floor, bodies added and removed
// while the world runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

}  // namespace
