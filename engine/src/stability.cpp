#include "ressort/stability.hpp"

#include <cmath>
#include <limits>

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"

namespace ressort {

namespace {

// w = K y with K = −∂F/∂x linearized at rest: springs contribute k u uᵀ (y_i − y_j) to particle i
// (the Jacobian at ℓ = L0), gravitating pairs their tidal block. y and w are 3×N.
void apply_stiffness(const Model& model, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y,
                     Eigen::Matrix3Xd& w) {
  w.setZero();
  for (const Spring& s : model.springs) {
    const forces::SpringFrame f = forces::spring_frame(x.col(s.i), x.col(s.j), s.rest_length);
    const Eigen::Vector3d wi = s.stiffness * f.u * f.u.dot(y.col(s.i) - y.col(s.j));
    w.col(s.i) += wi;
    w.col(s.j) -= wi;
  }
  if (model.gravitation) {
    Eigen::Matrix3Xd jy = Eigen::Matrix3Xd::Zero(3, x.cols());
    forces::add_gravitation_jacobian_product(*model.gravitation, model.mass, x, y, jy);
    w -= jy;
  }
}

}  // namespace

OmegaMax estimate_omega_max(const Model& model, const Eigen::Matrix3Xd& x, int max_iterations) {
  const int n = model.size();
  OmegaMax out;
  // M^{-1/2}, zero on pinned particles: the iteration runs on the free degrees of freedom of the
  // symmetric matrix M^{-1/2} K M^{-1/2}, which has the eigenvalues of M⁻¹K.
  Eigen::VectorXd inv_sqrt_mass(n);
  for (int i = 0; i < n; ++i)
    inv_sqrt_mass[i] = model.is_pinned(i) ? 0.0 : 1.0 / std::sqrt(model.mass[i]);

  // Gershgorin-type bound (engine/README.md §6):
  // λ_max ≤ max_i (2 Σ_j k_ij + 4 Σ_j G m_i m_j / s³) / m_i.
  Eigen::VectorXd row(n);
  row.setZero();
  for (const Spring& s : model.springs) {
    row[s.i] += 2.0 * s.stiffness;
    row[s.j] += 2.0 * s.stiffness;
  }
  if (model.gravitation) {
    const Gravitation& g = *model.gravitation;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const double s2 = (x.col(j) - x.col(i)).squaredNorm() + g.softening * g.softening;
        if (s2 == 0.0) continue;
        const double t = 4.0 * g.constant * model.mass[i] * model.mass[j] / (s2 * std::sqrt(s2));
        row[i] += t;
        row[j] += t;
      }
    }
  }
  double bound2 = 0.0;
  for (int i = 0; i < n; ++i)
    bound2 = std::max(bound2, row[i] * inv_sqrt_mass[i] * inv_sqrt_mass[i]);
  out.bound = std::sqrt(bound2);

  // Power iteration from a fixed pseudo-random start (deterministic, and not orthogonal to the
  // top mode in practice). The Rayleigh quotient converges to the eigenvalue of largest modulus.
  Eigen::Matrix3Xd y(3, n), w(3, n), z(3, n);
  std::uint64_t seed = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < 3; ++r) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      y(r, i) = (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5) * inv_sqrt_mass[i];
    }
  }
  double lambda = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    const double norm = y.norm();
    if (norm == 0.0) break;
    y /= norm;
    z = y.array().rowwise() * inv_sqrt_mass.transpose().array();
    apply_stiffness(model, x, z, w);
    w.array().rowwise() *= inv_sqrt_mass.transpose().array();
    const double next = (y.array() * w.array()).sum();
    out.iterations = it + 1;
    const bool converged = it > 20 && std::abs(next - lambda) <= 1e-12 * std::abs(next);
    lambda = next;
    y = w;
    if (converged) break;
  }
  out.power_iteration = std::sqrt(std::abs(lambda));
  return out;
}

std::optional<double> stable_step(Integrator integrator, double omega) {
  const double inf = std::numeric_limits<double>::infinity();
  switch (integrator) {
    case Integrator::semi_implicit_euler:
    case Integrator::stormer_verlet:
    case Integrator::leapfrog:
      return omega > 0.0 ? 2.0 / omega : inf;
    case Integrator::rk4:
      return omega > 0.0 ? 2.0 * std::sqrt(2.0) / omega : inf;
    case Integrator::implicit_euler:
    case Integrator::fast_mass_spring:
      return inf;
    case Integrator::explicit_euler:
    case Integrator::midpoint:
    case Integrator::heun:
    case Integrator::taylor2:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace ressort
