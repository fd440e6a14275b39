#pragma once
// A smoothed-aggregation algebraic multigrid V-cycle as conjugate gradients' preconditioner
// (Vaněk, Mandel & Brezina 1996, "Algebraic multigrid by smoothed aggregation for second and
// fourth order elliptic problems"; engine/README.md §16). Jacobi-preconditioned CG needs
// iterations in proportion to a cloth's side (its condition number grows with the particle
// count); a V-cycle smooths the fast error components on each level and hands the slow ones to a
// coarser copy of the system, so the iteration count stays nearly constant as the cloth grows.
//
// Unknowns come in particles of three coordinates: particles are aggregated on the matrix's
// block graph (once per pattern), each aggregate's three translations are its coarse unknowns,
// the tentative prolongator is smoothed by one damped-Jacobi step, and each coarse matrix is
// the Galerkin product Pᵀ A P (every step: A's values change). The coarsest level is factored
// (Eigen's SimplicialLDLT). Damped Jacobi before and after the coarse correction keeps the
// V-cycle symmetric positive definite, as CG needs.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

namespace ressort {

class Multigrid {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  /// Builds the hierarchy for A (the lower triangle of a symmetric positive-definite matrix of
  /// 3·n unknowns, particle i's coordinates 3i, 3i+1, 3i+2). The aggregates are made on the
  /// first call and kept while A's pattern is the same; the operators are rebuilt every call.
  void compute(const Matrix& A);

  /// z = V-cycle(r): an approximation of A⁻¹ r, symmetric positive definite in r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);

  /// Levels of the hierarchy (1: the matrix is small enough to be factored directly).
  int levels() const { return static_cast<int>(levels_.size()) + 1; }

 private:
  struct Level {
    Matrix A;                          // full symmetric matrix of this level
    Eigen::VectorXd inverse_diagonal;  // 1 / A_ii
    std::vector<int> aggregate;        // per particle of this level: its coarse particle
    int coarse = 0;                    // particles of the next level
    Matrix P, R;                       // prolongator (fine × coarse unknowns), its transpose
    double omega = 0.0;                // damped Jacobi's weight, 1 / ρ(D⁻¹A) estimate
    Eigen::VectorXd r;                 // the cycle's residual
  };
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x);

  std::vector<Level> levels_;
  Matrix coarsest_;
  Eigen::SimplicialLDLT<Matrix> direct_;
  bool analyzed_ = false;
  Eigen::Index pattern_size_ = -1;  // nonzeros of the A the aggregates were made for
};

}  // namespace ressort
