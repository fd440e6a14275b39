#pragma once
/// \file
/// A world's dynamic state between two steps, as a value: World::checkpoint() takes it and
/// World::restore() puts it back into a world built from the same definitions, which then takes
/// the same steps bit for bit as the world it came from (engine/README.md §12, "Checkpoints").
/// The engine only fills and reads it; writing it to a file is the caller's business (the
/// `ressort` command's is tools/ressort/checkpoint_file.hpp).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "ressort/integrator.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort {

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
  double guard_reference_energy = 0.0;  ///< the blow-up guard's E_ref, J (guard.hpp)
  double guard_energy_scale = 0.0;      ///< its E_scale, J
  bool rebase_guard = false;            ///< an input did work since the last rebase
  /// Per particle: 1 if it touched a collider in the last step (read by contact_forces()).
  std::vector<std::uint8_t> touched;
  int contacts = 0;                    ///< particle–collider contacts in the last step
  std::int64_t force_evaluations = 0;  ///< F(x, v) evaluations by its steps so far
};

/// The dynamic state of a World: time, counters and every body's state and integrator history,
/// in World::bodies() order. Not in it (the caller rebuilds them the same way): the bodies'
/// definitions and colliders, runtime changes (stiffness, gravity, …) and inputs (forces, driven
/// pins, a grab, the wind); World::checkpoint() refuses a world with inputs or with contact
/// between bodies. The first stage a(x, v) that the explicit schemes reuse (engine/README.md
/// §16) is not kept: recomputed from the state it is the same bits, at the cost of one force
/// evaluation.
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
};

}  // namespace ressort
