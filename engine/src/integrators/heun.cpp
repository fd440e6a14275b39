#include "integrators/integrators.hpp"
#include "parallel.hpp"

namespace ressort {

// Heun's method (explicit trapezoidal Runge–Kutta, order 2):
//   S̃ = S + h f(S);   S(t+h) = S + h/2 [f(S) + f(S̃)],   S = [x, v], f(S) = [v, a(x, v)].
// The predictor S̃ is projected onto the supports over h (engine/README.md §8.3).
void heun_step(const Dynamics& dyn, Buffers& buf, const State& in, State& out, double h,
               const contacts::StageSupports& supports) {
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  const Eigen::Index n = in.x.cols();
  // Column by column, so split over the spring pass's threads (parallel.hpp: the same bits).
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    buf.xs.middleCols(b, k) = in.x.middleCols(b, k) + h * in.v.middleCols(b, k);
    buf.vs.middleCols(b, k) = in.v.middleCols(b, k) + h * buf.a.middleCols(b, k);
  });
  supports.project(in, buf.xs, buf.vs, h);
  dyn.acceleration(buf.xs, buf.vs, buf.b);
  out.x.resize(3, n);
  out.v.resize(3, n);
  parallel::for_columns(n, dyn.threads(), [&](Eigen::Index b, Eigen::Index k) {
    out.x.middleCols(b, k) =
        in.x.middleCols(b, k) + (0.5 * h) * (in.v.middleCols(b, k) + buf.vs.middleCols(b, k));
    out.v.middleCols(b, k) =
        in.v.middleCols(b, k) + (0.5 * h) * (buf.a.middleCols(b, k) + buf.b.middleCols(b, k));
  });
}

}  // namespace ressort
