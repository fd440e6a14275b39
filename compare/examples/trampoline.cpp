// A box dropped on a trampoline in an ordinary Bullet soft-body program, its cloth stepped by
// Ressort: the only changes from Bullet's own soft-body setup are the solver given to the world
// and the springs' stiffness in N/m. Link ressort::bullet (it brings Bullet, float64).
#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <ressort/bullet/soft_body_solver.hpp>

int main() {
  btSoftBodyRigidBodyCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  ressort::bullet::SolverSettings settings;  // SI units: N/m, N·s/m
  settings.integrator = ressort::Integrator::implicit_euler;
  settings.links = {.stiffness = 5000.0, .damping = 0.5};
  settings.drag = 0.2;
  ressort::bullet::SoftBodySolver plugin(settings);
  btSoftRigidDynamicsWorld world(&dispatcher, &broadphase, &solver, &config, &plugin);
  world.setGravity(btVector3(0, -9.81, 0));
  world.getWorldInfo().m_gravity = btVector3(0, -9.81, 0);  // what moves soft bodies
  world.getWorldInfo().m_sparsesdf.Initialize();
  world.getWorldInfo().m_sparsesdf.setDefaultVoxelsz(0.005);  // m
  world.getWorldInfo().m_sparsesdf.Reset();

  // A 1 m cloth of 15×15 nodes pinned at its four corners (fixeds 1 + 2 + 4 + 8), 0.225 kg.
  btSoftBody* cloth = btSoftBodyHelpers::CreatePatch(
      world.getWorldInfo(), btVector3(-0.5, 0, -0.5), btVector3(0.5, 0, -0.5),
      btVector3(-0.5, 0, 0.5), btVector3(0.5, 0, 0.5), 15, 15, 1 + 2 + 4 + 8, true);
  cloth->setTotalMass(0.225);
  cloth->getCollisionShape()->setMargin(0.005);  // m, Bullet's default is 0.25
  world.addSoftBody(cloth);

  btBoxShape shape(btVector3(0.1, 0.1, 0.1));  // a 0.2 m, 1 kg box 2 cm above the cloth
  btVector3 inertia;
  shape.calculateLocalInertia(1.0, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, &shape, inertia);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(btVector3(0, 0.125, 0));
  btRigidBody box(info);
  world.addRigidBody(&box);

  for (int frame = 1; frame <= 240; ++frame) {  // 4 s at 60 frames per second
    // Internal steps of 1/1024 s: exact in float, the type Bullet hands the soft-body solver.
    world.stepSimulation(1.0 / 60.0, 20, 1.0 / 1024.0);
    world.getWorldInfo().m_sparsesdf.GarbageCollect();
    if (frame % 60 == 0)  // cloth->m_nodes is what a renderer draws, written at every step
      std::printf("t = %.0f s: box at y = %.4f m, cloth centre at y = %.4f m, %d contacts\n",
                  frame / 60.0, box.getCenterOfMassPosition().y(), cloth->m_nodes[112].m_x.y(),
                  plugin.contact_count(cloth));
  }
  const bool rests = box.getCenterOfMassPosition().y() - 0.1 > cloth->m_nodes[112].m_x.y();
  world.removeRigidBody(&box);
  world.removeSoftBody(cloth);
  delete cloth;
  return rests ? 0 : 1;  // the box rests on the cloth, not through it
}
