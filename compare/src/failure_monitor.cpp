#include "ressort/compare/failure_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "ressort/energy.hpp"

#include "text.hpp"

namespace ressort::compare {

namespace {
double diagonal(const Eigen::Matrix3Xd& x) {
  return x.cols() > 0 ? (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm() : 0.0;
}
}  // namespace

// Same formula as World's constructor (engine/src/world.cpp), documented in README's
// "Blow-up guard"; repeated here because the guard is private to the engine.
double guard_energy_scale(const Model& model, const State& initial) {
  const Energy e = compute_energy(model, initial);
  const double size = std::max(1.0, diagonal(initial.x));
  double load = 0.0;
  if (model.gravity) load += model.mass.sum() * model.gravity->norm();
  for (const ConstantForce& c : model.constant_forces) load += c.force.norm();
  return std::max(std::abs(e.total()),
                  e.kinetic + e.elastic + std::abs(e.gravitation) + load * size);
}

FailureMonitor::FailureMonitor(const Model& model, const State& initial, const GuardSettings& guard)
    : guard_(guard) {
  initial_energy_ = compute_energy(model, initial).total();
  energy_scale_ = guard_energy_scale(model, initial);
  initial_diagonal_ = diagonal(initial.x);
}

bool FailureMonitor::check(const State& s, double energy) {
  if (failed()) return false;
  const auto fail = [&](const char* code, const std::string& what) {
    status_ = code;
    message_ = detail::format("step %lld (t = %.6g s): %s", static_cast<long long>(s.step), s.t,
                              what.c_str());
    return false;
  };
  for (Eigen::Index i = 0; i < s.x.cols(); ++i) {
    if (!s.x.col(i).allFinite() || !s.v.col(i).allFinite()) {
      return fail("non-finite", detail::format("particle %ld has a non-finite position or velocity",
                                               static_cast<long>(i)));
    }
    if (s.x.col(i).cwiseAbs().maxCoeff() > guard_.max_coordinate) {
      return fail("out-of-bounds", detail::format("particle %ld is beyond |x| = %g m",
                                                  static_cast<long>(i), guard_.max_coordinate));
    }
  }
  const double d = diagonal(s.x);
  if (d > 10.0 * std::max(initial_diagonal_, 1.0)) {
    return fail("bbox-growth", detail::format("bounding-box diagonal grew from %.3g m to %.3g m",
                                              initial_diagonal_, d));
  }
  if (guard_.energy_factor > 0.0 &&
      energy - initial_energy_ > (guard_.energy_factor - 1.0) * energy_scale_) {
    return fail("energy-rise",
                detail::format("total energy rose from %.6g J to %.6g J", initial_energy_, energy));
  }
  return true;
}

}  // namespace ressort::compare
