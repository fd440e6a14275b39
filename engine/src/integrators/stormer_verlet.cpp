#include "integrators/integrators.hpp"
#include "parallel.hpp"

namespace ressort {

// Störmer–Verlet, position form (engine/README.md §3.3): x(t+h) = 2 x(t) − x(t−h) + h² a(t),
// started with x(−h) = x0 − h v0 + h²/2 a0. The recurrence is evaluated in its summed form,
// Δ(t+h) = Δ(t) + h² a(t), x(t+h) = x(t) + Δ(t+h) with Δ(t) = x(t) − x(t−h), which is the same
// scheme with far less round-off: 2x − x_prev cancels digits every step, and the error then grows
// quadratically with the step count (Hairer, Lubich & Wanner, Geometric Numerical Integration,
// §VIII.5). The velocity is not part of the scheme; it is reported as
// v(t+h) = Δ(t+h)/h + h/2 a(t+h), second order, and a(t+h) is kept for the next step, so one
// force evaluation per step. Velocity-dependent forces at t+h see the predicted velocity
// Δ(t+h)/h + h/2 a(t), O(h²) from the true one, which keeps the scheme second order with damping.
//
// With supports the predicted state [x(t+h), Δ(t+h)/h + h/2 a(t)] is projected onto them before
// a(t+h) is evaluated (engine/README.md §8.3); a projection that moved a particle restarts the
// scheme, as a contact does.
void stormer_verlet_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                         const contacts::StageSupports& supports) {
  Eigen::Matrix3Xd& delta = buf.history;
  if (!buf.history_valid) {
    dyn.acceleration(in.x, in.v, buf.next_a);
    delta = h * in.v - (0.5 * h * h) * buf.next_a;  // x0 − x(−h)
    buf.history_valid = true;
  }
  const Eigen::Index n = in.x.cols();
  out.x.resize(3, n);
  out.v.resize(3, n);
  buf.vs.resize(3, n);
  // Column by column, split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    delta.middleCols(b, k) += (h * h) * buf.next_a.middleCols(b, k);  // buf.next_a holds a(t)
    out.x.middleCols(b, k) = in.x.middleCols(b, k) + delta.middleCols(b, k);
    buf.vs.middleCols(b, k) = delta.middleCols(b, k) / h + (0.5 * h) * buf.next_a.middleCols(b, k);
  });
  if (supports.project(in, out.x, buf.vs, h) > 0) buf.history_valid = false;
  dyn.acceleration(out.x, buf.vs, buf.next_a, buf.want_elastic ? &buf.elastic : nullptr);
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.v.middleCols(b, k) = delta.middleCols(b, k) / h + (0.5 * h) * buf.next_a.middleCols(b, k);
  });
}

}  // namespace ressort
