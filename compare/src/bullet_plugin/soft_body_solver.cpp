// ressort::bullet::SoftBodySolver: Bullet's soft bodies stepped by Ressort (compare/README.md
// §16). One ressort::World per btSoftBody (§16.1): each body keeps its own gravity (its
// m_worldInfo), its own step (Bullet's step × its m_cfg.timescale) and its own guard, and adding
// or removing one never touches the others' integrator history.
#include "ressort/bullet/soft_body_solver.hpp"

#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "body_mapping.hpp"
#include "node_write_back.hpp"
#include "rigid_contacts.hpp"
#include "vectors.hpp"

namespace ressort::bullet {

using detail::bt;
using detail::eigen;

struct SoftBodySolver::Body {
  Body(btSoftBody* soft_body, World ressort_world)
      : soft(soft_body), world(std::move(ressort_world)) {}
  btSoftBody* soft = nullptr;
  World world;
  BodyId id;
  int links = 0;
  Eigen::VectorXd inverse_mass;  // m_im when mapped, 1/kg
  Eigen::Vector3d gravity;       // m_worldInfo->m_gravity when last synchronized, m/s²
  // What the solver last wrote to m_x and m_v: a node that differs was moved by the program.
  Eigen::Matrix3Xd written_x, written_v;
  Eigen::Matrix3Xd contact_force;  // N, from the last step's contacts
  int contacts = 0;
  bool materials_changed = false;
};

namespace {

WorldSettings world_settings(const SolverSettings& s) {
  WorldSettings w;
  w.integrator = s.integrator;
  w.solver = s.implicit;
  w.guard = s.guard;
  w.policy = s.policy;
  w.threads = s.threads;
  return w;
}

// Bullet's step for this body: the world's (a float in btSoftBodySolver::predictMotion's
// callers, compare/README.md §16.4) times the body's timescale, s.
double body_step(const btSoftBody& soft, btScalar dt) {
  return static_cast<double>(dt) * static_cast<double>(soft.m_cfg.timescale);
}

Eigen::Matrix3Xd node_positions(const btSoftBody& soft) {
  Eigen::Matrix3Xd x(3, soft.m_nodes.size());
  for (int i = 0; i < soft.m_nodes.size(); ++i) x.col(i) = eigen(soft.m_nodes[i].m_x);
  return x;
}

Eigen::Matrix3Xd node_velocities(const btSoftBody& soft) {
  Eigen::Matrix3Xd v(3, soft.m_nodes.size());
  for (int i = 0; i < soft.m_nodes.size(); ++i) v.col(i) = eigen(soft.m_nodes[i].m_v);
  return v;
}

}  // namespace

SoftBodySolver::SoftBodySolver(SolverSettings settings) : settings_(settings) {
  if (settings_.contact_iterations < 1)
    throw std::invalid_argument("ressort::bullet::SolverSettings::contact_iterations must be >= 1");
}

SoftBodySolver::~SoftBodySolver() = default;

void SoftBodySolver::set_body_material(const btSoftBody* body, const LinkMaterial& material) {
  body_materials_[body] = material;
  if (const auto b = bodies_.find(body); b != bodies_.end()) b->second->materials_changed = true;
}

void SoftBodySolver::set_link_material(const btSoftBody* body, int link,
                                       const LinkMaterial& material) {
  if (link < 0 || link >= body->m_links.size())
    throw std::out_of_range("ressort::bullet::SoftBodySolver::set_link_material: no link " +
                            std::to_string(link));
  link_materials_[body][link] = material;
  if (const auto b = bodies_.find(body); b != bodies_.end()) b->second->materials_changed = true;
}

bool SoftBodySolver::contains(const btSoftBody* body) const { return bodies_.contains(body); }

SoftBodySolver::Body& SoftBodySolver::mapped(const btSoftBody* body) const {
  const auto b = bodies_.find(body);
  if (b == bodies_.end())
    throw std::out_of_range("ressort::bullet::SoftBodySolver: the soft body is not in the world");
  return *b->second;
}

const World& SoftBodySolver::world(const btSoftBody* body) const { return mapped(body).world; }
const StepStatus& SoftBodySolver::status(const btSoftBody* body) const {
  return mapped(body).world.status();
}
const Eigen::Matrix3Xd& SoftBodySolver::contact_forces(const btSoftBody* body) const {
  return mapped(body).contact_force;
}
int SoftBodySolver::contact_count(const btSoftBody* body) const { return mapped(body).contacts; }
Energy SoftBodySolver::energy(const btSoftBody* body) const { return mapped(body).world.energy(); }

void SoftBodySolver::map(btSoftBody* soft) {
  // Bullet sets its rest lengths to the current distances on the first step after appendLink,
  // setMass or setTotalMass (compare/README.md §3.7); the plugin does what that step would, once,
  // and then reads m_rl.
  if (soft->m_bUpdateRtCst) {
    soft->m_bUpdateRtCst = false;
    soft->updateConstants();
  }
  const auto material = body_materials_.find(soft);
  const auto links = link_materials_.find(soft);
  BodyDef def = detail::body_def(
      *soft, material != body_materials_.end() ? material->second : settings_.links,
      links != link_materials_.end() ? links->second : std::map<int, LinkMaterial>{});
  def.viscous_drag = settings_.drag;
  auto body = std::make_unique<Body>(
      soft, World(world_settings(settings_), eigen(soft->m_worldInfo->m_gravity)));
  body->id = body->world.add_body(def);
  body->links = soft->m_links.size();
  body->inverse_mass.resize(soft->m_nodes.size());
  for (int i = 0; i < soft->m_nodes.size(); ++i) body->inverse_mass(i) = soft->m_nodes[i].m_im;
  body->gravity = eigen(soft->m_worldInfo->m_gravity);
  body->written_x = def.positions;
  body->written_v = def.velocities;
  body->contact_force.setZero(3, soft->m_nodes.size());
  bodies_[soft] = std::move(body);
}

void SoftBodySolver::optimize(btAlignedObjectArray<btSoftBody*>& softBodies, bool forceUpdate) {
  std::set<const btSoftBody*> present;
  order_.clear();
  for (int b = 0; b < softBodies.size(); ++b) {
    btSoftBody* soft = softBodies[b];
    if (!present.insert(soft).second) continue;  // listed twice: stepped once
    order_.push_back(soft);
    if (forceUpdate || !bodies_.contains(soft)) map(soft);
  }
  for (auto b = bodies_.begin(); b != bodies_.end();) {
    if (present.contains(b->first)) {
      ++b;
      continue;
    }
    body_materials_.erase(b->first);  // a removed body forgets its materials
    link_materials_.erase(b->first);
    b = bodies_.erase(b);
  }
}

void SoftBodySolver::copyBackToSoftBodies(bool /*bMove*/) {}

void SoftBodySolver::predictMotion(btScalar dt) {
  for (btSoftBody* const key : order_) {
    std::unique_ptr<Body>& body_ptr = bodies_.at(key);
    btSoftBody& soft = *body_ptr->soft;
    if (!soft.isActive()) continue;  // as btDefaultSoftBodySolver
    // A change of topology or of a mass is a new body (its state and materials carried over).
    bool remap = soft.m_nodes.size() != body_ptr->inverse_mass.size() ||
                 soft.m_links.size() != body_ptr->links;
    for (int i = 0; !remap && i < soft.m_nodes.size(); ++i)
      remap = soft.m_nodes[i].m_im != body_ptr->inverse_mass(i);
    if (remap) map(&soft);  // replaces *body_ptr (same map entry)
    Body& b = *body_ptr;
    World& world = b.world;
    // Nodes the program moved or pushed (setVelocity, translate, m_x written...) since the last
    // step: the Ressort state takes them (World::set_state, which restarts multistep schemes).
    const Eigen::Matrix3Xd x_now = node_positions(soft);
    const Eigen::Matrix3Xd v_now = node_velocities(soft);
    if (x_now != b.written_x || v_now != b.written_v) {
      State state = world.state(b.id);
      state.x = x_now;
      state.v = v_now;
      world.set_state(b.id, std::move(state));
    }
    if (b.materials_changed) {
      b.materials_changed = false;
      const auto material = body_materials_.find(&soft);
      const LinkMaterial& base =
          material != body_materials_.end() ? material->second : settings_.links;
      const auto links = link_materials_.find(&soft);
      for (int l = 0; l < soft.m_links.size(); ++l) {
        LinkMaterial m = base;
        if (links != link_materials_.end())
          if (const auto own = links->second.find(l); own != links->second.end()) m = own->second;
        world.set_spring_stiffness(b.id, l, m.stiffness);
        world.set_spring_damping(b.id, l, m.damping);
      }
    }
    const Eigen::Vector3d g = eigen(soft.m_worldInfo->m_gravity);
    if (g != b.gravity) {
      world.set_gravity(g);
      b.gravity = g;
    }
    const double h = body_step(soft, dt);
    if (h != world.settings().dt) world.set_dt(h);
    // btSoftBody::addForce accumulates m_f on free nodes; Bullet applies it for one step and
    // clears it, and so does World::apply_force.
    for (int i = 0; i < soft.m_nodes.size(); ++i) {
      btSoftBody::Node& node = soft.m_nodes[i];
      if (!node.m_f.isZero()) world.apply_force(b.id, i, eigen(node.m_f));
      node.m_f.setZero();
    }
    const Eigen::Matrix3Xd previous = world.state(b.id).x;
    world.step();
    const State& state = world.state(b.id);
    detail::write_step(soft, h, previous, state.x, state.v);
    b.written_x = state.x;
    b.written_v = state.v;
    b.contacts = 0;
    b.contact_force.setZero(3, soft.m_nodes.size());
  }
}

void SoftBodySolver::solveConstraints(btScalar /*dt*/) {
  // In the world's order: bodies touching the same rigid body see its velocity as the bodies
  // before them left it (compare/README.md §16.3).
  for (btSoftBody* const key : order_) {
    Body& b = *bodies_.at(key);
    btSoftBody& soft = *b.soft;
    if (!soft.isActive() || soft.m_rcontacts.size() == 0) continue;
    State state = b.world.state(b.id);
    const double h = b.world.settings().dt;
    Eigen::Matrix3Xd impulse;
    b.contacts = detail::resolve_rigid_contacts(
        soft, b.inverse_mass, h, settings_.contact_iterations, state.x, state.v, impulse);
    if (b.contacts == 0) continue;
    b.contact_force = impulse / h;
    detail::write_nodes(soft, state.x, state.v);
    b.written_x = state.x;
    b.written_v = state.v;
    b.world.set_state(b.id, std::move(state));
  }
}

void SoftBodySolver::updateSoftBodies() {
  for (btSoftBody* const soft : order_)
    if (soft->isActive()) soft->updateNormals();  // as btSoftBody::integrateMotion
}

void SoftBodySolver::processCollision(btSoftBody* body, const btCollisionObjectWrapper* other) {
  body->defaultCollisionHandler(other);
}

void SoftBodySolver::processCollision(btSoftBody* /*body*/, btSoftBody* /*other*/) {}

}  // namespace ressort::bullet
