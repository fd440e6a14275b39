#include "integrators/integrators.hpp"

namespace ressort {

// Course: "Taylor" — the order-2 Taylor polynomial of x and of v:
//   x(t+h) = x + h v + h²/2 a,   v(t+h) = v + h a + h²/2 ȧ,   ȧ = (∂a/∂x) v + (∂a/∂v) a.
// Without ȧ the scheme is only first order (engine/README.md §3.5). ȧ is a Jacobian-vector product
// of the exact force Jacobians, computed without forming a matrix.
void taylor2_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  dyn.acceleration_derivative(in.x, in.v, in.v, buf.a, buf.b);
  out.x = in.x + h * in.v + (0.5 * h * h) * buf.a;
  out.v = in.v + h * buf.a + (0.5 * h * h) * buf.b;
}

}  // namespace ressort
