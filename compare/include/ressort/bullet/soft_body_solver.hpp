#pragma once
/// \file
/// Ressort inside Bullet: a btSoftBodySolver that steps every btSoftBody of a
/// btSoftRigidDynamicsWorld with Ressort's integrators and true Hooke springs, while Bullet keeps
/// its broad phase, its soft–rigid contact detection and its rigid bodies (compare/README.md
/// §16). Switching a Bullet program is one constructor argument:
///
///     ressort::bullet::SolverSettings settings;
///     settings.links = {.stiffness = 500.0, .damping = 0.05};  // N/m, N·s/m
///     ressort::bullet::SoftBodySolver plugin(settings);  // declared before the world
///     btSoftRigidDynamicsWorld world(&dispatcher, &broadphase, &solver, &config, &plugin);
///
/// This header includes Bullet's: a program that uses it must be built against the same Bullet
/// precision (float64, BT_USE_DOUBLE_PRECISION), which linking ressort::bullet brings along.

#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodySolvers.h>

#include <Eigen/Core>
#include <map>
#include <memory>
#include <ressort/energy.hpp>
#include <ressort/step_status.hpp>
#include <ressort/world.hpp>
#include <vector>

#include "ressort/bullet/solver_settings.hpp"

namespace ressort::bullet {

/// Steps Bullet's soft bodies with Ressort. Give it to btSoftRigidDynamicsWorld's constructor and
/// keep it alive as long as the world. Bodies added to or removed from the world are picked up at
/// the next step (optimize()). Calls naming a body take the btSoftBody the program owns.
class SoftBodySolver : public btSoftBodySolver {
 public:
  explicit SoftBodySolver(SolverSettings settings = {});
  ~SoftBodySolver() override;
  SoftBodySolver(const SoftBodySolver&) = delete;
  SoftBodySolver& operator=(const SoftBodySolver&) = delete;

  const SolverSettings& settings() const { return settings_; }  ///< the settings in use

  // --- Materials (N/m, N·s/m), kept while the body is in the world or before it is added -----

  /// Every link of `body` becomes a spring of `material`, overriding settings().links; per-link
  /// materials set before or after still win. Takes effect on the next step.
  void set_body_material(const btSoftBody* body, const LinkMaterial& material);
  /// Link `link` (index into body->m_links) gets `material`. Takes effect on the next step.
  void set_link_material(const btSoftBody* body, int link, const LinkMaterial& material);

  // --- Reading (bodies the solver has stepped at least once; std::out_of_range otherwise) ----

  /// True if `body` is a body the solver steps (it was in the world at the last step).
  bool contains(const btSoftBody* body) const;
  /// The Ressort world that steps `body` (one body in it, its particles the body's nodes).
  const World& world(const btSoftBody* body) const;
  /// Status of the body's last step: ok, or the guard's diagnosis of a refused step.
  const StepStatus& status(const btSoftBody* body) const;
  /// Force on each node from rigid bodies over the last step (the contact impulses of
  /// compare/README.md §16.3 divided by the step), N, 3×nodes.
  const Eigen::Matrix3Xd& contact_forces(const btSoftBody* body) const;
  /// Node–rigid contacts resolved in the last step (Bullet's m_rcontacts entries).
  int contact_count(const btSoftBody* body) const;
  /// The body's mechanical energy (kinetic, gravity, elastic), J.
  Energy energy(const btSoftBody* body) const;

  // --- btSoftBodySolver ------------------------------------------------------------------------

  /// CPU_SOLVER: a solver on the CPU that keeps its own copy of the bodies (compare/README.md
  /// §16.1); DEFAULT_SOLVER would claim to be btDefaultSoftBodySolver and DEFORMABLE_SOLVER
  /// makes the deformable world treat it as a btDeformableBodySolver.
  SolverTypes getSolverType() const override { return CPU_SOLVER; }
  bool checkInitialized() override { return true; }
  /// Maps the world's bodies: new ones become Ressort bodies, removed ones are dropped.
  void optimize(btAlignedObjectArray<btSoftBody*>& softBodies, bool forceUpdate = false) override;
  /// Nothing to do: nodes are written back at every step.
  void copyBackToSoftBodies(bool bMove = true) override;
  /// Takes one Ressort step of h = dt · m_cfg.timescale for every active body and writes the
  /// nodes back (m_x, m_q, m_v), with bounds, node/face trees and m_sst, as Bullet's
  /// btSoftBody::predictMotion does; clears m_rcontacts and m_scontacts.
  void predictMotion(btScalar dt) override;
  /// Resolves the node–rigid contacts Bullet found (m_rcontacts) on the nodes and the rigid
  /// bodies, then hands the corrected nodes back to Ressort (World::set_state).
  void solveConstraints(btScalar dt) override;
  /// Node normals m_n (and face normals) from the new positions.
  void updateSoftBodies() override;
  /// Soft–rigid: Bullet's own detection, btSoftBody::defaultCollisionHandler, which fills
  /// m_rcontacts (collision mode SDF_RS, Bullet's default; the contacts other modes find are
  /// not resolved, compare/README.md §16.5).
  void processCollision(btSoftBody* body, const btCollisionObjectWrapper* other) override;
  /// Soft–soft collision is not supported (compare/README.md §16.5): does nothing.
  void processCollision(btSoftBody* body, btSoftBody* other) override;

 private:
  struct Body;
  Body& mapped(const btSoftBody* body) const;
  void map(btSoftBody* body);

  SolverSettings settings_;
  // The bodies by pointer, for the API's lookups only: iterating a map keyed by addresses goes in
  // an order that changes from run to run (address-space randomization), and the order in which
  // two bodies' contact impulses reach a shared rigid body changes the results.
  std::map<const btSoftBody*, std::unique_ptr<Body>> bodies_;
  // The order every step goes in: the world's soft-body array as optimize() last received it,
  // the same in every run of the same program (compare/README.md §16.1).
  std::vector<btSoftBody*> order_;
  std::map<const btSoftBody*, LinkMaterial> body_materials_;
  std::map<const btSoftBody*, std::map<int, LinkMaterial>> link_materials_;
};

}  // namespace ressort::bullet
