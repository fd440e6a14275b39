// The network in btDeformableMultiBodyDynamicsWorld (Bullet 3.24), every trap of
// compare/README.md §3 handled; each step below names the one it avoids.
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <optional>

#include "bullet_backend.hpp"
#include "bullet_bodies_state.hpp"
#include "bullet_colliders.hpp"
#include "bullet_plugin/vectors.hpp"
#include "soft_body_state.hpp"

namespace ressort::compare::detail {

namespace {

using bullet::detail::bt;

class DeformableBackend final : public BulletBackend {
 public:
  DeformableBackend(const Model& model, const State& initial, const BulletMapping& mapping,
                    const BulletOptions& options) {
    // World: the five parts of compare/README.md §3.1. A null constraint solver, or one without
    // setDeformableSolver, segfaults on the first step.
    config_ = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    solver_ = std::make_unique<btDeformableBodySolver>();
    constraints_ = std::make_unique<btDeformableMultiBodyConstraintSolver>();
    constraints_->setDeformableSolver(solver_.get());
    world_ = std::make_unique<btDeformableMultiBodyDynamicsWorld>(
        dispatcher_.get(), broadphase_.get(), constraints_.get(), config_.get(), solver_.get());
    const bool implicit = mapping.mode == BulletMode::deformable_implicit;
    world_->setImplicit(implicit);
    // Implicit mode needs the projection: without it the preconditioner is never set up and CG
    // returns after 0 iterations, leaving the body frozen with no error (compare/README.md §3.2).
    // Explicit mode keeps Bullet's default (conjugate residual with Lagrange multipliers).
    world_->setUseProjection(implicit);

    // Gravity: only a btDeformableGravityForce moves soft bodies; world->setGravity moves rigid
    // bodies only and m_gravity is set for consistency. The force is added even when g = 0:
    // implicit mode otherwise reads an uninitialized gravity vector
    // (btDeformableBackwardEulerObjective::applyExplicitForce).
    const Eigen::Vector3d g = model.gravity.value_or(Eigen::Vector3d::Zero());
    world_->setGravity(bt(g));
    btSoftBodyWorldInfo& info = world_->getWorldInfo();
    info.m_gravity = bt(g);
    info.m_sparsesdf.setDefaultVoxelsz(options.sdf_voxel_size);
    info.m_sparsesdf.Reset();

    // One soft body per planned body (compare/README.md §15), in scene order.
    for (const BulletBodyPlan& plan : mapping.bodies)
      bodies_.push_back(make_body(model, initial, mapping, plan, options, info));

    // Forces. Argument order (k, c, conserve_angular, bending_k): (k, c, kb) would make kb the
    // bool and the bending stiffness k. The default constructor leaves bending_k uninitialized.
    // addForce merges forces by type, so every body is added to the same two forces.
    if (!model.springs.empty()) {
      springs_ = std::make_unique<btDeformableMassSpringForce>(
          mapping.stiffness, mapping.damping, /*conserve_angular=*/true, mapping.bending_stiffness);
      for (std::size_t b = 0; b < bodies_.size(); ++b)
        if (!mapping.bodies[b].springs.empty()) world_->addForce(bodies_[b], springs_.get());
    }
    gravity_ = std::make_unique<btDeformableGravityForce>(bt(g));
    for (btSoftBody* body : bodies_) world_->addForce(body, gravity_.get());

    const int n = model.size();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double size = 1.0;
    if (n > 0) {
      centre = initial.x.rowwise().mean();
      size =
          std::max(size, (initial.x.rowwise().maxCoeff() - initial.x.rowwise().minCoeff()).norm());
    }
    colliders_.emplace(*world_, model.colliders, mapping.friction, centre, size);
    for (const BulletBodyPlan& plan : mapping.bodies)
      plans_.push_back({plan.first_particle, plan.springs});
    spring_count_ = model.springs.size();
  }

  ~DeformableBackend() override {
    colliders_.reset();
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (springs_ && !plans_[b].springs.empty()) world_->removeForce(bodies_[b], springs_.get());
      world_->removeForce(bodies_[b], gravity_.get());
      world_->removeSoftBody(bodies_[b]);
      delete bodies_[b];
    }
    world_.reset();
  }

  void step(double h) override {
    // Exactly one internal step of h: with maxSubSteps = 0 the step is h itself; the default
    // (1, 1/60 s) accumulates and skips or drops steps (compare/README.md §3.14).
    world_->stepSimulation(h, 0);
  }

  void read(Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v) const override {
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      read_body_nodes(*bodies_[b], plans_[b].first_particle, x, v);
  }

  std::vector<double> rest_lengths() const override {
    std::vector<double> rl(spring_count_);
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const std::vector<double> body = link_rest_lengths(*bodies_[b]);
      for (std::size_t l = 0; l < body.size(); ++l)
        rl[static_cast<std::size_t>(plans_[b].springs[l])] = body[l];
    }
    return rl;
  }

  std::int64_t body_contacts() const override {
    // The node–face contacts of the last step stay in m_faceNodeContacts until the next step's
    // btDeformableBodySolver::predictMotion clears them.
    std::int64_t n = 0;
    for (const btSoftBody* body : bodies_) n += body->m_faceNodeContacts.size();
    return n;
  }

 private:
  /// Where a body's nodes and links sit in the scene's numbering.
  struct Placement {
    int first_particle = 0;
    std::vector<int> springs;
  };

