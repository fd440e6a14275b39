#pragma once
// One step of an explicit integrator on the linearized network (engine/README.md §6.1): the
// matrix-free application of the step's amplification matrix, written exactly as the schemes of
// engine/src/integrators/ compute it, with the linear acceleration of LinearNetwork in place of
// a(x, v).

#include <Eigen/Core>

#include "linear_network.hpp"
#include "ressort/integrator.hpp"

namespace ressort::stability {

/// A perturbation of the state: positions (m), velocities (m/s) and, for leapfrog and
/// Störmer–Verlet, the acceleration they carry from the last step (m/s²; their history).
struct LinearState {
  Eigen::Matrix3Xd x, v, a;
};

/// Scratch space of linear_step, sized on first use.
struct LinearWork {
  Eigen::Matrix3Xd a1, a2, a3, a4, x2, v2, x3, v3, x4, v4;
  /// a1 already holds the acceleration at s (the caller's, e.g. from its norm): the schemes
  /// that start from a(x, v) skip that evaluation; linear_step clears it.
  bool a1_valid = false;
};

/// s ← Φ(h) s for `integrator` (an explicit one; not implicit Euler). For leapfrog and
/// Störmer–Verlet, s.v is the half-step velocity v(t − h/2) and s.a the acceleration a(t).
void linear_step(Integrator integrator, const LinearNetwork& net, double h, LinearState& s,
                 LinearWork& w);

}  // namespace ressort::stability
