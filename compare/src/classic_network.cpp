// The network in the classic btSoftRigidDynamicsWorld (Bullet 3.24): position-based links whose
// stiffness kLST is dimensionless (classic_calibration.hpp maps k to it). Qualitative only.
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <map>
#include <optional>

#include "bullet_backend.hpp"
#include "bullet_bodies_state.hpp"
#include "bullet_colliders.hpp"
#include "bullet_plugin/vectors.hpp"
#include "ressort/compare/classic_calibration.hpp"
#include "soft_body_state.hpp"

namespace ressort::compare::detail {

namespace {

using bullet::detail::bt;

class ClassicBackend final : public BulletBackend {
 public:
  ClassicBackend(const Model& model, const State& initial, double h, const BulletMapping& mapping,
                 const BulletOptions& options)
      : loads_(mapping.constant_loads ? model.constant_forces : std::vector<ConstantForce>{}) {
    config_ = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    constraints_ = std::make_unique<btSequentialImpulseConstraintSolver>();
    world_ = std::make_unique<btSoftRigidDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                        constraints_.get(), config_.get());
    // Gravity of the classic world is btSoftBodyWorldInfo::m_gravity (default (0, −10, 0)), not
    // world->setGravity, which moves rigid bodies only (compare/README.md §5).
    const Eigen::Vector3d g = model.gravity.value_or(Eigen::Vector3d::Zero());
    world_->setGravity(bt(g));
    btSoftBodyWorldInfo& info = world_->getWorldInfo();
    info.m_gravity = bt(g);
    info.air_density = 0;  // no aerodynamic forces (kLF = kDG = 0 as well)
    info.m_sparsesdf.Initialize();
    info.m_sparsesdf.setDefaultVoxelsz(options.sdf_voxel_size);
    info.m_sparsesdf.Reset();

    // One soft body per planned body (compare/README.md §15), in scene order.
    for (const BulletBodyPlan& plan : mapping.bodies) {
      bodies_.push_back(make_body(model, initial, h, mapping, plan, options, info));
      plans_.push_back({plan.first_particle, plan.springs});
    }
    spring_count_ = model.springs.size();

    const int n = model.size();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double size = 1.0;
    if (n > 0) {
      centre = initial.x.rowwise().mean();
      size =
          std::max(size, (initial.x.rowwise().maxCoeff() - initial.x.rowwise().minCoeff()).norm());
    }
    colliders_.emplace(*world_, model.colliders, mapping.friction, centre, size);
  }

  ~ClassicBackend() override {
    colliders_.reset();
    for (btSoftBody* body : bodies_) {
      world_->removeSoftBody(body);
      delete body;
    }
    world_.reset();
  }

  void step(double h) override {
    // External forces m_f are cleared after every step (btSoftBody::solveConstraints).
    for (const ConstantForce& c : loads_) {
      const std::size_t b = body_of(c.particle);
      bodies_[b]->addForce(bt(c.force), c.particle - plans_[b].first_particle);
    }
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
    // The soft contacts of the last step stay in m_scontacts until the next predictMotion.
    std::int64_t n = 0;
    for (const btSoftBody* body : bodies_) n += body->m_scontacts.size();
    return n;
  }

 private:
  /// Where a body's nodes and links sit in the scene's numbering.
  struct Placement {
    int first_particle = 0;
    std::vector<int> springs;
  };

  /// The body holding scene particle i.
  std::size_t body_of(int i) const {
    std::size_t b = 0;
    while (b + 1 < plans_.size() && plans_[b + 1].first_particle <= i) ++b;
    return b;
  }

