#include "forces/spring_pass.hpp"

#include <algorithm>
#include <cmath>

namespace ressort::forces {

namespace {

// One spring's force on its particle i, N, into f[0..2], and its elastic energy when Energy:
// k (ℓ − L0) u + c ((v_j − v_i)·u) u with u = d/ℓ, d = x_j − x_i (engine/README.md §2.1), from one
// square root and one division. A spring with no direction (ℓ = 0, or ℓ ≤ 1e-12 L0) pulls with
// k d if L0 = 0 (smooth through ℓ = 0) and not at all otherwise, as forces::spring_force.
template <bool Energy>
inline double spring_kernel(const Spring& s, const double* X, const double* V, double* f) {
  const double* xi = X + 3 * s.i;
  const double* xj = X + 3 * s.j;
  const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
  const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
  double scale;  // f = scale · d
  if (length > 1e-12 * s.rest_length && length != 0.0) [[likely]] {
    const double* vi = V + 3 * s.i;
    const double* vj = V + 3 * s.j;
    const double closing = (vj[0] - vi[0]) * dx + (vj[1] - vi[1]) * dy + (vj[2] - vi[2]) * dz;
    const double inv = 1.0 / length;
    scale = (s.stiffness * (length - s.rest_length) + s.damping * (closing * inv)) * inv;
  } else {
    scale = s.rest_length == 0.0 ? s.stiffness : 0.0;
  }
  f[0] = scale * dx;
  f[1] = scale * dy;
  f[2] = scale * dz;
  if constexpr (Energy) {
    const double stretch = length - s.rest_length;
    return 0.5 * s.stiffness * stretch * stretch;
  } else {
    return 0.0;
  }
}

template <bool Energy>
double scatter(std::span<const Spring> springs, const double* X, const double* V, double* F) {
  double total = 0.0, block = 0.0;
  const std::size_t n = springs.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Spring& s = springs[k];
    double f[3];
    block += spring_kernel<Energy>(s, X, V, f);
    double* Fi = F + 3 * s.i;
    double* Fj = F + 3 * s.j;
    Fi[0] += f[0];
    Fi[1] += f[1];
    Fi[2] += f[2];
    Fj[0] -= f[0];
    Fj[1] -= f[1];
    Fj[2] -= f[2];
    if ((k + 1) % SpringPass::kBlock == 0) {
      total += block;
      block = 0.0;
    }
  }
  return total + block;
}

}  // namespace

void SpringPass::prepare(std::span<const Spring> springs, int particles, int threads) {
  const int most = static_cast<int>(springs.size() / static_cast<std::size_t>(kBlock));
  threads_ = std::max(1, std::min(threads, most));
  first_.clear();
  incident_.clear();
  if (threads_ == 1) return;
  // Counting sort of the (particle, spring) incidences by particle, springs in increasing order.
  first_.assign(static_cast<std::size_t>(particles) + 1, 0);
  for (const Spring& s : springs) {
    ++first_[static_cast<std::size_t>(s.i) + 1];
    ++first_[static_cast<std::size_t>(s.j) + 1];
  }
  for (std::size_t p = 0; p < static_cast<std::size_t>(particles); ++p) first_[p + 1] += first_[p];
  incident_.resize(2 * springs.size());
  std::vector<int> next(first_.begin(), first_.end() - 1);
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const int s = static_cast<int>(k);
    incident_[static_cast<std::size_t>(next[static_cast<std::size_t>(springs[k].i)]++)] = 2 * s;
    incident_[static_cast<std::size_t>(next[static_cast<std::size_t>(springs[k].j)]++)] = 2 * s + 1;
  }
  force_.resize(3, static_cast<Eigen::Index>(springs.size()));
  block_energy_.assign((springs.size() + kBlock - 1) / kBlock, 0.0);
}

void SpringPass::add(std::span<const Spring> springs, const Eigen::Matrix3Xd& x,
                     const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F, double* elastic) const {
  const double* X = x.data();
  const double* V = v.data();
  if (threads_ == 1) {
    const double e =
        elastic ? scatter<true>(springs, X, V, F.data()) : scatter<false>(springs, X, V, F.data());
    if (elastic) *elastic = e;
    return;
  }
  const int blocks = static_cast<int>(block_energy_.size());
  const std::size_t n = springs.size();
  double* S = force_.data();
  const bool energy = elastic != nullptr;
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (int b = 0; b < blocks; ++b) {
      const std::size_t begin = static_cast<std::size_t>(b) * kBlock;
      const std::size_t end = std::min(n, begin + kBlock);
      double e = 0.0;
      for (std::size_t k = begin; k < end; ++k) {
        e += energy ? spring_kernel<true>(springs[k], X, V, S + 3 * k)
                    : spring_kernel<false>(springs[k], X, V, S + 3 * k);
      }
      block_energy_[static_cast<std::size_t>(b)] = e;
    }
    // The implicit barrier of `omp for`: every spring's force is written before the gather.
    double* Fd = F.data();
    const int particles = static_cast<int>(first_.size()) - 1;
#pragma omp for schedule(static)
    for (int p = 0; p < particles; ++p) {
      double* Fp = Fd + 3 * p;
      for (int e = first_[static_cast<std::size_t>(p)]; e < first_[static_cast<std::size_t>(p) + 1];
           ++e) {
        const int code = incident_[static_cast<std::size_t>(e)];
        const double* f = S + 3 * (code >> 1);
        if (code & 1) {  // p is the spring's j: the opposite force
          Fp[0] -= f[0];
          Fp[1] -= f[1];
          Fp[2] -= f[2];
        } else {
          Fp[0] += f[0];
          Fp[1] += f[1];
          Fp[2] += f[2];
        }
      }
    }
  }
  if (elastic) {
    double total = 0.0;
    for (double e : block_energy_) total += e;
    *elastic = total;
  }
}

}  // namespace ressort::forces
