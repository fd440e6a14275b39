#include "linear_step.hpp"

namespace ressort::stability {

void linear_step(Integrator integrator, const LinearNetwork& net, double h, LinearState& s,
                 LinearWork& w) {
  // w.a1 given by the caller holds for the state before this step only.
  const bool given = w.a1_valid;
  w.a1_valid = false;
  switch (integrator) {
    case Integrator::explicit_euler:  // §3.1
      if (!given) net.acceleration(s.x, s.v, w.a1);
      s.x += h * s.v;
      s.v += h * w.a1;
      return;
    case Integrator::semi_implicit_euler:  // §3.2
      if (!given) net.acceleration(s.x, s.v, w.a1);
      s.v += h * w.a1;
      s.x += h * s.v;
      return;
    case Integrator::stormer_verlet:  // §3.3: Δ = h v(t + h/2), the same map as leapfrog
    case Integrator::leapfrog:        // §3.4
      s.v += h * s.a;
      s.x += h * s.v;
      w.v2 = s.v + (0.5 * h) * s.a;  // the predicted velocity damping sees
      net.acceleration(s.x, w.v2, s.a);
      return;
    case Integrator::taylor2:  // §3.5: on a linear system ȧ = a(v, a)
      if (!given) net.acceleration(s.x, s.v, w.a1);
      net.acceleration(s.v, w.a1, w.a2);
      s.x += h * s.v + (0.5 * h * h) * w.a1;
      s.v += h * w.a1 + (0.5 * h * h) * w.a2;
      return;
    case Integrator::midpoint:  // §3.6
      if (!given) net.acceleration(s.x, s.v, w.a1);
      w.x2 = s.x + (0.5 * h) * s.v;
      w.v2 = s.v + (0.5 * h) * w.a1;
      net.acceleration(w.x2, w.v2, w.a2);
      s.x += h * w.v2;
      s.v += h * w.a2;
      return;
    case Integrator::heun:  // §3.7
      if (!given) net.acceleration(s.x, s.v, w.a1);
      w.x2 = s.x + h * s.v;
      w.v2 = s.v + h * w.a1;
      net.acceleration(w.x2, w.v2, w.a2);
      s.x += (0.5 * h) * (s.v + w.v2);
      s.v += (0.5 * h) * (w.a1 + w.a2);
      return;
    case Integrator::rk4:  // §3.8
      if (!given) net.acceleration(s.x, s.v, w.a1);
      w.v2 = s.v + (0.5 * h) * w.a1;
      w.x2 = s.x + (0.5 * h) * s.v;
      net.acceleration(w.x2, w.v2, w.a2);
      w.v3 = s.v + (0.5 * h) * w.a2;
      w.x3 = s.x + (0.5 * h) * w.v2;
      net.acceleration(w.x3, w.v3, w.a3);
      w.x4 = s.x + h * w.v3;
      w.v4 = s.v + h * w.a3;
      net.acceleration(w.x4, w.v4, w.a4);
      s.x += (h / 6.0) * (s.v + 2.0 * w.v2 + 2.0 * w.v3 + w.v4);
      s.v += (h / 6.0) * (w.a1 + 2.0 * w.a2 + 2.0 * w.a3 + w.a4);
      return;
    case Integrator::implicit_euler:
    case Integrator::fast_mass_spring:
      return;  // unconditionally stable: never stepped here
  }
}

}  // namespace ressort::stability
