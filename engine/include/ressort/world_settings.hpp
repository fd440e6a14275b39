#pragma once
/// \file
/// How a world integrates: the scheme, the internal step h, the implicit solver, the blow-up
/// guard and what happens when it refuses a step. One copy per world (World::settings()).

#include "ressort/guard.hpp"
#include "ressort/integrator.hpp"

namespace ressort {

/// Where linearized implicit Euler evaluates the forces and their Jacobians.
enum class ImplicitLinearization {
  /// At the current state x (Baraff & Witkin 1998, eq. 18):
  /// (M − h ∂F/∂v − h² ∂F/∂x) Δv = h (F(x, v) + h ∂F/∂x v), transverse stiffness clamped at zero
  /// for compressed springs (Choi & Ko 2002).
  baraff_witkin,
  /// Bullet's variant (btDeformableBodySolver, implicit mode): one Newton step of backward Euler
  /// started from v(n+1) = v(n), so forces and stiffness are evaluated at the predicted position
  /// q = x + h v: (M − h ∂F/∂v − h² ∂F/∂x(q)) Δv = h F(q, v). As in Bullet 3.24, the spring's
  /// axial damping keeps the direction of the current x, and the transverse stiffness is not
  /// clamped. Use it to reproduce btDeformableMultiBodyDynamicsWorld's implicit step.
  predicted_position,
};

/// How implicit Euler solves its linear system each step (engine/README.md §16, measured there).
enum class LinearSolver {
  /// Conjugate gradients with a Jacobi (diagonal) preconditioner, warm-started from the last Δv.
  cg_jacobi,
  /// Conjugate gradients with an incomplete Cholesky preconditioner (Eigen's IncompleteCholesky,
  /// AMD ordering), refactored every step, warm-started.
  cg_incomplete_cholesky,
  /// Sparse direct LDLᵀ (Eigen's SimplicialLDLT): the ordering and symbolic analysis done once
  /// per body, the numeric factorization every step; exact to round-off, no iteration count.
  direct_ldlt,
  /// Conjugate gradients preconditioned by an aggregation multigrid V-cycle (aggregates and
  /// coarse patterns made once per body, coarse values every step), warm-started: iterations
  /// growing slowly with the particle count; faster than Jacobi from about 64² particles.
  cg_multigrid,
};

/// Settings of the solves of the implicit schemes (implicit Euler's linear solve, fast
/// mass-spring's iterations).
struct SolverSettings {
  LinearSolver method = LinearSolver::cg_jacobi;  ///< how the system is solved
  double tolerance = 1e-10;   ///< relative residual |A Δv − b| / |b| at which CG stops (> 0)
  int max_iterations = 1000;  ///< CG iteration cap per step (≥ 1)
  /// where the step linearizes the forces (default: Baraff–Witkin, at x)
  ImplicitLinearization linearization = ImplicitLinearization::baraff_witkin;
  /// fast-mass-spring: local/global iterations per step (≥ 1); each costs one pass over the
  /// springs and two triangular solves (engine/README.md §3.11). Liu et al. use 10.
  int local_global_iterations = 10;
};

/// What a world does when the guard refuses a body's step.
enum class BlowUpPolicy {
  /// The whole world keeps its last good state and refuses every further step until
  /// World::set_state (studies: a blow-up ends the run with a diagnosis).
  refuse,
  /// The offending body goes back to its last good state with zero velocities, the other bodies
  /// take the step, and a BodyEvent reports it (games: the world never freezes).
  reset_body,
};

/// How a world integrates.
struct WorldSettings {
  Integrator integrator = Integrator::semi_implicit_euler;  ///< the scheme
  double dt = 1e-3;       ///< internal step h, s (> 0): step() takes one, step(frame_dt) several
  int max_substeps = 8;   ///< cap of internal steps per step(frame_dt) (≥ 1); the rest is dropped
  SolverSettings solver;  ///< implicit Euler and fast mass-spring only
  GuardSettings guard;    ///< checks after each step
  BlowUpPolicy policy = BlowUpPolicy::refuse;  ///< what a refused step does
  /// Threads a body's force pass may use (≥ 1). Results are bit-identical for every count
  /// (engine/README.md §16); only bodies of more than 4,096 particles are split (a chunk per
  /// thread at most).
  int threads = 1;
};

}  // namespace ressort
