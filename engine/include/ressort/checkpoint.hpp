#pragma once
/// \file
/// A world's dynamic state between two steps, as a value: World::checkpoint() takes it and
/// World::restore() puts it back into a world built from the same definitions, which then takes
/// the same steps bit for bit as the world it came from (engine/README.md §12, "Checkpoints").
/// The engine only fills and reads it; writing it to a file is the caller's business (the
/// `ressort` command's is tools/ressort/checkpoint_file.hpp).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "ressort/collision.hpp"
#include "ressort/integrator.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort {

/// A particle's resting contact with a collider under fast mass-spring and the reaction its
/// iterations carry to the next step (integrators/fast_mass_spring.hpp).
struct SupportReaction {
  int particle = 0;  ///< the body's particle
  int collider = 0;  ///< the world's collider, in the order they were added
  /// The reaction r, N·s² (a position-level impulse: h² times the support's force); zero once
  /// released
  std::array<double, 3> reaction{};
};

/// One body's part of a Checkpoint.
struct BodyCheckpoint {
  State state;  ///< the last accepted step: x (m, 3×N), v (m/s, 3×N), t (s), step
  /// The state before the last step (x m, v m/s), read by contact_forces(), residual() and the
  /// interpolated surface; none right after a start, set_state or an impulse.
  std::optional<State> previous;
  /// Störmer–Verlet's x(t) − x(t − h) (m) or leapfrog's v(t − h/2) (m/s), 3×N; no columns when
  /// the scheme restarts from [x, v] at the next step (other schemes, or after a contact).
  Eigen::Matrix3Xd history;
  /// With `history`: a(t) of the last step's final force pass, m/s², 3×N (it was evaluated at a
  /// predicted velocity, so it cannot be recomputed from `state`).
  Eigen::Matrix3Xd history_acceleration;
  /// Implicit Euler's last Δv over the free particles (m/s, 3 per free particle in particle
  /// order), the conjugate gradient's warm start; empty when it has none.
  Eigen::VectorXd warm_start;
  /// Fast mass-spring's resting contacts of the last step, by particle then collider: the next
  /// step's warm start; empty under other schemes or without colliders.
  std::vector<SupportReaction> support_reactions;
  double guard_reference_energy = 0.0;  ///< the blow-up guard's E_ref, J (guard.hpp)
  double guard_energy_scale = 0.0;      ///< its E_scale, J
  bool rebase_guard = false;            ///< an input did work since the last rebase
  /// Per particle: 1 if it touched a collider in the last step (read by contact_forces()).
  std::vector<std::uint8_t> touched;
  /// Per particle: 1 if a collision with a body or with itself moved it in the last step (read
  /// by contact_forces()); empty for a body whose collision is off (neither with_bodies nor self).
  std::vector<std::uint8_t> collided;
  int contacts = 0;                    ///< particle–collider contacts in the last step
  std::int64_t force_evaluations = 0;  ///< F(x, v) evaluations by its steps so far
};

/// One candidate pair of the collision solver (CollisionCheckpoint) and the impulses its
/// proximity contact accumulated in the last step, which start the next step's (warm start).
struct CollisionPair {
  /// Vertex–triangle: the surface vertex and the triangle; edge–edge: the two edges, first <
  /// second. Numbered over the surfaces of CollisionCheckpoint::bodies in turn (a body's edges
  /// are the unique edges of its triangles, sorted).
  std::array<int, 2> primitives{};
  /// The solve (CollisionCheckpoint::solves counts them) that wrote the impulses, −1 for none;
  /// only those of the last solve warm-start the next.
  std::int64_t solve = -1;
  double normal = 0.0;               ///< accumulated normal impulse λ_n, N·s (≥ 0)
  std::array<double, 3> friction{};  ///< accumulated friction impulse λ_t, N·s
  double recovery = 0.0;  ///< accumulated recovery impulse λ_w (on the positions only), N·s (≥ 0)
};

/// What the collision solver (contact between bodies and of a body with itself) carries from
/// one step to the next: its candidate pairs, in the order its Gauss–Seidel sweeps visit them,
/// with their warm starts, and the loose boxes that decide whether the next step keeps them.
/// Everything else it rebuilds every step.
struct CollisionCheckpoint {
  /// The bodies of the solver's last solve, as indices into Checkpoint::bodies (ascending);
  /// empty before the first (or when one of them was removed since: the next solve starts over).
  std::vector<int> bodies;
  std::int64_t solves = 0;        ///< solves so far (implicit Euler's second projection aside)
  bool candidates_valid = false;  ///< the pairs below are current; else the next solve finds them
  /// With candidates_valid, per surface vertex of `bodies` in turn: its loose box, the corners
  /// lo (x, y, z) then hi, m. A step keeps the pairs while every swept box stays inside its
  /// loose box.
  std::vector<std::array<double, 6>> loose_boxes;
  std::vector<CollisionPair> vertex_triangle;  ///< with candidates_valid: vertex–triangle pairs
  std::vector<CollisionPair> edge_edge;        ///< with candidates_valid: edge–edge pairs
  CollisionStats stats;                        ///< World::collision_stats() so far
};

/// The dynamic state of a World: time, counters, every body's state and integrator history, in
/// World::bodies() order, and the collision solver's pairs and warm starts. Not in it (the caller
/// rebuilds them the same way): the bodies' definitions and colliders, runtime changes
/// (stiffness, gravity, …) and inputs (forces, driven pins, a grab, the wind);
/// World::checkpoint() refuses a world with inputs. The first stage a(x, v) that the explicit
/// schemes reuse (engine/README.md §16) is not kept: recomputed from the state it is the same
/// bits, at the cost of one force evaluation.
struct Checkpoint {
  Integrator integrator = Integrator::semi_implicit_euler;  ///< must be the restoring world's
  double dt = 0.0;                                          ///< h, s; must be the restoring world's
  double time = 0.0;                                        ///< t, s
  std::int64_t step = 0;                                    ///< steps taken
  double time_base = 0.0;  ///< t = time_base + (step − step_base) h, s (since the last set_dt)
  std::int64_t step_base = 0;          ///< the step of time_base
  double accumulator = 0.0;            ///< frame time not yet stepped, s
  SolverStats solver_stats;            ///< the implicit solvers' counters
  std::vector<BodyCheckpoint> bodies;  ///< in World::bodies() order
  CollisionCheckpoint collision;       ///< contact between bodies and of a body with itself
};

}  // namespace ressort
