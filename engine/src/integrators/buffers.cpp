#include "integrators/integrators.hpp"

namespace ressort {

void Buffers::prepare(Integrator integrator) {
  // Which arrays each scheme of engine/src/integrators/ reads or writes. `a` also holds the
  // world's last force pass of the step (first same as last) for every scheme that starts from
  // a(x, v): all but implicit Euler, Störmer–Verlet and leapfrog.
  const bool uses_multistep = carries_history(integrator);
  bool uses_a = false, uses_b = false, uses_cd = false, uses_stage = false;
  switch (integrator) {
    case Integrator::explicit_euler:
    case Integrator::semi_implicit_euler:
    case Integrator::fast_mass_spring:
      uses_a = true;
      break;
    case Integrator::taylor2:
      uses_a = uses_b = true;
      break;
    case Integrator::midpoint:
    case Integrator::heun:
      uses_a = uses_b = uses_stage = true;
      break;
    case Integrator::rk4:
      uses_a = uses_b = uses_cd = uses_stage = true;
      break;
    case Integrator::stormer_verlet:  // carries_history
    case Integrator::leapfrog:
    case Integrator::implicit_euler:
      break;
  }
  const auto fit = [this](Eigen::Matrix3Xd& m, bool used) {
    const Eigen::Index want = used ? particles : 0;
    if (m.cols() != want) m.resize(3, want);
  };
  fit(a, uses_a);
  fit(b, uses_b);
  fit(c, uses_cd);
  fit(d, uses_cd);
  fit(xs, uses_stage);
  fit(vs, uses_stage || uses_multistep);
  fit(history, uses_multistep);
  fit(next_a, uses_multistep);
  if (!uses_multistep) history_valid = false;
  if (!uses_a) start_valid = false;
}

}  // namespace ressort
