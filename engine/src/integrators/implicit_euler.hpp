#pragma once
// Linearized backward Euler (Baraff & Witkin 1998, "Large steps in cloth simulation", eq. 15–18):
//   (M − h ∂F/∂v − h² ∂F/∂x) Δv = h (F + h ∂F/∂x v),   v' = v + Δv,   x' = x + h v'.
// Or, with SolverSettings::linearization = predicted_position (Bullet's variant), one Newton
// step from v' = v linearized at q = x + h v: (M − h ∂F/∂v − h² ∂F/∂x(q)) Δv = h F(q, v).
// Solved on the free particles only (pinned ones filtered out, Baraff & Witkin §5.3) with Eigen's
// ConjugateGradient and a Jacobi preconditioner. The sparse pattern (one 3×3 block per free
// particle and per spring or gravitating pair between free particles) is built once; each step
// only rewrites the values in place through precomputed offsets.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "dynamics.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort {

class ImplicitEuler {
 public:
  explicit ImplicitEuler(const Dynamics& dyn);

  /// One step of size h from `in` into `out`; updates `stats`. CG starts from the previous Δv.
  void step(const State& in, State& out, double h, const SolverSettings& settings,
            SolverStats& stats);

  /// Forgets the previous Δv, so CG starts from zero (after a runtime change or a restart: the
  /// next step then equals that of a new world from the same state).
  void reset_warm_start() { dv_.setZero(); }
  /// The warm start: the last Δv over the free particles, m/s (3 per free particle).
  const Eigen::VectorXd& warm_start() const { return dv_; }
  /// Sets it (World::restore); false, changing nothing, if its size is not 3 per free particle.
  bool set_warm_start(const Eigen::VectorXd& dv) {
    if (dv.size() != dv_.size()) return false;
    dv_ = dv;
    return true;
  }

  /// Solves the last step again with the velocities of the particles flagged in `fixed` held at
  /// their values in `out` (the contact-resolved ones), as Dirichlet conditions on the same
  /// system: the other particles then feel the supports through the springs within the step,
  /// as Baraff & Witkin's constrained solve does (§5.3), instead of after it. Updates their
  /// velocities and positions in `out`.
  void resolve_with_fixed(const std::vector<char>& fixed, const State& in, State& out, double h,
                          const SolverSettings& settings, SolverStats& stats);

 private:
  // Offsets into the matrix's value array of the three columns of one 3×3 block; rows of a
  // block are contiguous within a column.
  struct BlockOffsets {
    int column[3];
  };
  BlockOffsets block_offsets(int bi, int bj) const;
  void add_block(const BlockOffsets& o, const Eigen::Matrix3d& m);

  // One coupling between two particles: the blocks (ii, jj, and the lower of ij, ji) it touches in
  // A, or −1 offsets for a pinned end.
  struct Coupling {
    int i, j;                    // particle indices
    bool i_free, j_free;         // which ends are unknowns
    BlockOffsets ii, jj, lower;  // lower: the stored one of ij, ji (block row > block column)
  };
  Coupling make_coupling(int i, int j) const;
  void add_coupling(const Coupling& c, const Eigen::Matrix3d& block);

  const Dynamics& dyn_;
  std::vector<int> reduced_;  // particle → index among free particles, −1 if pinned
  std::vector<int> free_;     // free particle indices
  Eigen::SparseMatrix<double> A_;
  std::vector<BlockOffsets> diagonal_;  // per free particle
  std::vector<Coupling> spring_couplings_;
  std::vector<Coupling> gravitation_couplings_;
  // A_ holds its lower triangle (A is symmetric): every solver reads that half.
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> cg_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower,
                           Eigen::IncompleteCholesky<double, Eigen::Lower>>
      cg_ic_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
  bool analyzed_ = false;        // ldlt_'s ordering and symbolic factorization of A_'s pattern
  Eigen::Matrix3Xd force_, kv_;  // F and (∂F/∂x) v, 3×N
  Eigen::Matrix3Xd q_;           // predicted x + h v (Bullet's variant), 3×N
  Eigen::VectorXd rhs_, dv_;     // reduced 3·n_free vectors
  Eigen::VectorXd prescribed_, constrained_rhs_;  // for resolve_with_fixed
  std::vector<char> fixed_dof_;                   // per reduced degree of freedom
  void solve(const Eigen::VectorXd& rhs, const SolverSettings& settings, SolverStats& stats);
};

}  // namespace ressort
