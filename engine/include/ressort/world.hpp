#pragma once
/// \file
/// A world steps bodies (particle/spring networks) among colliders. A game adds and removes
/// bodies and colliders by handle, steps it from its frame loop with step(frame_dt), and acts on
/// it between steps (forces, impulses, driven pins, a mouse grab, wind, moving colliders, new
/// stiffness or gravity). A study builds it from one Model and calls step() (engine/README.md,
/// "World API"). Bodies do not act on each other: removing one leaves the others' trajectories
/// bit for bit what they were.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ressort/body_def.hpp"
#include "ressort/energy.hpp"
#include "ressort/guard.hpp"
#include "ressort/handles.hpp"
#include "ressort/integrator.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "ressort/step_status.hpp"
#include "ressort/wind.hpp"
#include "ressort/world_settings.hpp"

namespace ressort {

struct Checkpoint;  // ressort/checkpoint.hpp

/// Counters of the implicit solvers: implicit Euler's CG, or fast mass-spring's local/global
/// iterations (engine/README.md §3.9, §3.11).
struct SolverStats {
  int last_iterations = 0;  ///< CG (or local/global) iterations of the last step
  /// CG relative residual reached on the last step; fast mass-spring: its last iteration's
  /// update relative to the step's displacement, |x_k − x_{k−1}| / |x_k − x|
  double last_error = 0.0;
  std::int64_t total_iterations = 0;  ///< iterations summed over all steps
  std::int64_t solves = 0;            ///< number of CG solves (fast mass-spring: of steps)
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

/// What one step(frame_dt) did.
struct FrameReport {
  int substeps = 0;           ///< internal steps of h taken
  double dropped_time = 0.0;  ///< frame time discarded because max_substeps was reached, s
  bool refused = false;       ///< a step was refused under BlowUpPolicy::refuse (see status())
};

/// A refused step of one body and what the world did about it.
struct BodyEvent {
  BodyId body;         ///< the body whose step the guard refused
  StepStatus status;   ///< the diagnosis (step, time, integrator, cause, a stable step)
  bool reset = false;  ///< true: reset to its last good state (BlowUpPolicy::reset_body)
};

/// A half-line: origin + s · direction, s ≥ 0.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();       ///< m
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  ///< any length > 0
};

/// Where a ray meets a body's surface.
struct SurfaceHit {
  BodyId body;                                            ///< the body hit
  int triangle = -1;                                      ///< index into its triangles
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  ///< weights of the triangle's corners
  Eigen::Vector3d point = Eigen::Vector3d::Zero();        ///< the hit point, m
  double distance = 0.0;  ///< along the ray, m (in units of |direction|: s · |direction|)
};

/// Steps bodies among colliders. step() never throws and never leaves a non-finite value in a
/// state. Calls given a null, stale or foreign handle throw HandleError; add_body, add_collider
/// and the constructors throw DefinitionError for a definition check_body, check_collider or
/// check_settings refuses; an out-of-range particle, spring or triangle index throws
/// std::out_of_range.
class World {
 public:
  /// An empty world with `settings` and uniform gravity g (m/s²; none if absent).
  explicit World(WorldSettings settings = {},
                 std::optional<Eigen::Vector3d> gravity = Eigen::Vector3d(0.0, -9.81, 0.0));
  /// A world of one body, `model` from `initial` (x, v 3×N, N = model.size()), for studies:
  /// the model's gravity becomes the world's and its colliders the world's colliders. The model
  /// is shared, not copied, until a runtime change needs a copy. Pinned velocities are zeroed.
  World(std::shared_ptr<const Model> model, State initial, WorldSettings settings);
  World(Model model, State initial, WorldSettings settings);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // --- Bodies and colliders ---------------------------------------------------------------

  /// Adds a body at the world's current time; throws DefinitionError if check_body refuses it.
  BodyId add_body(const BodyDef& def);
  /// Removes a body; its handle becomes stale.
  void remove_body(BodyId body);
  /// True if `body` names a body of this world.
  bool contains(BodyId body) const;
  /// The bodies, in stepping order.
  std::vector<BodyId> bodies() const;
  /// Adds a collider with the identity pose; throws DefinitionError if check_collider refuses it.
  ColliderId add_collider(const ColliderDef& def);
  /// Removes a collider; its handle becomes stale.
  void remove_collider(ColliderId collider);
  /// True if `collider` names a collider of this world.
  bool contains(ColliderId collider) const;

