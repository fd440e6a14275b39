#include "integrators/integrators.hpp"

namespace ressort {

// Explicit midpoint (Runge–Kutta order 2, course: "Runge-Kutta"):
//   S_mid = S + h/2 f(S);   S(t+h) = S + h f(S_mid),   with S = [x, v], f(S) = [v, a(x, v)].
// The stage state is projected onto the supports over h/2 (engine/README.md §8.3).
void midpoint_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
                   const contacts::StageSupports& supports) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  buf.xs = in.x + (0.5 * h) * in.v;
  buf.vs = in.v + (0.5 * h) * buf.a;
  supports.project(in, buf.xs, buf.vs, 0.5 * h);
  dyn.acceleration(buf.xs, buf.vs, buf.b);
  out.x = in.x + h * buf.vs;
  out.v = in.v + h * buf.b;
}

}  // namespace ressort
