#include "integrators/integrators.hpp"
#include "parallel.hpp"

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
  const Eigen::Index n = in.x.cols();
  out.x.resize(3, n);
  out.v.resize(3, n);
  // Each combination column by column, so split over the spring pass's threads (parallel.hpp:
  // the same bits).
  const auto columns = [&](auto&& f) { parallel::for_columns(n, dyn.threads(), f); };
  // Stage 1.
  if (!buf.has_start(dyn)) dyn.acceleration(in.x, in.v, buf.a);
  // Stage 2: out.x/out.v accumulate the weighted slopes as we go.
  columns([&](Eigen::Index b, Eigen::Index k) {
    buf.vs.middleCols(b, k) = in.v.middleCols(b, k) + h2 * buf.a.middleCols(b, k);
    buf.xs.middleCols(b, k) = in.x.middleCols(b, k) + h2 * in.v.middleCols(b, k);
  });
  supports.project(in, buf.xs, buf.vs, h2);
  columns([&](Eigen::Index b, Eigen::Index k) {
    out.x.middleCols(b, k) = in.v.middleCols(b, k) + 2.0 * buf.vs.middleCols(b, k);
  });
  dyn.acceleration(buf.xs, buf.vs, buf.b);
  // Stage 3.
  columns([&](Eigen::Index b, Eigen::Index k) {
    buf.xs.middleCols(b, k) = in.x.middleCols(b, k) + h2 * buf.vs.middleCols(b, k);
    buf.vs.middleCols(b, k) = in.v.middleCols(b, k) + h2 * buf.b.middleCols(b, k);
  });
  supports.project(in, buf.xs, buf.vs, h2);
  columns([&](Eigen::Index b, Eigen::Index k) {
    out.x.middleCols(b, k) += 2.0 * buf.vs.middleCols(b, k);
  });
  dyn.acceleration(buf.xs, buf.vs, buf.c);
  // Stage 4.
  columns([&](Eigen::Index b, Eigen::Index k) {
    buf.xs.middleCols(b, k) = in.x.middleCols(b, k) + h * buf.vs.middleCols(b, k);
    buf.vs.middleCols(b, k) = in.v.middleCols(b, k) + h * buf.c.middleCols(b, k);
  });
  supports.project(in, buf.xs, buf.vs, h);
  columns(
      [&](Eigen::Index b, Eigen::Index k) { out.x.middleCols(b, k) += buf.vs.middleCols(b, k); });
  dyn.acceleration(buf.xs, buf.vs, buf.d);
  columns([&](Eigen::Index b, Eigen::Index k) {
    out.x.middleCols(b, k) = in.x.middleCols(b, k) + (h / 6.0) * out.x.middleCols(b, k);
    out.v.middleCols(b, k) =
        in.v.middleCols(b, k) + (h / 6.0) * (buf.a.middleCols(b, k) + 2.0 * buf.b.middleCols(b, k) +
                                             2.0 * buf.c.middleCols(b, k) + buf.d.middleCols(b, k));
  });
}

}  // namespace ressort