  // --- Stepping ---------------------------------------------------------------------------

  /// Advances every body by one internal step h = settings().dt and returns the world's status:
  /// ok, or under BlowUpPolicy::refuse the refused step (the world then keeps its last good
  /// state and returns the same status until set_state). Events: events().
  const StepStatus& step();
  /// Advances by a frame of `frame_dt` s (≥ 0): adds it to the accumulator and takes as many
  /// internal steps as fit, at most settings().max_substeps; time beyond the cap is dropped and
  /// reported (no spiral of death). A frame of n·h is bit-identical to n calls of step().
  const FrameReport& step(double frame_dt);
  /// Fraction of an internal step left in the accumulator, in [0, 1): a renderer draws
  /// (1 − α) x_prev + α x (surface_positions with interpolate = true).
  double interpolation_alpha() const;
  /// Refused steps of the last step() or step(frame_dt).
  std::span<const BodyEvent> events() const;
  /// Status of the last step (ok before the first step).
  const StepStatus& status() const;
  /// World time, s, and steps taken.
  double time() const;
  std::int64_t step_count() const;

  // --- Inputs between steps ---------------------------------------------------------------

  /// A one-shot force (N) on a particle, summed with others, acting during the next step() or
  /// step(frame_dt) (all its substeps) and then cleared.
  void apply_force(BodyId body, int particle, const Eigen::Vector3d& force);
  /// A persistent force (N) on a particle, replacing the previous one, until changed or cleared.
  void set_force(BodyId body, int particle, const Eigen::Vector3d& force);
  /// Clears a body's persistent and one-shot forces.
  void clear_forces(BodyId body);
  /// An impulse J (N·s) at a point of a surface triangle given by barycentric weights w (sum 1):
  /// particle i of the point's support gets Δv_i = w_i J / m_i (embedded surfaces pass through
  /// their weights), so the body's momentum changes by exactly J; pinned particles take none.
  void apply_impulse(BodyId body, int triangle, const Eigen::Vector3d& barycentric,
                     const Eigen::Vector3d& impulse);
  /// Drives a pinned particle: it is at `position` (m) now and moves at `velocity` (m/s) from
  /// now on, exactly, until the next call. Throws std::invalid_argument if it is not pinned.
  void drive_pin(BodyId body, int particle, const Eigen::Vector3d& position,
                 const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  /// The nearest point where `ray` meets a body's surface, if any (current positions).
  std::optional<SurfaceHit> raycast(const Ray& ray) const;
  /// Picks the nearest surface point `ray` hits and attaches a mouse spring of stiffness k
  /// (N/m, > 0) and damping c (N·s/m, ≥ 0, against the point's velocity) from it to a target,
  /// first the hit point itself. Replaces a previous grab. Nothing if the ray hits nothing.
  std::optional<SurfaceHit> grab(const Ray& ray, double stiffness, double damping = 0.0);
  /// Moves the grab's target, m.
  void move_grab(const Eigen::Vector3d& target);
  /// Removes the grab spring (no effect without one).
  void release();
  /// The current grab, if any.
  std::optional<SurfaceHit> grabbed() const;
  /// Sets the wind (every body with a surface feels it, with its Aerodynamics), or removes it.
  void set_wind(std::optional<Wind> wind);
  /// Places a collider: its shape's frame maps to the world by x ↦ rotation · x + translation
  /// now, and the translation moves at `velocity` (m/s) from now on. Contact friction sees the
  /// particle's velocity relative to it.
  void set_collider_pose(ColliderId collider, const Eigen::Vector3d& translation,
                         const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());

  // --- Runtime changes (take effect on the next step) --------------------------------------
  // Each restarts multistep integrators (Störmer–Verlet, leapfrog) from the current state and
  // implicit Euler's warm start, so the next steps equal those of a world built with the new
  // value from that state. A change copies a shared model first.

  void set_integrator(Integrator integrator);                ///< the scheme
  void set_dt(double dt);                                    ///< h, s (> 0)
  void set_max_substeps(int max_substeps);                   ///< ≥ 1
  void set_policy(BlowUpPolicy policy);                      ///< what a refused step does
  void set_gravity(std::optional<Eigen::Vector3d> gravity);  ///< m/s², every body
  /// Every spring's stiffness becomes factor × its definition's (> 0).
  void set_stiffness_scale(BodyId body, double factor);
  /// Spring `spring`'s stiffness, N/m (> 0).
  void set_spring_stiffness(BodyId body, int spring, double stiffness);
  /// Every spring's damping becomes factor × its definition's (≥ 0).
  void set_damping_scale(BodyId body, double factor);
  /// Spring `spring`'s axial damping, N·s/m (≥ 0).
  void set_spring_damping(BodyId body, int spring, double damping);
  /// The body's viscous drag ν, N·s/m (≥ 0).
  void set_drag(BodyId body, double drag);

  // --- Reading the state ------------------------------------------------------------------

  const WorldSettings& settings() const;           ///< the settings in use
  std::optional<Eigen::Vector3d> gravity() const;  ///< m/s²
  const State& state(BodyId body) const;           ///< the last accepted step
  /// Replaces a body's state (t and step are the world's); restarts multistep integrators and,
  /// under BlowUpPolicy::refuse, clears a refused step. The guard's energy reference is kept.
  /// In a world of one body the state's t and step become the world's; otherwise they are
  /// replaced by the world's.
  void set_state(BodyId body, State state);
  const Model& model(BodyId body) const;  ///< its network as stepped now
  Energy energy(BodyId body) const;       ///< of the current state, J
  /// Last step's contact forces on each particle, N, 3×N: from the supports and from collisions
  /// with bodies (the impulse over the step divided by h); zero elsewhere.
  const Eigen::Matrix3Xd& contact_forces(BodyId body) const;
  int contact_count(BodyId body) const;  ///< particle–collider contacts in the last step
  Residual residual(BodyId body) const;  ///< distance from equilibrium (one force evaluation)
  double omega_max(BodyId body) const;   ///< ω_max at the state it was added in, rad/s

  /// The body's surface triangles (indices of surface vertices).
  const std::vector<std::array<int, 3>>& triangles(BodyId body) const;
  /// Number of surface vertices.
  int surface_vertex_count(BodyId body) const;
  /// Surface vertex positions, m, into `out` (3 floats per vertex, caller-owned, size
  /// 3 · surface_vertex_count; no allocation). `interpolate`: blended by interpolation_alpha().
  void surface_positions(BodyId body, std::span<float> out, bool interpolate = false) const;
  /// Unit per-vertex normals (area-weighted sums of the adjacent triangles' normals) into `out`
  /// (3 floats per vertex, no allocation), for the same positions as surface_positions.
  void surface_normals(BodyId body, std::span<float> out, bool interpolate = false) const;

  // --- One-body conveniences (studies): the only body; std::logic_error otherwise -----------

  const State& state() const;
  void set_state(State state);
  const Model& model() const;
  Energy energy() const;
  const Eigen::Matrix3Xd& contact_forces() const;
  int contact_count() const;
  Residual residual() const;
  double omega_max() const;

  /// Implicit-solver counters, summed over bodies (zero for the explicit integrators).
  const SolverStats& solver_stats() const;
  /// Collision counters between and within bodies, summed over the steps so far (zero when no
  /// body has collisions on).
  const CollisionStats& collision_stats() const;
  /// Evaluations of the forces F(x, v) made by step() so far, summed over bodies: 1 per step
  /// for the Euler schemes, Störmer–Verlet, leapfrog and Taylor-2 (which adds one Jacobian
  /// product), 2 for midpoint and Heun, 4 for rk4, 1 for implicit Euler (its Jacobian assembly
  /// and CG iterations, contact re-solves included, are counted in solver_stats()), 1 for fast
  /// mass-spring (its local/global iterations are counted in solver_stats()).
  /// The explicit schemes and fast mass-spring reuse an evaluation of the last step (Störmer–
  /// Verlet and leapfrog their a(x), the others the accepted state's a(x, v), engine/README.md
  /// §16), so they pay one more after each restart. Diagnostics (residual(), contact_forces()) are
  /// not counted.
  std::int64_t force_evaluations() const;

  // --- Checkpoints (ressort/checkpoint.hpp; engine/README.md §12) ---------------------------

  /// The world's dynamic state now, collisions between bodies included. Throws std::logic_error
  /// if a body has inputs (forces, driven pins, a grab, wind): a checkpoint does not hold them.
  Checkpoint checkpoint() const;
  /// Puts `checkpoint` back into this world, built from the same definitions: the next steps are
  /// bit for bit those of the world it was taken from. Throws std::invalid_argument, changing
  /// nothing, if its integrator, h, bodies, particle counts or collision pairs are not this
  /// world's.
  void restore(const Checkpoint& checkpoint);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ressort
