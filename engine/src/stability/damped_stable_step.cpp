// The damped stable-step predictor (engine/README.md §6.1): the largest h at which the spectral
// radius of the integrator's one-step map on the linearized network is at most 1, by power
// iteration on that map (applied matrix-free, one step of the scheme on the linear system) and
// bisection on h.
#include <cmath>
#include <cstdint>
#include <limits>

#include "integrators/integrators.hpp"
#include "linear_network.hpp"
#include "linear_step.hpp"
#include "ressort/stability.hpp"

namespace ressort {

namespace {

using stability::LinearNetwork;
using stability::LinearState;
using stability::LinearWork;

// Steps of each power iteration, and the growth rate per step above which a step is unstable.
// A mode of |μ| = 1 + r grows by e^{r n}; starting as ~1e-2 of a random vector (a few hundred
// degrees of freedom), one of r ≥ 2e-3 dominates within the first half of the run and shows in
// the rate of its second half. The rigid motions (|μ| = 1 with a Jordan block: a drift x0 + v t)
// grow only linearly, a rate of ln(7/5) / (n/4) = 7e-4 between the two windows below: below the
// threshold. So a step is judged stable when its worst mode grows by less than 0.15% per step,
// which places the predicted limit at most ~0.3% above the exact one where |μ| crosses 1
// linearly in h (a damping-dominated mode) and far closer where it crosses as √h (an oscillating
// mode: semi-implicit Euler's μ = −1 splits off at hω = 2).
constexpr int kSteps = 2000;
constexpr double kRate = 1e-4;
constexpr double kBlownUp = 60.0;  // ln of a growth that settles it at once (e^60)

class StepMapSearch {
 public:
  StepMapSearch(const Model& model, const Eigen::Matrix3Xd& x, Integrator integrator, double omega)
      : model_(model), net_(model, x), integrator_(integrator), omega_(omega) {
    mass_ = model.mass;
    for (int i = 0; i < model.size(); ++i)
      if (net_.inverse_mass()[i] == 0.0) mass_[i] = 0.0;
  }

  bool damped() const { return net_.damped(); }
  bool carries_acceleration() const { return carries_history(integrator_); }

  // True if no mode of Φ(h) grows faster than kRate per step.
  bool stable(double h) {
    LinearState& s = state_;
    start(s);
    double log_norm = 0.0, first = 0.0, second = 0.0;
    const int quarter = kSteps / 4;
    for (int k = 0; k < kSteps; ++k) {
      stability::linear_step(integrator_, net_, h, s, work_);
      const double norm = energy_norm(s);
      if (!(norm > 0.0) || !std::isfinite(norm)) return norm == 0.0;
      log_norm += std::log(norm);
      if (log_norm > kBlownUp) return false;
      s.x /= norm;
      s.v /= norm;
      s.a /= norm;
      if (!carries_acceleration()) {
        // The norm's a(x, v) is the next step's first stage: the map is linear, so a(x/n, v/n)
        // = a(x, v)/n, up to rounding that does not move the growth rate.
        work_.a1.swap(accel_);
        work_.a1 /= norm;
        work_.a1_valid = true;
      }
      if (k >= 2 * quarter && k < 3 * quarter) first += log_norm;
      if (k >= 3 * quarter) second += log_norm;
    }
    // The mean log-norms of the third and fourth quarters: averaging over many steps smooths
    // the oscillation of the modes on or near the unit circle.
    return (second - first) / (static_cast<double>(quarter) * quarter) <= kRate;
  }

 private:
  // A mass-weighted norm of the velocity and the acceleration a(x, v) / ω_max (leapfrog's own a),
  // nearly constant over an oscillating mode's period (v and a are a quarter period apart).
  // Positions are left out: a neutral motion (a translation, a rotation, a direction without
  // stiffness) keeps its velocity, has a = 0 and drifts in position, a linear growth that is no
  // instability; every mode with μ ≠ 1 has a ≠ 0.
  double energy_norm(const LinearState& s) {
    if (!carries_acceleration()) net_.acceleration(s.x, s.v, accel_);
    const Eigen::Matrix3Xd& a = carries_acceleration() ? s.a : accel_;
    const Eigen::RowVectorXd m = mass_.transpose();
    const double e = (s.v.colwise().squaredNorm().array() * m.array()).sum() +
                     (a.colwise().squaredNorm().array() * m.array()).sum() / (omega_ * omega_);
    return std::sqrt(e);
  }

