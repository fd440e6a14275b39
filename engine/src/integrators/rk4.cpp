#include "integrators/integrators.hpp"

namespace ressort {

// Classic fourth-order Runge–Kutta on S = [x, v], f(S) = [v, a(x, v)] (course: "Runge-Kutta").
// The position slopes of stages 2–4 are the previous stage's velocities, so only the four
// accelerations and three stage velocities need storage:
//   k1 = [v, a(x, v)]
//   k2 = [v2, a(x + h/2 v, v2)],          v2 = v + h/2 a1
//   k3 = [v3, a(x + h/2 v2, v3)],         v3 = v + h/2 a2
//   k4 = [v4, a(x + h v3, v4)],           v4 = v + h a3
//   S(t+h) = S + h/6 (k1 + 2 k2 + 2 k3 + k4)
//
// With supports every stage state is projected onto them over the part of the step it covers
// (engine/README.md §8.3), so a stage never evaluates the springs of a particle that has fallen
// through a support: a body at rest on a support is then a fixed point of the step.
void rk4_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
              const contacts::StageSupports& supports) {
  const double h2 = 0.5 * h;
  // Stage 1.
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  // Stage 2: out.x/out.v accumulate the weighted slopes as we go.
  buf.vs = in.v + h2 * buf.a;
  buf.xs = in.x + h2 * in.v;
  supports.project(in, buf.xs, buf.vs, h2);
  out.x = in.v + 2.0 * buf.vs;
  dyn.acceleration(buf.xs, buf.vs, buf.b);
  // Stage 3.
  buf.xs = in.x + h2 * buf.vs;
  buf.vs = in.v + h2 * buf.b;
  supports.project(in, buf.xs, buf.vs, h2);
  out.x += 2.0 * buf.vs;
  dyn.acceleration(buf.xs, buf.vs, buf.c);
  // Stage 4.
  buf.xs = in.x + h * buf.vs;
  buf.vs = in.v + h * buf.c;
  supports.project(in, buf.xs, buf.vs, h);
  out.x += buf.vs;
  dyn.acceleration(buf.xs, buf.vs, buf.d);
  out.x = in.x + (h / 6.0) * out.x;
  out.v = in.v + (h / 6.0) * (buf.a + 2.0 * buf.b + 2.0 * buf.c + buf.d);
}

}  // namespace ressort
