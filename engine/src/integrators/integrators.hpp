#pragma once
// One step of each integrator: read `in`, write positions and velocities of `out`.
// Formulas: engine/README.md §3 and the course's "Méthodes d'intégration numérique". No function
// here allocates: every temporary lives in Buffers, sized by Buffers::prepare before the first
// step of a scheme.

#include <Eigen/Core>
#include <cstdint>

#include "contacts/contact_solver.hpp"
#include "dynamics.hpp"
#include "ressort/integrator.hpp"
#include "ressort/state.hpp"

namespace ressort {

/// True for the schemes that carry a history from step to step (Störmer–Verlet's x(t − h),
/// leapfrog's v(t − h/2), each with the a(t) of its last force pass).
inline bool carries_history(Integrator integrator) {
  return integrator == Integrator::stormer_verlet || integrator == Integrator::leapfrog;
}

/// Work arrays of the explicit integrators (3×N each) and the history of the multistep ones.
/// Only the arrays of the scheme in use are allocated (prepare): semi-implicit Euler holds one,
/// rk4 six (engine/README.md §16, "Memory").
struct Buffers {
  explicit Buffers(int n) : particles(n) {}
  /// Sizes the arrays `integrator` uses to 3×N and releases the others; a no-op when they are
  /// already so (called before every step: no allocation in steady state).
  void prepare(Integrator integrator);
  int particles;
  Eigen::Matrix3Xd a, b, c, d;  // stage accelerations / derivatives
  Eigen::Matrix3Xd xs, vs;      // stage positions and velocities
  // Störmer–Verlet keeps x(t − h), leapfrog v(t − h/2); both reuse a(t) computed at the end of
  // the previous step. Invalid after a restart (new state, new h, new integrator).
  Eigen::Matrix3Xd history;
  Eigen::Matrix3Xd next_a;
  bool history_valid = false;
  // First same as last (engine/README.md §16): after an accepted step `a` holds a(x, v) of the
  // new state, evaluated by the world's last force pass of the step (with the guard's elastic
  // energy); the schemes that start from a(x, v) reuse it while the dynamics' generation is the
  // same (no input changed the forces since).
  bool start_valid = false;
  std::uint64_t start_generation = 0;
  bool has_start(const Dynamics& dyn) const {
    return start_valid && start_generation == dyn.generation();
  }
  // Störmer–Verlet and leapfrog: the springs' energy at out.x from their end-of-step evaluation,
  // J, computed when want_elastic (the guard's energy check is on).
  bool want_elastic = false;
  double elastic = 0.0;
};

// The multistage and multistep schemes project their stage states onto the supports
// (engine/README.md §8.3): `supports` does nothing in a world without colliders.
void explicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h);
void semi_implicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out,
                              double h);
void stormer_verlet_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                         const contacts::StageSupports& supports);
void leapfrog_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                   const contacts::StageSupports& supports);
void taylor2_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h);
void midpoint_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                   const contacts::StageSupports& supports);
void heun_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
               const contacts::StageSupports& supports);
void rk4_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
              const contacts::StageSupports& supports);

}  // namespace ressort
