#pragma once
// Preconditioned conjugate gradients on a symmetric matrix stored as its lower triangle, with
// the reductions (dot products, squared norms) summed in an order fixed by the source rather
// than by the SIMD width: Eigen's own ConjugateGradient sums them in packets of 2 on a portable
// x86-64 build and of 4 with AVX, so a tuned build's implicit Euler took other steps
// (engine/README.md §11). The algorithm, the stopping test and the reported error are those of
// Eigen's conjugate_gradient() (Saad, "Iterative Methods for Sparse Linear Systems", alg. 9.1),
// so iteration counts and tolerances mean what they meant.

#include <Eigen/SparseCore>
#include <cmath>
#include <limits>

namespace ressort {

/// Σ a_i b_i over four interleaved partial sums (i mod 4) added as (s0 + s1) + (s2 + s3): the
/// same bits on every build, and four independent chains the compiler may keep in one register.
inline double ordered_dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.size();
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int k = 0; k < 4; ++k) s[k] += a[i + k] * b[i + k];
  }
  for (int k = 0; i < n; ++i, ++k) s[k] += a[i] * b[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

/// What a solve did: iterations taken and the relative residual |A x − b| / |b| reached.
struct CgResult {
  int iterations = 0;
  double error = 0.0;
  bool converged = false;  ///< error ≤ tolerance
};

/// Solves A x = b from the guess in `x` (A: the lower triangle of a symmetric positive-definite
/// matrix), until |r|² < tolerance² |b|² or `max_iterations`. `precond.solve(r)` applies the
/// preconditioner (Eigen's DiagonalPreconditioner or IncompleteCholesky, already computed).
template <typename Preconditioner>
CgResult conjugate_gradient(const Eigen::SparseMatrix<double>& A, const Preconditioner& precond,
                            const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                            int max_iterations) {
  CgResult result;
  const auto product = [&](const Eigen::VectorXd& p) -> Eigen::VectorXd {
    return A.selfadjointView<Eigen::Lower>() * p;
  };
  const double b2 = ordered_dot(b, b);
  if (b2 == 0.0) {
    x.setZero();
    result.converged = true;
    return result;
  }
  const double threshold = std::max(tolerance * tolerance * b2, std::numeric_limits<double>::min());
  Eigen::VectorXd r = b - product(x);
  double r2 = ordered_dot(r, r);
  if (r2 < threshold) {
    result.error = std::sqrt(r2 / b2);
    result.converged = result.error <= tolerance;
    return result;
  }
  Eigen::VectorXd p = precond.solve(r);
  Eigen::VectorXd z(b.size()), Ap(b.size());
  double rz = ordered_dot(r, p);
  int i = 0;
  while (i < max_iterations) {
    Ap.noalias() = A.selfadjointView<Eigen::Lower>() * p;
    const double alpha = rz / ordered_dot(p, Ap);
    x += alpha * p;
    r -= alpha * Ap;
    r2 = ordered_dot(r, r);
    if (r2 < threshold) break;
    z = precond.solve(r);
    const double rz_old = rz;
    rz = ordered_dot(r, z);
    p = z + (rz / rz_old) * p;
    ++i;
  }
  result.iterations = i;
  result.error = std::sqrt(r2 / b2);
  result.converged = result.error <= tolerance;
  return result;
}

}  // namespace ressort
