#include "integrators/integrators.hpp"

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
  if (!buf.history_valid) {
    dyn.acceleration(in.x, in.v, buf.next_a);
    v_half = in.v + (0.5 * h) * buf.next_a;
    buf.history_valid = true;
  } else {
    v_half += h * buf.next_a;
  }
  out.x = in.x + h * v_half;
  buf.vs = v_half + (0.5 * h) * buf.next_a;
  if (supports.project(in, out.x, buf.vs, h) > 0) buf.history_valid = false;
  dyn.acceleration(out.x, buf.vs, buf.next_a, buf.want_elastic ? &buf.elastic : nullptr);
  out.v = v_half + (0.5 * h) * buf.next_a;
}

}  // namespace ressort
