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
// y = x_n + h v_n + h² M⁻¹ F_explicit(x_n, v_n). The iterations start from x_n + h v_n, not
// from y as in Liu et al.: from there a body at rest is an exact fixed point at any iteration
// count (from y, ten iterations left 2.7e-3 m g on drape.json; engine/README.md §3.11).
//
// Supports: a particle resting on a collider at the start of the step (the stages' supports,
// contacts::StageSupports) gets a reaction r (N·s², a position-level impulse: h² times the
// force) in the global step's right-hand side, so that its springs' other ends see it held
// where the support holds it — without it the global solve lets it sink under gravity, its free
// neighbours settle against the sunk positions, and after the step's projection a draped cloth
// freezes away from equilibrium (0.59 m g of net force on drape.json). r is carried from step
// to step and updated once per step from the step's result, a projected Uzawa iteration across
// the steps: r += m (−δ), δ the particle's displacement relative to the collider over the step
// (Richardson's step with M: M (A⁻¹)_CC ≤ I because A ≥ M, so it converges at any stiffness),
// then r_n ≥ 0 (a support only pushes; r_n < 0 releases it) and |r_t| ≤ μs r_n, else
// r_t = μd r_n along r_t (Coulomb: sliding). Once per step and not per local/global iteration:
// the iterates restart each step, and updates on them left a steady offset between a held
// particle and its support (2e-6 m on drape.json whatever the iteration count, measured when
// they restarted from y), while at a steady state of the per-step update δ = 0 exactly — a resting
// body is then an exact fixed point. A contact whose reaction is not zero then holds exactly
// what it decided: a sticking particle stays put relative to its collider, a sliding one keeps
// only its tangential motion. The step's own projection follows as for every integrator, and
// the world counts these held particles as touching their support (engine/README.md §3.11).

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "contacts/contact_solver.hpp"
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
  void step(Buffers& buf, const State& in, State& out, double h, int iterations, SolverStats& stats,
            const contacts::StageSupports& supports = {});

  /// A particle's resting contact with a collider and its reaction r, N·s² (the warm start).
  struct SupportReaction {
    int particle = 0;
    int collider = 0;  ///< index in the world's colliders
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
  };
  /// The reactions of the last step's resting contacts, by particle then collider: the next
  /// step's warm start (a checkpoint keeps them).
  const std::vector<SupportReaction>& support_reactions() const { return reactions_; }
  void set_support_reactions(std::vector<SupportReaction> r) { reactions_ = std::move(r); }
  /// Forgets the warm start (a state set from outside: World::set_state, an impulse).
  void restart() { reactions_.clear(); }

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
  // The resting contacts at the start of the step, their reactions warm-started (reactions_).
  void find_supports(const State& in, const contacts::StageSupports& supports);
  // One Uzawa update of the reactions from the iterate x_ (see above).
  void update_reactions(const State& in, double h, const contacts::StageSupports& supports);
  // After the last iteration: the held contacts (reaction ≠ 0) put where their reaction
  // decided, on the collider (sticking) or on its surface (sliding).
  void hold_supported(const State& in, double h, const contacts::StageSupports& supports);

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
  Eigen::Matrix3Xd p_;                               // the iterate at every particle, 3×N
  Eigen::Matrix3Xd force_;                           // F_explicit, N, 3×N
  Eigen::Matrix3Xd end_;                             // pinned particles' x at t + h, 3×N
  std::vector<SupportReaction> reactions_;           // this step's resting contacts (see above)
  std::vector<Eigen::Vector3d> normals_;             // their collider's outward normal at the start
  std::vector<char> sliding_;                        // their last update left the static cone
  std::vector<SupportReaction> previous_reactions_;  // scratch for the warm start
};

}  // namespace ressort
