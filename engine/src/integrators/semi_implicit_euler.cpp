#include "integrators/integrators.hpp"
#include "parallel.hpp"

namespace ressort {

// Course: "Méthode d'Euler semi-implicite — point de vue animation 3D".
//   a(t) = M⁻¹ f(t, x(t), v(t));  v(t+h) = v(t) + h a(t);  x(t+h) = x(t) + h v(t+h).
// Symplectic: on the oscillator it conserves ω²x² − hω²xv + v² (engine/README.md §4).
void semi_implicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out,
                              double h) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  const Eigen::Index n = in.x.cols();
  out.x.resize(3, n);
  out.v.resize(3, n);
  // Column by column, so split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.v.middleCols(b, k) = in.v.middleCols(b, k) + h * buf.a.middleCols(b, k);
    out.x.middleCols(b, k) = in.x.middleCols(b, k) + h * out.v.middleCols(b, k);
  });
}

}  // namespace ressort
