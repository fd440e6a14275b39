#pragma once
// Preconditioned conjugate gradients on a symmetric matrix stored as its lower triangle, with
// every pass split in chunks of a fixed size and every sum taken in an order fixed by those
// chunks, never by the thread count or the SIMD width: Eigen's own ConjugateGradient sums its dot
// products in packets of 2 on a portable x86-64 build and of 4 with AVX, so a tuned build's
// implicit Euler took other steps (engine/README.md §11), and its product with a lower triangle
// is one scatter loop that no thread can share. The algorithm, the stopping test and the
// reported error are those of Eigen's conjugate_gradient() (Saad, "Iterative Methods for Sparse
// Linear Systems", alg. 9.1), so iteration counts and tolerances mean what they meant
// (engine/README.md §16: the chunks, and why the bits are Eigen's on a banded matrix).

#include <Eigen/SparseCore>
#include <functional>
#include <vector>

namespace ressort {

/// Σ term(i) over [begin, end) in four interleaved partial sums (i − begin mod 4) added as
/// (s0 + s1) + (s2 + s3): the same bits on every build, and four independent chains the
/// compiler may keep in one register.
template <class Term>
double ordered_sum(Eigen::Index begin, Eigen::Index end, Term&& term) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Index i = begin;
  for (; i + 4 <= end; i += 4) {
    for (int k = 0; k < 4; ++k) s[k] += term(i + k);
  }
  for (int k = 0; i < end; ++i, ++k) s[k] += term(i);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

/// Σ a_i b_i over [begin, end), as ordered_sum adds.
inline double ordered_dot(const double* a, const double* b, Eigen::Index begin, Eigen::Index end) {
  return ordered_sum(begin, end, [&](Eigen::Index i) { return a[i] * b[i]; });
}

/// What a solve did: iterations taken and the relative residual |A x − b| / |b| reached.
struct CgResult {
  int iterations = 0;
  double error = 0.0;
  bool converged = false;  ///< error ≤ tolerance
};

/// Conjugate gradients on one sparsity pattern: A (compressed, column-major) holds the lower
/// triangle of a symmetric positive-definite matrix, every diagonal entry included (entries
/// above the diagonal may be stored: they are not read). The pattern is read once; the values
/// may change between solves. Unknowns are split in chunks of 3 · parallel::kChunk (the
/// particle chunks): each pass runs chunk by chunk on up to `threads` threads, and a chunk's
/// result never depends on which thread computed it, so every thread count gives the same bits.
class ConjugateGradient {
 public:
  using Matrix = Eigen::SparseMatrix<double>;
  /// z = P⁻¹ r for a preconditioner P (on one thread: incomplete Cholesky's triangular solves).
  using Preconditioner = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;

  ConjugateGradient() = default;
  /// Reads A's pattern: each column's diagonal entry and the entries below its chunk.
  explicit ConjugateGradient(const Matrix& A);

  /// Solves A x = b from the guess in `x`, until |r|² < tolerance² |b|² or `max_iterations`,
  /// preconditioned by `precondition`, or by Jacobi (the inverse of A's diagonal, as Eigen's
  /// DiagonalPreconditioner: 1 where the diagonal is 0) when it is empty.
  CgResult solve(const Matrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                 int max_iterations, int threads, const Preconditioner& precondition = {});

  /// y = A p (A symmetric, from its lower triangle).
  void multiply(const Matrix& A, const Eigen::VectorXd& p, Eigen::VectorXd& y, int threads);
  /// Σ a_i b_i: each chunk's ordered_dot, the chunks' sums added in chunk order.
  double dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int threads);

 private:
  // The product in two passes. Below: each chunk scatters its columns' entries whose rows lie
  // past the chunk into its own buffer (`below_` from below_first_[c], rows from the chunk's
  // end). Within: each chunk starts its rows from the buffers of the earlier chunks reaching
  // them (in chunk order), then scatters and gathers within its columns as Eigen's product
  // does. `before_below` runs on a chunk's columns just before it scatters them (p's update).
  template <class BeforeBelow, class AfterWithin>
  void product(const Matrix& A, const Eigen::VectorXd& p, Eigen::VectorXd& y, int threads,
               BeforeBelow&& before_below, AfterWithin&& after_within);
  void within_block(const int* outer, const int* inner, const double* value, const double* in,
                    double* out, Eigen::Index j) const;
  double sum(const std::vector<double>& per_chunk) const;

  Eigen::Index n_ = 0;
  bool blocked_ = false;       // the pattern is made of 3×3 blocks: columns taken three at a time
  std::vector<int> diagonal_;  // per column: index of its first entry on or below the diagonal
  std::vector<int> past_chunk_;            // per column: index of its first entry below its chunk
  std::vector<Eigen::Index> below_first_;  // per chunk: offset in below_ (chunks + 1 entries)
  std::vector<Eigen::Index> below_end_;    // per chunk: one past the last row it reaches
  Eigen::VectorXd below_;
  Eigen::VectorXd inverse_diagonal_, r_, z_, p_, ap_;
  std::vector<double> s1_, s2_;  // per-chunk partial sums
};

}  // namespace ressort
