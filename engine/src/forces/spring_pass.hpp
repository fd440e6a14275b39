#pragma once
// The spring force pass of a step (engine/README.md §16, "Cost of a step"): every spring's Hooke
// and dashpot force added to F, and, when asked, the springs' elastic energy from the same
// lengths — so the blow-up guard needs no second pass over the springs.
//
// On one thread the forces are scattered spring by spring. On several (OpenMP) the pass is two
// loops: each spring's force into a per-spring buffer (split over springs), then each particle
// gathers its incident springs' forces in increasing spring order (split over particles). A
// particle's sum then adds the same terms in the same order as the scattered loop, so the
// forces are bit-identical for every thread count. The energy is summed in fixed blocks of
// springs, block by block in order, on every path.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "ressort/model.hpp"

namespace ressort::forces {

class SpringPass {
 public:
  /// Springs per block of the energy sum; also the least springs per thread worth a split.
  static constexpr int kBlock = 2048;

  /// Ready for `springs` over `particles` particles on up to `threads` threads (≥ 1). The
  /// springs' endpoints are read here: call again after they change.
  void prepare(std::span<const Spring> springs, int particles, int threads);

  /// F += the springs' forces at (x, v), N; *elastic = Σ ½ k (ℓ − L0)², J, when not null.
  void add(std::span<const Spring> springs, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
           Eigen::Matrix3Xd& F, double* elastic) const;

  /// Threads the pass uses: 1 unless there are at least kBlock springs per thread.
  int threads() const { return threads_; }

 private:
  int threads_ = 1;
  std::vector<int> first_;     // CSR: the incident springs of particle p are entries
  std::vector<int> incident_;  // first_[p] .. first_[p+1]: 2 s (p is s.i) or 2 s + 1 (p is s.j)
  mutable Eigen::Matrix3Xd force_;            // per spring, on particle i, N
  mutable std::vector<double> block_energy_;  // J
};

}  // namespace ressort::forces
