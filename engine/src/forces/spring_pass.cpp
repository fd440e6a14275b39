#include "forces/spring_pass.hpp"

#include <algorithm>
#include <cmath>

#include "forces/springs.hpp"
#include "parallel.hpp"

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

// F_i += f, F_j −= f for every spring of one chunk's list (see the header) whose end the
// chunk holds, f from term(k, s, owns_i, f).
template <class Term>
void add_list(std::span<const std::uint32_t> list, std::span<const Spring> springs, double* F,
              Term&& term) {
  for (const std::uint32_t code : list) {
    const std::size_t k = code >> 2;
    const Spring& s = springs[k];
    double f[3];
    term(k, s, (code & 1u) != 0, f);
    if (code & 1u) {
      double* Fi = F + 3 * s.i;
      Fi[0] += f[0];
      Fi[1] += f[1];
      Fi[2] += f[2];
    }
    if (code & 2u) {
      double* Fj = F + 3 * s.j;
      Fj[0] -= f[0];
      Fj[1] -= f[1];
      Fj[2] -= f[2];
    }
  }
}

}  // namespace

void SpringPass::prepare(std::span<const Spring> springs, int particles, int threads) {
  const auto chunks = static_cast<int>(parallel::chunks(particles));
  // A spring's code 4 s + 3 must fit in 32 bits; beyond, the pass stays on one thread.
  const bool fits = springs.size() < (std::size_t{1} << 30);
  threads_ = fits ? std::max(1, std::min(threads, chunks)) : 1;
  first_.clear();
  incident_.clear();
  energy_.clear();
  block_energy_.clear();
  if (threads_ == 1) return;
  // Counting sort of the (chunk, spring) incidences by chunk, springs in increasing order.
  const auto chunk = [](int p) { return static_cast<std::size_t>(p / parallel::kChunk); };
  first_.assign(static_cast<std::size_t>(chunks) + 1, 0);
  for (const Spring& s : springs) {
    ++first_[chunk(s.i) + 1];
    if (chunk(s.j) != chunk(s.i)) ++first_[chunk(s.j) + 1];
  }
  for (std::size_t c = 0; c < static_cast<std::size_t>(chunks); ++c) first_[c + 1] += first_[c];
  incident_.resize(first_.back());
  std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const std::size_t ci = chunk(springs[k].i), cj = chunk(springs[k].j);
    const auto code = static_cast<std::uint32_t>(4 * k);
    if (ci == cj) {
      incident_[next[ci]++] = code | 3u;
    } else {
      incident_[next[ci]++] = code | 1u;
      incident_[next[cj]++] = code | 2u;
    }
  }
  energy_.resize(springs.size());
  block_energy_.resize((springs.size() + kBlock - 1) / kBlock);
}

template <class Term>
void SpringPass::add_owned(std::span<const Spring> springs, double* F, Term&& term) const {
  const int chunks = static_cast<int>(first_.size()) - 1;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int c = 0; c < chunks; ++c) {
    const std::span<const std::uint32_t> list(incident_.data() + first_[c],
                                              first_[c + 1] - first_[c]);
    add_list(list, springs, F, term);
  }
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
  if (!elastic) {
    add_owned(springs, F.data(), [&](std::size_t, const Spring& s, bool, double* f) {
      spring_kernel<false>(s, X, V, f);
    });
    return;
  }
  double* E = energy_.data();
  add_owned(springs, F.data(), [&](std::size_t k, const Spring& s, bool owns_i, double* f) {
    const double e = spring_kernel<true>(s, X, V, f);
    if (owns_i) E[k] = e;  // once per spring
  });
  const int blocks = static_cast<int>(block_energy_.size());
  const std::size_t n = springs.size();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * kBlock;
    const std::size_t end = std::min(n, begin + kBlock);
    double e = 0.0;
    for (std::size_t k = begin; k < end; ++k) e += E[k];
    block_energy_[static_cast<std::size_t>(b)] = e;
  }
  double total = 0.0;
  for (double e : block_energy_) total += e;
  *elastic = total;
}

void SpringPass::add_jacobian_product(std::span<const Spring> springs, const Eigen::Matrix3Xd& x,
                                      const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xd& dx,
                                      const Eigen::Matrix3Xd& dv, Eigen::Matrix3Xd& out) const {
  const auto term = [&](const Spring& s, double* f) {
    const Eigen::Vector3d d = spring_jacobian_product(s, x, v, dx, dv);
    f[0] = d[0];
    f[1] = d[1];
    f[2] = d[2];
  };
  if (threads_ == 1) {
    for (const Spring& s : springs) {
      double f[3];
      term(s, f);
      out.col(s.i) += Eigen::Map<const Eigen::Vector3d>(f);
      out.col(s.j) -= Eigen::Map<const Eigen::Vector3d>(f);
    }
    return;
  }
  add_owned(springs, out.data(),
            [&](std::size_t, const Spring& s, bool, double* f) { term(s, f); });
}

}  // namespace ressort::forces
