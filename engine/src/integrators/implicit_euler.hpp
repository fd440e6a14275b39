#pragma once
// Linearized backward Euler (Baraff & Witkin 1998, "Large steps in cloth simulation", eq. 15–18):
//   (M − h ∂F/∂v − h² ∂F/∂x) Δv = h (F + h ∂F/∂x v),   v' = v + Δv,   x' = x + h v'.
// Or, with SolverSettings::linearization = predicted_position (Bullet's variant), one Newton
// step from v' = v linearized at q = x + h v: (M − h ∂F/∂v − h² ∂F/∂x(q)) Δv = h F(q, v).
// Solved on the free particles only (pinned ones filtered out, Baraff & Witkin §5.3) by conjugate
// gradients with a Jacobi preconditioner (conjugate_gradient.hpp: Eigen's algorithm, on the
// body's threads, sums in an order fixed by chunks). The sparse pattern (one 3×3 block per free
// particle and per spring or gravitating pair between free particles) is built once; each step
// only rewrites the values in place through precomputed offsets.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "contacts/contact_solver.hpp"
#include "dynamics.hpp"
#include "integrators/conjugate_gradient.hpp"
#include "integrators/multigrid.hpp"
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

  /// A particle's constraint in a constrained solve (Baraff & Witkin 1998 §5.3): its velocity
  /// change in the orthonormal frame `frame` (columns: the normal, two tangents), the first
  /// `held` components prescribed to those of `dv` (0: free, 1: the normal only, 3: all), and
  /// an applied impulse, N·s (sliding friction).
  struct Hold {
    int held = 0;
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();       // m/s
    Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // N·s
  };

  /// Solves the last step's system again under `holds` (one per particle; pinned ones ignored):
  /// the held components become Dirichlet conditions by symmetric elimination in each held
  /// particle's frame, so the matrix stays symmetric positive definite and every linear solver
  /// applies. Afterwards velocity_change() and reaction() read the solution.
  void solve_constrained(const std::vector<Hold>& holds, const SolverSettings& settings,
                         SolverStats& stats);
  /// Δv of a free particle in the last solve, m/s.
  Eigen::Vector3d velocity_change(int particle) const {
    return dv_.segment<3>(3 *
                          static_cast<Eigen::Index>(reduced_[static_cast<std::size_t>(particle)]));
  }
  /// The constraint impulse on a free particle in the last constrained solve, N·s: what the
  /// holds added to the unconstrained equations, A Δv − b − applied impulse (zero where free).
  Eigen::Vector3d reaction(int particle) const {
    return reaction_.segment<3>(
        3 * static_cast<Eigen::Index>(reduced_[static_cast<std::size_t>(particle)]));
  }

  /// The projection's contacts of this step (filled by the world, read by solve_with_supports).
  std::vector<contacts::SupportContact>& support_contacts() { return contacts_; }

  /// The supports inside the step (integrators/implicit_supports.cpp, engine/README.md §8.3):
  /// the step solved again with its contacts as constraints, stick or slide decided on the
  /// constrained solve's reactions (an active set). Particles flagged in `held` (moved by a
  /// collision) are held at their velocities in `out`. Updates `out` and `touched`; returns the
  /// number of contacts kept.
  int solve_with_supports(const std::vector<char>* held, const State& in, State& out, double h,
                          std::vector<char>& touched, const SolverSettings& settings,
                          SolverStats& stats);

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
  // A_ holds its lower triangle (A is symmetric): every solver reads that half. CG is
  // conjugate_gradient.hpp's (Jacobi or incomplete Cholesky), on the body's threads.
  ConjugateGradient cg_;
  Multigrid multigrid_;
  Eigen::IncompleteCholesky<double, Eigen::Lower> incomplete_cholesky_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
  bool analyzed_ = false;        // ldlt_'s ordering and symbolic factorization of A_'s pattern
  Eigen::Matrix3Xd force_, kv_;  // F and (∂F/∂x) v, 3×N
  Eigen::Matrix3Xd q_;           // predicted x + h v (Bullet's variant), 3×N
  Eigen::VectorXd rhs_, dv_;     // reduced 3·n_free vectors
  // solve_constrained: the unconstrained matrix of the step (copied on the first constrained
  // solve of a step), every 3×3 block of the pattern, and the reduced work vectors.
  struct Block {
    int bi, bj;
    BlockOffsets o;
  };
  Eigen::SparseMatrix<double> A0_;
  bool saved_ = false;
  std::vector<Block> blocks_;
  Eigen::VectorXd prescribed_, constrained_rhs_, impulse_, reaction_;
  std::vector<char> fixed_dof_;  // per reduced degree of freedom
  std::vector<char> rotated_;    // per free particle
  std::vector<Eigen::Matrix3d> frames_;
  // solve_with_supports: the contacts and the active set's work arrays.
  std::vector<contacts::SupportContact> contacts_;
  std::vector<Hold> holds_;
  std::vector<char> as_is_;  // per particle: held at its velocity in `out`
  struct ContactMode {
    int mode;              // 0 released, 1 stick, 2 slide, 3 held as projected
    Eigen::Vector3d slip;  // sliding direction (unit, tangential)
    double normal;         // λ_n of the last solve, N·s
  };
  std::vector<ContactMode> modes_;
  void solve(const Eigen::VectorXd& rhs, const SolverSettings& settings, SolverStats& stats);
};

}  // namespace ressort