  // The power iteration's start, the same for every h (regenerated rather than stored: one
  // state less at 256²): a fixed pseudo-random state of the free particles.
  void start(LinearState& s) const {
    const int n = model_.size();
    s.x.resize(3, n);
    s.v.resize(3, n);
    s.a.resize(3, carries_acceleration() ? n : 0);
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    const auto next = [&seed] {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
    };
    for (int i = 0; i < n; ++i) {
      for (int r = 0; r < 3; ++r) {
        const bool free = net_.inverse_mass()[i] > 0.0;
        s.x(r, i) = free ? next() / omega_ : 0.0;
        s.v(r, i) = free ? next() : 0.0;
        // Only leapfrog and Störmer–Verlet carry an acceleration from step to step.
        const double a = free && carries_acceleration() ? next() * omega_ : 0.0;
        if (carries_acceleration()) s.a(r, i) = a;
      }
    }
    // Without pins a translation is a neutral mode that a random start would drift along; the
    // springs' forces are internal (drag only slows it), so a start of zero mean stays so.
    bool pinned = false;
    for (int i = 0; i < n; ++i) pinned = pinned || model_.is_pinned(i);
    if (!pinned && n > 0) {
      const double total = model_.mass.sum();
      for (Eigen::Matrix3Xd* m : {&s.x, &s.v, &s.a}) {
        if (m->cols() == 0) continue;
        const Eigen::Vector3d mean = (*m * model_.mass) / total;
        m->colwise() -= mean;
      }
    }
  }

  const Model& model_;
  LinearNetwork net_;
  Integrator integrator_;
  double omega_;
  LinearState state_;
  LinearWork work_;
  Eigen::VectorXd mass_;
  Eigen::Matrix3Xd accel_;
};

}  // namespace

bool damped_step_is_stable(const Model& model, const Eigen::Matrix3Xd& x, Integrator integrator,
                           double omega_max, double h) {
  if (integrator_is_implicit(integrator)) return true;
  const std::optional<double> undamped = stable_step(integrator, omega_max);
  if (!(omega_max > 0.0)) return !undamped || h <= *undamped;
  StepMapSearch search(model, x, integrator, omega_max);
  if (!search.damped()) return undamped && h <= *undamped;
  return search.stable(h);
}

std::optional<double> damped_stable_step(const Model& model, const Eigen::Matrix3Xd& x,
                                         Integrator integrator, double omega_max) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::optional<double> undamped = stable_step(integrator, omega_max);
  if (integrator_is_implicit(integrator)) return inf;  // §3.9, §3.11: stable at every h
  if (!(omega_max > 0.0)) return undamped;             // no stiffness: nothing oscillates
  StepMapSearch search(model, x, integrator, omega_max);
  // Without damping the undamped limits are the exact ones of §4 (and explicit Euler and the
  // RK2 family grow at every h).
  if (!search.damped()) return undamped;
  // A bracket by factors of 2 from the undamped limit (or leapfrog's), then bisection to 0.5%;
  // the result is the largest step found stable.
  const double guess = undamped.value_or(2.0 / omega_max);
  double lo = guess, hi = guess;
  if (search.stable(guess)) {
    for (int n = 0; (hi *= 2.0), search.stable(hi); ++n) {
      if (n == 20) return inf;  // stable up to 2^20 × the guess: no limit
      lo = hi;
    }
  } else {
    for (int n = 0; (lo /= 2.0), !search.stable(lo); ++n) {
      if (n == 40) return std::nullopt;  // unstable down to 2^-40 × the guess
      hi = lo;
    }
  }
  while (hi / lo > 1.005) {
    const double mid = std::sqrt(lo * hi);
    (search.stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace ressort
