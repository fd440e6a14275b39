#pragma once
// Fast mass-spring (Liu, Bargteil, O'Brien & Kavan 2013, "Fast Simulation of Mass-Spring
// Systems"): backward Euler written as the minimization of
//   g(x) = ½ (x − y)ᵀ M (x − y) + h² Σ_s ½ k_s |x_j − x_i − d_s|² + h ½ (x − x_n)ᵀ D (x − x_n)
// over the new positions x and the springs' directions d_s (|d_s| = L0), solved by alternating
// a local step (each d_s = L0 (x_j − x_i)/|x_j − x_i|, exact) and a global step, the linear
// system (M + h² L_k + h D) x = M y + h D x_n + h² J d whose matrix is constant: factored once
// (Eigen's SimplicialLLT, one scalar n_free × n_free matrix for the three coordinates), each
// iteration is two triangular solves with the three coordinates at once. Both steps lower g, so the
// iteration converges monotonically to backward Euler's solution (engine/README.md §3.11).
//
// D = Σ_s c_s (isotropic stencil of s) + ν I holds the spring damping and the drag implicitly
// (a constant matrix): a spring damps the whole relative velocity of its ends, c_s (v_j − v_i),
// not only its component along the spring as the other integrators do. Taking the transverse
// excess back explicitly is unstable once h c/m is large (engine/README.md §3.11). Every other
// force (gravity, loads, inputs, wind, gravitation) is explicit, from the start state:
// y = x_n + h v_n + h² M⁻¹ F_explicit(x_n, v_n).

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "dynamics.hpp"
#include "integrators/integrators.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort {

class FastMassSpring {
 public:
  explicit FastMassSpring(const Dynamics& dyn) : dyn_(dyn) {}

  /// One step of size h from `in` into `out` with `iterations` local/global iterations; the
  /// first stage a(x_n, v_n) is buf.a when the world kept it (first same as last), else
  /// evaluated here. Refactors the matrix when h, a mass, a pin, a stiffness, a damping or the
  /// drag changed since the last factorization. Updates `stats`: iterations, and as last_error
  /// the relative size of the last iteration's update |x_k − x_{k−1}| / |x_k − x_n|.
  void step(Buffers& buf, const State& in, State& out, double h, int iterations,
            SolverStats& stats);

  /// Factorizations so far (a new one after each change of the matrix's values).
  int factorizations() const { return factorizations_; }

 private:
  bool matrix_is_current(double h);
  void factor(double h);
  // x_ = A⁻¹ rhs_ for the three coordinates in one pass over the factor (see the .cpp); the
  // free columns of p_ follow x_.
  void solve();
  // rhs_ = b0_ + h² J d for the directions d of the springs at p_ (the local step).
  void local_step();

  const Dynamics& dyn_;
  std::vector<int> reduced_;  // particle → index among free particles, −1 if pinned
  std::vector<int> free_;     // free particle indices
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
  // What the matrix was built from: h, the drag, then per particle m (0 if pinned) and per
  // spring k and c. Compared when the dynamics' generation changes (an input force changes the
  // generation but not the matrix, so a game's mouse does not refactor every frame).
  std::vector<double> signature_;
  std::uint64_t generation_ = 0;
  bool factored_ = false;
  int factorizations_ = 0;
  Eigen::VectorXi permutation_;  // the factor's fill-reducing ordering P
  Eigen::SparseMatrix<double, Eigen::RowMajor> lower_rows_;  // L by rows, for the forward pass
  Eigen::Matrix3Xd b0_, rhs_, x_, previous_, z_;  // reduced 3 × n_free (xyz interleaved)
  // The local step's springs, laid out for its three passes (gather, vectorised directions,
  // scatter): endpoints as offsets into p_'s data, their rows of rhs_ (a pinned end's row is
  // the spare column n_free, never read), h² k and L0, and the scratch d and pull factor.
  std::vector<int> from_, to_, row_from_, row_to_;
  std::vector<double> weight_, rest_, dx_, dy_, dz_, pull_;
  Eigen::Matrix3Xd p_;      // the iterate at every particle, 3×N
  Eigen::Matrix3Xd force_;  // F_explicit, N, 3×N
  Eigen::Matrix3Xd end_;    // pinned particles' x at t + h, 3×N
};

}  // namespace ressort
