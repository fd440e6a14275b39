#pragma once
// Scenes for the Ressort-in-Bullet plugin's tests and benchmark (compare/README.md §16): a Bullet
// soft-rigid world (with the plugin or Bullet's default soft-body solver), a horizontal grid
// cloth defined once as a ressort::BodyDef and built from that definition as a btSoftBody by hand,
// so that the plugin's own mapping is what the tests check.
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "ressort/body_def.hpp"

namespace ressort::test {

/// An n×n grid of side `side` m in the x–z plane at height y (m), centred on x = z = 0: particle
/// r·n + c at (c a − side/2, y, r a − side/2), a = side/(n − 1), each of mass `node_mass` kg;
/// structural springs to the right and below and both shear diagonals, at their rest lengths,
/// k N/m and c N·s/m; two triangles per square (normals +y); `pins` pinned.
inline BodyDef grid_cloth(int n, double side, double y, double node_mass, double k, double c,
                          const std::vector<int>& pins) {
  BodyDef def;
  const double a = side / (n - 1);
  def.positions.resize(3, n * n);
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col)
      def.positions.col(r * n + col) = Eigen::Vector3d(col * a - side / 2, y, r * a - side / 2);
  def.masses = Eigen::VectorXd::Constant(n * n, node_mass);
  const auto spring = [&](int i, int j) {
    def.springs.push_back({i, j, (def.positions.col(j) - def.positions.col(i)).norm(), k, c});
  };
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col) {
      const int p = r * n + col;
      if (col + 1 < n) spring(p, p + 1);
      if (r + 1 < n) spring(p, p + n);
      if (col + 1 < n && r + 1 < n) {
        spring(p, p + n + 1);
        spring(p + 1, p + n);
        def.triangles.push_back({p, p + n, p + 1});
        def.triangles.push_back({p + 1, p + n, p + n + 1});
      }
    }
  def.pins = pins;
  return def;
}

/// A btSoftBody of `def`'s nodes (masses, pins as setMass(i, 0)), one link per spring, one face
/// per triangle, collision margin `margin` m. Rest lengths are the definition's, written into
/// m_rl after Bullet's updateConstants (compare/README.md §3.7), so both engines start from the
/// same bits.
inline std::unique_ptr<btSoftBody> soft_body(btSoftBodyWorldInfo& info, const BodyDef& def,
                                             double margin) {
  const int n = def.size();
  std::vector<btVector3> x;
  std::vector<btScalar> m;
  for (int i = 0; i < n; ++i) {
    x.emplace_back(def.positions(0, i), def.positions(1, i), def.positions(2, i));
    m.push_back(def.masses(i));
  }
  auto body = std::make_unique<btSoftBody>(&info, n, x.data(), m.data());
  for (const Spring& s : def.springs) body->appendLink(s.i, s.j, nullptr, false);
  for (const auto& t : def.triangles) body->appendFace(t[0], t[1], t[2]);
  for (const int p : def.pins) body->setMass(p, 0);
  body->updateConstants();
  for (std::size_t l = 0; l < def.springs.size(); ++l) {
    btSoftBody::Link& link = body->m_links[static_cast<int>(l)];
    link.m_rl = def.springs[l].rest_length;
    link.m_c1 = link.m_rl * link.m_rl;
  }
  body->m_bUpdateRtCst = false;
  body->getCollisionShape()->setMargin(margin);
  body->setActivationState(DISABLE_DEACTIVATION);
  return body;
}

/// A btSoftRigidDynamicsWorld with `solver` (null: Bullet's btDefaultSoftBodySolver), gravity g
/// for rigid and soft bodies (btSoftBodyWorldInfo::m_gravity, compare/README.md §5), no air, and
/// a sparse SDF of `voxel` m cells.
struct BulletWorld {
  btSoftBodyRigidBodyCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver constraints;
  std::unique_ptr<btSoftRigidDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> rigid;
  std::vector<std::unique_ptr<btSoftBody>> soft;

  BulletWorld(btSoftBodySolver* solver, const btVector3& g, double voxel = 0.01) {
    world = std::make_unique<btSoftRigidDynamicsWorld>(&dispatcher, &broadphase, &constraints,
                                                       &config, solver);
    world->setGravity(g);
    btSoftBodyWorldInfo& info = world->getWorldInfo();
    info.m_gravity = g;
    info.air_density = 0;
    info.m_sparsesdf.Initialize();
    info.m_sparsesdf.setDefaultVoxelsz(voxel);
    info.m_sparsesdf.Reset();
  }
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  ~BulletWorld() {
    for (int i = world->getNumCollisionObjects() - 1; i >= 0; --i) {
      btCollisionObject* o = world->getCollisionObjectArray()[i];
      if (btSoftBody* s = btSoftBody::upcast(o))
        world->removeSoftBody(s);
      else
        world->removeCollisionObject(o);
    }
  }

  /// Adds a soft body (owned here from now on).
  btSoftBody* add_soft(std::unique_ptr<btSoftBody> body) {
    world->addSoftBody(body.get());
    soft.push_back(std::move(body));
    return soft.back().get();
  }

  /// A rigid body of `shape` (owned here), mass kg (0: static), at `origin` m, friction μ.
  btRigidBody* add_rigid(std::unique_ptr<btCollisionShape> shape, double mass,
                         const btVector3& origin, double friction) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, shape.get(), inertia);
    ci.m_startWorldTransform.setIdentity();
    ci.m_startWorldTransform.setOrigin(origin);
    ci.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(ci);
    body->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(body.get());
    shapes.push_back(std::move(shape));
    rigid.push_back(std::move(body));
    return rigid.back().get();
  }
};

}  // namespace ressort::test
