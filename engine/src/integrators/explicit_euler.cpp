#include "integrators/integrators.hpp"

namespace ressort {

// Course: "Méthode d'Euler explicite — point de vue animation 3D".
//   a(t) = M⁻¹ f(t, x(t), v(t));  v(t+h) = v(t) + h a(t);  x(t+h) = x(t) + h v(t).
void explicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  out.x = in.x + h * in.v;
  out.v = in.v + h * buf.a;
}

}  // namespace ressort
