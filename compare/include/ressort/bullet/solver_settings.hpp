#pragma once
/// \file
/// Settings of the Ressort soft-body solver plugin for Bullet (compare/README.md §16): the
/// Ressort integrator that steps every btSoftBody, its blow-up guard, the springs' material when
/// nothing more specific is set, and the soft–rigid contact solve.

#include <ressort/guard.hpp>
#include <ressort/integrator.hpp>
#include <ressort/world_settings.hpp>

namespace ressort::bullet {

/// A Hooke spring's material: what a btSoftBody link becomes (Bullet's dimensionless kLST is not
/// used, compare/README.md §16.2).
struct LinkMaterial {
  double stiffness = 1000.0;  ///< k, N/m (> 0)
  double damping = 0.0;       ///< c, axial damping, N·s/m (≥ 0)
};

/// How the plugin steps Bullet's soft bodies.
struct SolverSettings {
  /// The Ressort scheme every soft body is stepped with (any of all_integrators()).
  Integrator integrator = Integrator::semi_implicit_euler;
  /// Implicit Euler's linear solve (ignored by the explicit schemes).
  ressort::SolverSettings implicit;
  /// Checks after every step (finite, bounded, no energy growth).
  GuardSettings guard;
  /// What a refused step does. reset_body (the default, for games): the body goes back to its
  /// last good state at rest; refuse: the body freezes with its diagnosis in status().
  BlowUpPolicy policy = BlowUpPolicy::reset_body;
  /// The material of every link of a body without a per-body or per-link setting.
  LinkMaterial links;
  /// Viscous drag ν on every node, N·s/m (≥ 0): force −ν v, Ressort's BodyDef::viscous_drag
  /// (Bullet's dimensionless kDP is not used).
  double drag = 0.0;
  /// Gauss–Seidel sweeps over a body's soft–rigid contacts per step (≥ 1,
  /// compare/README.md §16.3).
  int contact_iterations = 8;
  /// Threads a body's spring pass may use (≥ 1; results bit-identical for every count).
  int threads = 1;
};

}  // namespace ressort::bullet
