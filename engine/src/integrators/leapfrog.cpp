#include "integrators/integrators.hpp"
#include "parallel.hpp"

namespace ressort {

// Course: "Méthode de leapfrog — point de vue animation 3D".
//   start:  v(h/2) = v(0) + h/2 a(0)
//   step:   v(t + h/2) = v(t − h/2) + h a(t);   x(t + h) = x(t) + h v(t + h/2)
//   report: v(t + h) = v(t + h/2) + h/2 a(t + h)
// The course writes a(t) in the last line; a(t + h) is the next step's force, so it costs nothing
// and keeps the reported velocity second order (engine/README.md §3.4). Velocity-dependent forces
// (damping) at t + h see the predicted velocity v(t + h/2) + h/2 a(t), O(h²) from v(t + h):
// with v(t + h/2) alone the damped scheme would drop to first order.
// With supports the predicted state [x(t + h), v(t + h/2) + h/2 a(t)] is projected onto them before
// a(t + h) is evaluated (engine/README.md §8.3); a projection that moved a particle restarts the
// scheme, as a contact does.
void leapfrog_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                   const contacts::StageSupports& supports) {
  Eigen::Matrix3Xd& v_half = buf.history;
  const bool advance = buf.history_valid;  // v(t − h/2) to v(t + h/2) below
  if (!advance) {
    dyn.acceleration(in.x, in.v, buf.next_a);
    v_half = in.v + (0.5 * h) * buf.next_a;
    buf.history_valid = true;
  }
  const Eigen::Index n = in.x.cols();
  out.x.resize(3, n);
  out.v.resize(3, n);
  buf.vs.resize(3, n);
  // Column by column, split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    if (advance) v_half.middleCols(b, k) += h * buf.next_a.middleCols(b, k);
    out.x.middleCols(b, k) = in.x.middleCols(b, k) + h * v_half.middleCols(b, k);
    buf.vs.middleCols(b, k) = v_half.middleCols(b, k) + (0.5 * h) * buf.next_a.middleCols(b, k);
  });
  if (supports.project(in, out.x, buf.vs, h) > 0) buf.history_valid = false;
  dyn.acceleration(out.x, buf.vs, buf.next_a, buf.want_elastic ? &buf.elastic : nullptr);
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.v.middleCols(b, k) = v_half.middleCols(b, k) + (0.5 * h) * buf.next_a.middleCols(b, k);
  });
}

}  // namespace ressort
