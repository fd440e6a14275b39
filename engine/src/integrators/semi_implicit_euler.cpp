#include "integrators/integrators.hpp"

namespace ressort {

// Course: "Méthode d'Euler semi-implicite — point de vue animation 3D".
//   a(t) = M⁻¹ f(t, x(t), v(t));  v(t+h) = v(t) + h a(t);  x(t+h) = x(t) + h v(t+h).
// Symplectic: on the oscillator it conserves ω²x² − hω²xv + v² (engine/README.md §4).
void semi_implicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out,
                              double h) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  out.v = in.v + h * buf.a;
  out.x = in.x + h * out.v;
}

}  // namespace ressort
