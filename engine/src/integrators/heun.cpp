#include "integrators/integrators.hpp"

namespace ressort {

// Heun's method (explicit trapezoidal Runge–Kutta, order 2):
//   S̃ = S + h f(S);   S(t+h) = S + h/2 [f(S) + f(S̃)],   S = [x, v], f(S) = [v, a(x, v)].
// The predictor S̃ is projected onto the supports over h (engine/README.md §8.3).
void heun_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
               const contacts::StageSupports& supports) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  buf.xs = in.x + h * in.v;
  buf.vs = in.v + h * buf.a;
  supports.project(in, buf.xs, buf.vs, h);
  dyn.acceleration(buf.xs, buf.vs, buf.b);
  out.x = in.x + (0.5 * h) * (in.v + buf.vs);
  out.v = in.v + (0.5 * h) * (buf.a + buf.b);
}

}  // namespace ressort
