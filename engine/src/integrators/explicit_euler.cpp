#include "integrators/integrators.hpp"
#include "parallel.hpp"

namespace ressort {

// Course: "Méthode d'Euler explicite — point de vue animation 3D".
//   a(t) = M⁻¹ f(t, x(t), v(t));  v(t+h) = v(t) + h a(t);  x(t+h) = x(t) + h v(t).
void explicit_euler_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  const Eigen::Index n = in.x.cols();
  out.x.resize(3, n);
  out.v.resize(3, n);
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.x.middleCols(b, k) = in.x.middleCols(b, k) + h * in.v.middleCols(b, k);
    out.v.middleCols(b, k) = in.v.middleCols(b, k) + h * buf.a.middleCols(b, k);
  });
}

}  // namespace ressort
