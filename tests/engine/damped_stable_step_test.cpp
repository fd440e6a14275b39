// The damped stable-step predictor (engine/README.md §6.1) against exact limits: the damped
// oscillator's analytic ones (§5) and the spectral radius of each scheme's one-step matrix, built
// densely here from M, K and D — independently of the predictor's matrix-free steps — for a
// damped chain of masses alternating by 1e3.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>

#include "ressort/ressort.hpp"

namespace ressort {
namespace {

// A chain along x: particle 0 pinned at the origin, particles 1..n at rest length 0.1 m apart,
// springs (k, c) between neighbours, masses m[i]. Only the axial motion has stiffness and
// damping; the transverse one is neutral (|μ| = 1), which the predictor must not take for growth.
struct Chain {
  std::vector<double> mass;  // kg, mass[0] is the pin's
  double k = 100.0;          // N/m
  std::vector<double> c;     // N·s/m per spring
  Model model() const {
    Model m;
    const int n = static_cast<int>(mass.size());
    m.mass = Eigen::Map<const Eigen::VectorXd>(mass.data(), n);
    m.pinned.assign(static_cast<std::size_t>(n), false);
    m.pinned[0] = true;
    for (int i = 0; i + 1 < n; ++i)
      m.springs.push_back({i, i + 1, 0.1, k, c[static_cast<std::size_t>(i)]});
    return m;
  }
  Eigen::Matrix3Xd x() const {
    Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(mass.size()));
    for (Eigen::Index i = 0; i < x.cols(); ++i) x(0, i) = 0.1 * static_cast<double>(i);
    return x;
  }
  // The axial first-order matrix A = [[0, I], [−M⁻¹K, −M⁻¹D]] of the free particles.
  Eigen::MatrixXd a_matrix() const {
    const int n = static_cast<int>(mass.size()) - 1;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), D = Eigen::MatrixXd::Zero(n, n);
    for (int s = 0; s < n; ++s) {  // spring s joins particles s and s + 1 (free index s − 1, s)
      const double cs = c[static_cast<std::size_t>(s)];
      for (const auto& [mat, v] : {std::pair{&K, k}, std::pair{&D, cs}}) {
        (*mat)(s, s) += v;
        if (s > 0) {
          (*mat)(s - 1, s - 1) += v;
          (*mat)(s - 1, s) -= v;
          (*mat)(s, s - 1) -= v;
        }
      }
    }
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    for (int i = 0; i < n; ++i) {
      const double m = mass[static_cast<std::size_t>(i) + 1];
      A.block(n + i, 0, 1, n) = -K.row(i) / m;
      A.block(n + i, n, 1, n) = -D.row(i) / m;
    }
    return A;
  }
};

// The one-step matrix of each scheme on ṡ = A s (s = [x, v]; leapfrog's on [x, v(t − h/2), a(t)]),
// written from engine/README.md §3.
Eigen::MatrixXd step_matrix(Integrator integrator, const Eigen::MatrixXd& A, double h) {
  const Eigen::Index n2 = A.rows(), n = n2 / 2;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n2, n2), Z = h * A;
  switch (integrator) {
    case Integrator::explicit_euler:
      return I + Z;
    case Integrator::midpoint:
    case Integrator::heun:
    case Integrator::taylor2:
      return I + Z + Z * Z / 2.0;
    case Integrator::rk4:
      return I + Z + Z * Z / 2.0 + Z * Z * Z / 6.0 + Z * Z * Z * Z / 24.0;
    case Integrator::semi_implicit_euler: {
      // v' = v + h (C x + B v), x' = x + h v' with C, B the lower blocks of A.
      const Eigen::MatrixXd C = A.bottomLeftCorner(n, n), B = A.bottomRightCorner(n, n);
      const Eigen::MatrixXd In = Eigen::MatrixXd::Identity(n, n);
      Eigen::MatrixXd P(n2, n2);
      P << In + h * h * C, h * (In + h * B), h * C, In + h * B;
      return P;
    }
    case Integrator::leapfrog:
    case Integrator::stormer_verlet: {
      // vh' = vh + h a; x' = x + h vh'; a' = C x' + B (vh' + h/2 a), the predicted velocity.
      const Eigen::MatrixXd C = A.bottomLeftCorner(n, n), B = A.bottomRightCorner(n, n);
      const Eigen::MatrixXd In = Eigen::MatrixXd::Identity(n, n), O = Eigen::MatrixXd::Zero(n, n);
      Eigen::MatrixXd X(n, 3 * n), V(n, 3 * n), Vp(n, 3 * n), P(3 * n, 3 * n);
      X << In, h * In, h * h * In;
      V << O, In, h * In;
      Vp << O, In, 1.5 * h * In;
      P << X, V, C * X + B * Vp;
      return P;
    }
    case Integrator::implicit_euler:
    case Integrator::fast_mass_spring:
      break;
  }
  return I;
}