  /// The soft body of `plan`, added to the world.
  btSoftBody* make_body(const Model& model, const State& initial, double h,
                        const BulletMapping& mapping, const BulletBodyPlan& plan,
                        const BulletOptions& options, btSoftBodyWorldInfo& info) {
    const int n = plan.size, first = plan.first_particle;
    std::vector<btVector3> x(static_cast<std::size_t>(n));
    std::vector<btScalar> m(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      x[static_cast<std::size_t>(i)] = bt(initial.x.col(first + i));
      m[static_cast<std::size_t>(i)] = model.mass[first + i];
    }
    btSoftBody* body = new btSoftBody(&info, n, x.data(), m.data());
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d v = model.is_pinned(first + i)
                                    ? Eigen::Vector3d::Zero()
                                    : Eigen::Vector3d(initial.v.col(first + i));
      body->m_nodes[i].m_v = bt(v);
    }
    // One material per distinct kLST: the classic world keeps each spring's k, through
    // kLST = s k h² w / (1 + s k h² w), w = 1/m_i + 1/m_j over the free ends.
    std::map<double, btSoftBody::Material*> materials;
    for (int k : plan.springs) {
      const Spring& s = model.springs[static_cast<std::size_t>(k)];
      const double w = (model.is_pinned(s.i) ? 0.0 : 1.0 / model.mass[s.i]) +
                       (model.is_pinned(s.j) ? 0.0 : 1.0 / model.mass[s.j]);
      const double klst =
          classic_link_stiffness(mapping.links[static_cast<std::size_t>(k)].stiffness, w, h,
                                 options.classic_stiffness_scale);
      btSoftBody::Material*& mat = materials[klst];
      if (mat == nullptr) {
        mat = body->appendMaterial();
        mat->m_kLST = klst;
        mat->m_kAST = 0;
        mat->m_kVST = 0;
      }
      body->appendLink(s.i - first, s.j - first, mat, false);
    }
    // Faces for node–face contact with other bodies (VF_SS, compare/README.md §15).
    for (const std::array<int, 3>& f : plan.faces) body->appendFace(f[0], f[1], f[2]);
    for (int i = 0; i < n; ++i)
      if (model.is_pinned(first + i)) body->setMass(i, 0);
    // Rest lengths kept as in the deformable world (m_bUpdateRtCst, compare/README.md §3.7);
    // updateConstants also computes each link's m_c0 = (im_a + im_b) / kLST from the final masses.
    body->updateConstants();
    for (std::size_t l = 0; l < plan.springs.size(); ++l) {
      btSoftBody::Link& link = body->m_links[static_cast<int>(l)];
      link.m_rl = model.springs[static_cast<std::size_t>(plan.springs[l])].rest_length;
      link.m_c1 = link.m_rl * link.m_rl;
    }
    body->m_bUpdateRtCst = false;
    // btSoftBody::predictMotion builds the face tree only while m_bUpdateRtCst is set (under
    // VF_SS), just cleared: build it here, or VF_SS finds no faces (compare/README.md §15).
    if (!plan.faces.empty()) body->initializeFaceTree();

    // Solver: one position iteration of the links (the mapping assumes one Gauss–Seidel sweep),
    // rigid contacts before links; velocity damping kDP stands for viscous drag.
    body->setSolver(btSoftBody::eSolverPresets::Positions);
    body->m_cfg.piterations = 1;
    body->m_cfg.kDP = mapping.drag + options.classic_extra_damping;
    body->m_cfg.kDF = plan.friction;
    body->m_cfg.kCHR = 1.0;
    body->m_cfg.kKHR = 1.0;
    body->m_cfg.collisions = btSoftBody::fCollision::SDF_RS;
    if (plan.with_bodies) body->m_cfg.collisions |= btSoftBody::fCollision::VF_SS;
    body->getCollisionShape()->setMargin(options.collision_margin > 0.0 ? options.collision_margin
                                                                        : plan.margin);
    body->setActivationState(DISABLE_DEACTIVATION);
    world_->addSoftBody(body);
    return body;
  }

  std::vector<ConstantForce> loads_;  // re-applied before every step (empty: none)
  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> constraints_;
  std::unique_ptr<btSoftRigidDynamicsWorld> world_;
  std::vector<btSoftBody*> bodies_;  // owned; removed from the world before deletion
  std::vector<Placement> plans_;     // per body, where its nodes and links sit
  std::size_t spring_count_ = 0;
  std::optional<StaticColliders> colliders_;
};

}  // namespace

std::unique_ptr<BulletBackend> make_classic_backend(const Model& model, const State& initial,
                                                    double h, const BulletMapping& mapping,
                                                    const BulletOptions& options) {
  return std::make_unique<ClassicBackend>(model, initial, h, mapping, options);
}

}  // namespace ressort::compare::detail
