#pragma once
// An aggregation multigrid V-cycle as conjugate gradients' preconditioner (engine/README.md §16;
// aggregation as in Vaněk, Mandel & Brezina 1996, "Algebraic multigrid by smoothed aggregation
// for second and fourth order elliptic problems", without the prolongator smoothing).
// Jacobi-preconditioned CG needs iterations in proportion to a cloth's side (its condition
// number grows with the particle count); a V-cycle damps the fast error components on each
// level and hands the slow ones to a coarser copy of the system, so the iteration count grows
// slowly as the cloth grows.
//
// Unknowns come in particles of three coordinates. Particles are aggregated on the matrix's
// block graph, each aggregate's three translations are its coarse unknowns, and each coarse
// matrix is the sum of its aggregates' blocks (Pᵀ A P for the piecewise-constant P): the
// aggregates, the coarse patterns and where each fine entry adds are made once per pattern, so
// a step only re-adds values. Every level is stored like implicit Euler's matrix (lower triangle,
// full 3×3 blocks) and multiplied by ConjugateGradient::multiply (chunked, on the body's
// threads, the same bits on every count). The coarsest level is factored (SimplicialLDLT).
// Damped Jacobi before and after each coarse correction keeps the cycle symmetric positive
// definite, as CG needs.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <deque>
#include <vector>

#include "integrators/conjugate_gradient.hpp"

namespace ressort {

class Multigrid {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  /// Builds the hierarchy for A: the lower triangle of a symmetric positive-definite matrix of
  /// 3·n unknowns (particle i's coordinates 3i, 3i+1, 3i+2), compressed, with every diagonal
  /// 3×3 block stored. A is read again by apply() and must outlive it. The aggregates and
  /// patterns are made on the first call and kept while A's pattern is the same.
  void compute(const Matrix& A, int threads);

  /// z = V-cycle(r): an approximation of A⁻¹ r, symmetric positive definite in r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);

  /// Levels of the hierarchy (1: the matrix is small enough to be factored directly).
  int levels() const { return static_cast<int>(levels_.size()) + 1; }

 private:
  struct Level {
    const Matrix* A = nullptr;           // this level's matrix (the input's, or `coarse` above)
    ConjugateGradient product;           // its chunked product
    Eigen::VectorXd inverse_diagonal;    // 1 / A_ii
    double omega = 0.0;                  // damped Jacobi's weight, 4 / (3 ρ(D⁻¹A)) bound
    std::vector<int> aggregate;          // per particle: its coarse particle
    std::vector<int> target;             // per stored entry of A: the coarse entry it adds to
    std::vector<char> twice;             // ... and whether it adds twice (both of a pair's halves)
    Eigen::VectorXd t;                   // A x in the cycle (and the row sums in compute)
    Eigen::VectorXd coarse_b, coarse_x;  // the next level's right side and solution
  };
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x);

  std::vector<Level> levels_;
  std::deque<Matrix> coarse_;  // coarse_[l]: the matrix of level l + 1 (stable addresses)
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower> direct_;
  int threads_ = 1;
  Eigen::Index pattern_size_ = -1;  // nonzeros of the A the hierarchy was made for
};

}  // namespace ressort