double spectral_radius(const Eigen::MatrixXd& P) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(P, false).eigenvalues().cwiseAbs().maxCoeff();
}

// The exact limit: the first h at which ρ(Φ(h)) exceeds 1, by a scan of 0.2% steps from below
// (the limits here are far above the start) refined by bisection to 1e-6.
double exact_limit(const std::function<double(double)>& rho, double h_start) {
  double lo = h_start;
  while (rho(lo * 1.002) <= 1.0 + 1e-12) lo *= 1.002;
  double hi = lo * 1.002;
  while (hi / lo > 1.0 + 1e-6) {
    const double mid = std::sqrt(lo * hi);
    (rho(mid) <= 1.0 + 1e-12 ? lo : hi) = mid;
  }
  return lo;
}

double predicted(const Chain& chain, Integrator integrator) {
  const Model model = chain.model();
  const double omega = estimate_omega_max(model, chain.x()).power_iteration;
  const std::optional<double> h = damped_stable_step(model, chain.x(), integrator, omega);
  EXPECT_TRUE(h.has_value()) << integrator_name(integrator);
  return h.value_or(0.0);
}

const Integrator kExplicit[] = {Integrator::explicit_euler, Integrator::semi_implicit_euler,
                                Integrator::leapfrog,       Integrator::stormer_verlet,
                                Integrator::taylor2,        Integrator::midpoint,
                                Integrator::heun,           Integrator::rk4};
// The schemes with an undamped limit, which the predictor resolves to its stated accuracy.
// Explicit Euler and the RK2 family are left out: their damped limit lies where |μ| exceeds 1 by
// only ~2ζ²ε per step at a step ε above it (y = 2ζ for explicit Euler), too slow a growth for
// 2000 steps of power iteration to see against the slow modes' own oscillation; their prediction
// is a few percent off (engine/README.md §6.1).
const Integrator kWithLimit[] = {Integrator::semi_implicit_euler, Integrator::leapfrog,
                                 Integrator::stormer_verlet, Integrator::rk4};

// The bisection returns the stable end of a bracket of 0.5% (up to 0.5% below), and a mode
// growing by less than 0.15% per step is accepted as stable (at most ~0.3% above where |μ|
// crosses 1 linearly in h): within [−0.6%, +0.4%] of the exact limit.
void expect_near_exact(double p, double exact, const char* what) {
  EXPECT_GE(p, exact * (1.0 - 0.006)) << what;
  EXPECT_LE(p, exact * (1.0 + 0.004)) << what;
}

// One damped spring, k = 100 N/m, m = 1 kg (ω = 10 rad/s), at ζ = 0.05 (light), 0.5 and 1.5
// (over-damped): semi-implicit Euler's y < 2(√(1 + ζ²) − ζ)
// (engine/README.md §5), and each scheme's exact limit from its 2×2 (3×3) matrix.
TEST(DampedStableStep, MatchesTheDampedOscillator) {
  for (const double zeta : {0.05, 0.5, 1.5}) {
    const Chain chain{{1.0, 1.0}, 100.0, {2.0 * zeta * 10.0}};
    const Eigen::MatrixXd A = chain.a_matrix();
    SCOPED_TRACE(zeta);
    expect_near_exact(predicted(chain, Integrator::semi_implicit_euler),
                      2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / 10.0, "sie");
    for (const Integrator i : kWithLimit) {
      const double exact =
          exact_limit([&](double h) { return spectral_radius(step_matrix(i, A, h)); }, 1e-4);
      expect_near_exact(predicted(chain, i), exact, integrator_name(i).data());
    }
  }
}

