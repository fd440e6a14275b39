#pragma once
/// \file
/// A world steps one network: it owns the state and the integrator's work arrays, and reads a
/// shared immutable Model.

#include <cstdint>
#include <memory>

#include "ressort/energy.hpp"
#include "ressort/integrator.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "ressort/step_status.hpp"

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

/// Settings of the conjugate-gradient solve inside implicit Euler.
struct SolverSettings {
  double tolerance = 1e-10;   ///< relative residual |A Δv − b| / |b| at which CG stops
  int max_iterations = 1000;  ///< CG iteration cap per step
  /// where the step linearizes the forces (default: Baraff–Witkin, at x)
  ImplicitLinearization linearization = ImplicitLinearization::baraff_witkin;
};

/// Settings of the blow-up guard run after every step.
struct GuardSettings {
  bool enabled = true;           ///< false: no checks at all (benchmarks of the bare step)
  double max_coordinate = 1e10;  ///< |x| beyond this, m, is a blow-up (MuJoCo's convention)
  /// Blow-up when E(t) − E(0) > (energy_factor − 1) · E_scale, where E_scale is the larger of
  /// |E(0)| and the scene's energy scale Σ ½ m |v0|² + elastic(0) + Σ m |g| D (D: bounding-box
  /// diagonal, m) — so a scene whose initial energy is zero or negative is still guarded. ≤ 0: off.
  double energy_factor = 10.0;
};

/// How a world integrates.
struct WorldSettings {
  Integrator integrator = Integrator::semi_implicit_euler;  ///< the scheme
  double dt = 1e-3;                                         ///< step size h, s (> 0)
  SolverSettings solver;                                    ///< implicit Euler only
  GuardSettings guard;                                      ///< checks after each step
};

/// Counters of the implicit solver.
struct SolverStats {
  int last_iterations = 0;            ///< CG iterations of the last step
  double last_error = 0.0;            ///< CG relative residual reached on the last step
  std::int64_t total_iterations = 0;  ///< CG iterations summed over all steps
  std::int64_t solves = 0;            ///< number of CG solves
  std::int64_t unconverged = 0;       ///< solves that hit max_iterations before the tolerance
};

/// How far a state is from static equilibrium, dimensionless.
struct Residual {
  /// max over free particles of |F_i + R_i| / (m_i g): applied plus support forces, relative to
  /// the particle's weight (g = |gravity|, or 9.81 m/s² in a scene without gravity).
  double force = 0.0;
  /// max over free particles of |v_i| / (g · 1 s).
  double speed = 0.0;
};

/// Steps a network. step() never throws and never leaves a non-finite value in state().
class World {
 public:
  /// A world over `model` starting from `initial` (x and v 3×N with N = model.size()).
  /// Velocities of pinned particles are set to zero.
  World(std::shared_ptr<const Model> model, State initial, WorldSettings settings);
  World(Model model, State initial, WorldSettings settings);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Advances by one step of settings().dt and returns the guard's verdict. After a refused step
  /// the state stays at the last good step and further calls return the same status.
  const StepStatus& step();

  /// The current state (the last accepted step).
  const State& state() const { return state_; }
  /// Replaces the state (e.g. after moving particles by hand), restarts multistep integrators
  /// (Störmer–Verlet, leapfrog) from it and clears a refused step. The energy reference is kept.
  void set_state(State state);

  /// The shared model.
  const Model& model() const { return *model_; }
  /// The settings in use.
  const WorldSettings& settings() const { return settings_; }
  /// Changes the integrator; multistep integrators restart from the current state.
  void set_integrator(Integrator integrator);
  /// Changes the step size h, s (> 0); multistep integrators restart from the current state.
  void set_dt(double dt);

  /// Energy of the current state, J.
  Energy energy() const { return compute_energy(*model_, state_); }
  /// Status of the last step (ok before the first step).
  const StepStatus& status() const { return status_; }
  /// Implicit-solver counters (zero for the explicit integrators).
  const SolverStats& solver_stats() const { return solver_stats_; }
  /// Evaluations of the forces F(x, v) made by step() so far: 1 per step for the Euler schemes,
  /// Störmer–Verlet, leapfrog and Taylor-2 (which adds one Jacobian product), 2 for midpoint and
  /// Heun, 4 for rk4, 1 for implicit Euler (its Jacobian assembly and CG iterations, contact
  /// re-solves included, are counted in solver_stats()). Störmer–Verlet and leapfrog reuse the
  /// last step's a(x), so they pay one more after each restart. Diagnostics (residual(),
  /// contact_forces()) are not counted.
  std::int64_t force_evaluations() const { return force_evaluations_; }
  /// ω_max of the network at its initial state, rad/s (computed on first use).
  double omega_max() const;

  /// Forces the colliders exerted on each particle during the last step (normal reaction and
  /// friction), N, 3×N; zero without colliders.
  const Eigen::Matrix3Xd& contact_forces() const;
  /// Particle–collider contacts in the last step.
  int contact_count() const;
  /// Distance from equilibrium of the current state (one force evaluation).
  Residual residual() const;

 private:
  struct Impl;
  std::shared_ptr<const Model> model_;
  WorldSettings settings_;
  State state_;
  StepStatus status_;
  SolverStats solver_stats_;
  std::int64_t force_evaluations_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ressort