  /// The soft body of `plan`, added to the world.
  btSoftBody* make_body(const Model& model, const State& initial, const BulletMapping& mapping,
                        const BulletBodyPlan& plan, const BulletOptions& options,
                        btSoftBodyWorldInfo& info) {
    // Nodes with their true masses; pins get zero mass below (setMass, compare/README.md §3.6:
    // anchors teleport nodes and explode).
    const int n = plan.size, first = plan.first_particle;
    std::vector<btVector3> x(static_cast<std::size_t>(n));
    std::vector<btScalar> m(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      x[static_cast<std::size_t>(i)] = bt(initial.x.col(first + i));
      m[static_cast<std::size_t>(i)] = model.mass[first + i];
    }
    btSoftBody* body = new btSoftBody(&info, n, x.data(), m.data());
    for (int i = 0; i < n; ++i) {
      btSoftBody::Node& node = body->m_nodes[i];
      const Eigen::Vector3d v = model.is_pinned(first + i)
                                    ? Eigen::Vector3d::Zero()
                                    : Eigen::Vector3d(initial.v.col(first + i));
      node.m_v = bt(v);
      // Implicit mode restarts each Newton solve from m_vn (setupDeformableSolve), so the
      // initial velocity must be there too.
      node.m_vn = bt(v);
      node.m_q = node.m_x;
    }
    // Links one per spring, built by hand (CreatePatch makes one alternating diagonal per quad,
    // CreateFromTriMesh and generateBendingConstraints use n×n work arrays); `false` skips the
    // O(L²) duplicate scan.
    for (int k : plan.springs) {
      const Spring& s = model.springs[static_cast<std::size_t>(k)];
      body->appendLink(s.i - first, s.j - first, nullptr, false);
      body->m_links[body->m_links.size() - 1].m_bbending =
          mapping.links[static_cast<std::size_t>(k)].bending ? 1 : 0;
    }
    // Faces for contact with other bodies and itself (compare/README.md §15): appended before
    // updateConstants, which computes their areas.
    for (const std::array<int, 3>& f : plan.faces) body->appendFace(f[0], f[1], f[2]);
    for (int i = 0; i < n; ++i)
      if (model.is_pinned(first + i)) body->setMass(i, 0);

    // Rest lengths: Bullet resets them to the current distances on the first step and after
    // setMass/appendLink (m_bUpdateRtCst). Run that update now, then write the scene's L0 and
    // clear the flag, so the first step keeps them.
    body->updateConstants();
    for (std::size_t l = 0; l < plan.springs.size(); ++l) {
      btSoftBody::Link& link = body->m_links[static_cast<int>(l)];
      link.m_rl = model.springs[static_cast<std::size_t>(plan.springs[l])].rest_length;
      link.m_c1 = link.m_rl * link.m_rl;
    }
    body->m_bUpdateRtCst = false;
    // The face tree: predictDeformableMotion builds it only while m_bUpdateRtCst is set (under
    // SDF_RD), which was just cleared; without it CollideVF_DD has no faces to test and the
    // bodies pass through each other with no error (compare/README.md §15).
    if (!plan.faces.empty()) body->initializeFaceTree();

    // Contacts and sleep: friction kDF × body friction (kDF = 1, or √μ for a body with contact,
    // and StaticColliders divides the collider's μ by it); hardness 1. Node-vs-rigid contacts
    // need SDF_RDN as well as SDF_RD: with SDF_RD alone (or SDF_RD | SDF_RDF, which needs
    // faces, compare/README.md §3.9) a body of nodes and links passes through every collider
    // without a contact (btSoftBody::defaultCollisionHandler collides nodes only under SDF_RDN,
    // Bullet 3.24). VF_DD (exactly one soft–soft flag: the handler switches on the value of
    // the soft–soft bits) turns on node–face contact with other VF_DD bodies and, with
    // setSelfCollision, within the body (§15). Nodes rest at the collision margin above a
    // surface, so it is small (the default 0.25 m floats bodies above floors). Never
    // deactivate: Bullet puts bodies slower than 0.04 m/s to sleep.
    body->m_cfg.kDF = plan.friction;
    body->m_cfg.kCHR = 1.0;
    body->m_cfg.kKHR = 1.0;
    body->m_cfg.collisions = btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDN;
    if (plan.with_bodies || plan.self) body->m_cfg.collisions |= btSoftBody::fCollision::VF_DD;
    body->m_cfg.drag = mapping.drag;
    body->getCollisionShape()->setMargin(options.collision_margin > 0.0 ? options.collision_margin
                                                                        : plan.margin);
    body->setActivationState(DISABLE_DEACTIVATION);
    if (plan.self) body->setSelfCollision(true);
    world_->addSoftBody(body);
    return body;
  }

  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btDeformableBodySolver> solver_;
  std::unique_ptr<btDeformableMultiBodyConstraintSolver> constraints_;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world_;
  std::unique_ptr<btDeformableMassSpringForce> springs_;
  std::unique_ptr<btDeformableGravityForce> gravity_;
  std::vector<btSoftBody*> bodies_;  // owned; removed from the world before deletion
  std::vector<Placement> plans_;     // per body, where its nodes and links sit
  std::size_t spring_count_ = 0;
  std::optional<StaticColliders> colliders_;
};

}  // namespace

std::unique_ptr<BulletBackend> make_deformable_backend(const Model& model, const State& initial,
                                                       double /*h*/, const BulletMapping& mapping,
                                                       const BulletOptions& options) {
  return std::make_unique<DeformableBackend>(model, initial, mapping, options);
}

}  // namespace ressort::compare::detail