// A chain of 12 free particles alternating 1 g and 1 kg (mass ratio 1e3), k = 100 N/m, with
// dashpots that differ spring to spring (c from 0.01 to 0.12 N·s/m: no modal decoupling, §6.1).
// The small masses' c/m (10 to 120 s⁻¹) against ω_max ≈ 447 rad/s makes damping matter.
TEST(DampedStableStep, MatchesTheExactSpectralRadiusOnAMassRatioChain) {
  Chain chain;
  chain.mass.push_back(1.0);
  for (int i = 0; i < 12; ++i) {
    chain.mass.push_back(i % 2 == 0 ? 1e-3 : 1.0);
    chain.c.push_back(0.01 * (1 + i));
  }
  const Eigen::MatrixXd A = chain.a_matrix();
  for (const Integrator i : kWithLimit) {
    const double exact =
        exact_limit([&](double h) { return spectral_radius(step_matrix(i, A, h)); }, 1e-6);
    expect_near_exact(predicted(chain, i), exact, integrator_name(i).data());
  }
}

// The one-step test the run's warning uses agrees with the exact limit on either side of it (the
// predictor's accuracy, [−0.6%, +0.4%], leaves 1% each way to spare).
TEST(DampedStableStep, OneStepTestAgreesWithTheExactLimit) {
  for (const double zeta : {0.05, 0.5, 1.5}) {
    const Chain chain{{1.0, 1.0}, 100.0, {2.0 * zeta * 10.0}};
    const Eigen::MatrixXd A = chain.a_matrix();
    const Model model = chain.model();
    for (const Integrator i : kWithLimit) {
      const double exact =
          exact_limit([&](double h) { return spectral_radius(step_matrix(i, A, h)); }, 1e-4);
      EXPECT_TRUE(damped_step_is_stable(model, chain.x(), i, 10.0, 0.99 * exact))
          << zeta << " " << integrator_name(i);
      EXPECT_FALSE(damped_step_is_stable(model, chain.x(), i, 10.0, 1.01 * exact))
          << zeta << " " << integrator_name(i);
    }
  }
  const Chain undamped{{1.0, 1.0}, 100.0, {0.0}};
  EXPECT_TRUE(damped_step_is_stable(undamped.model(), undamped.x(), Integrator::semi_implicit_euler,
                                    10.0, 0.199));
  EXPECT_FALSE(damped_step_is_stable(undamped.model(), undamped.x(),
                                     Integrator::semi_implicit_euler, 10.0, 0.201));
  // Explicit Euler grows every undamped mode, at any step (§4).
  EXPECT_FALSE(damped_step_is_stable(undamped.model(), undamped.x(), Integrator::explicit_euler,
                                     10.0, 1e-6));
  EXPECT_TRUE(
      damped_step_is_stable(undamped.model(), undamped.x(), Integrator::implicit_euler, 10.0, 1e3));
}

// Implicit Euler is unconditionally stable (§6.1); without damping the prediction is §4's.
TEST(DampedStableStep, ImplicitEulerAndUndampedNetworks) {
  const Chain damped{{1.0, 1.0}, 100.0, {1.0}}, undamped{{1.0, 1.0}, 100.0, {0.0}};
  EXPECT_TRUE(std::isinf(
      *damped_stable_step(damped.model(), damped.x(), Integrator::implicit_euler, 10.0)));
  for (const Integrator i : kExplicit) {
    EXPECT_EQ(damped_stable_step(undamped.model(), undamped.x(), i, 10.0), stable_step(i, 10.0))
        << integrator_name(i);
  }
}

}  // namespace
}  // namespace ressort
