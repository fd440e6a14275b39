#pragma once
// The spring force pass of a step (engine/README.md §16, "Cost of a step"): every spring's Hooke
// and dashpot force added to F, and, when asked, the springs' elastic energy from the same
// lengths — so the blow-up guard needs no second pass over the springs.
//
// On one thread the forces are scattered spring by spring. On several (OpenMP) each thread owns
// whole chunks of particles (parallel.hpp) and walks, in increasing spring order, every spring
// with an end in its chunk, adding the force to the ends it owns only: a spring between two
// chunks is computed by both (the same bits: no contraction, no reassociation) and each adds it
// to its own end. A particle's sum then adds the same terms in the same order as the scattered
// loop, so the forces are bit-identical for every thread count, and nothing is written but F.
// The energy is summed in fixed blocks of springs, block by block in order, on every path.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "ressort/model.hpp"

namespace ressort::forces {

class SpringPass {
 public:
  /// Springs per block of the energy sum.
  static constexpr int kBlock = 2048;

  /// Ready for `springs` over `particles` particles on up to `threads` threads (≥ 1). The
  /// springs' endpoints are read here: call again after they change.
  void prepare(std::span<const Spring> springs, int particles, int threads);

  /// F += the springs' forces at (x, v), N; *elastic = Σ ½ k (ℓ − L0)², J, when not null.
  void add(std::span<const Spring> springs, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
           Eigen::Matrix3Xd& F, double* elastic) const;

  /// out += (∂F/∂x) dx + (∂F/∂v) dv over the springs (exact Jacobian, Taylor 2's ȧ), N/s, in
  /// the same order as add(): the same bits on every thread count.
  void add_jacobian_product(std::span<const Spring> springs, const Eigen::Matrix3Xd& x,
                            const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& dx,
                            const Eigen::Matrix3Xd& dv, Eigen::Matrix3Xd& out) const;

  /// Threads the pass uses: at most one per chunk of particles (parallel::kChunk).
  int threads() const { return threads_; }

 private:
  // term(k, s, owns_i, f) for every spring with an end in each chunk, f added to the chunk's
  // ends, chunks split over the threads.
  template <class Term>
  void add_owned(std::span<const Spring> springs, double* F, Term&& term) const;

  int threads_ = 1;
  // CSR by chunk: the springs with an end in chunk c are entries first_[c] .. first_[c+1] of
  // incident_, in increasing spring order, each 4 s + 1 if the chunk holds s.i, + 2 if s.j.
  std::vector<std::size_t> first_;
  std::vector<std::uint32_t> incident_;
  mutable std::vector<double> energy_;        // per spring, J: written by the chunk of s.i
  mutable std::vector<double> block_energy_;  // J
};

}  // namespace ressort::forces
