#include "integrators/conjugate_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel.hpp"

namespace ressort {

namespace {

// Unknowns per chunk: the three coordinates of one particle chunk.
constexpr Eigen::Index kSize = 3 * parallel::kChunk;

Eigen::Index chunk_count(Eigen::Index n) { return (n + kSize - 1) / kSize; }

// f(c, begin, end) for every chunk of n unknowns, on up to `threads` threads.
template <class F>
void for_each_chunk(Eigen::Index n, int threads, F&& f) {
  const Eigen::Index count = chunk_count(n);
  parallel::for_chunks(count * parallel::kChunk, threads,
                       [&](Eigen::Index c, Eigen::Index, Eigen::Index) {
                         f(c, c * kSize, std::min(n, (c + 1) * kSize));
                       });
}

}  // namespace

ConjugateGradient::ConjugateGradient(const Matrix& A) : n_(A.cols()) {
  const Eigen::Index count = chunk_count(n_);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  diagonal_.resize(static_cast<std::size_t>(n_));
  past_chunk_.resize(static_cast<std::size_t>(n_));
  below_first_.assign(static_cast<std::size_t>(count) + 1, 0);
  below_end_.assign(static_cast<std::size_t>(count), 0);
  for (Eigen::Index c = 0; c < count; ++c) {
    const Eigen::Index c0 = c * kSize, c1 = std::min(n_, c0 + kSize);
    Eigen::Index reach = c1;
    for (Eigen::Index j = c0; j < c1; ++j) {
      const int* begin = inner + outer[j];
      const int* end = inner + outer[j + 1];
      const int* diagonal = std::lower_bound(begin, end, static_cast<int>(j));
      const int* past = std::lower_bound(diagonal, end, static_cast<int>(c1));
      diagonal_[static_cast<std::size_t>(j)] = static_cast<int>(diagonal - inner);
      past_chunk_[static_cast<std::size_t>(j)] = static_cast<int>(past - inner);
      if (past != end) reach = std::max<Eigen::Index>(reach, end[-1] + 1);
    }
    below_end_[static_cast<std::size_t>(c)] = reach;
    below_first_[static_cast<std::size_t>(c) + 1] =
        below_first_[static_cast<std::size_t>(c)] + (reach - c1);
  }
  below_.resize(below_first_.back());
  // 3×3 blocks: the columns 3r, 3r+1, 3r+2 hold the lower part of their diagonal block, then
  // the same rows below it (implicit Euler's pattern, one block per particle pair).
  blocked_ = n_ % 3 == 0;
  for (Eigen::Index r = 0; blocked_ && r < n_ / 3; ++r) {
    const int* rows0 = inner + diagonal_[static_cast<std::size_t>(3 * r)] + 3;
    const Eigen::Index below0 = outer[3 * r + 1] - (rows0 - inner);
    for (Eigen::Index q = 0; blocked_ && q < 3; ++q) {
      const Eigen::Index j = 3 * r + q;
      const int* d = inner + diagonal_[static_cast<std::size_t>(j)];
      const int* rows = d + (3 - q);
      if (rows > inner + outer[j + 1] || outer[j + 1] - (rows - inner) != below0) {
        blocked_ = false;
        break;
      }
      for (Eigen::Index k = 0; k < 3 - q; ++k) blocked_ = blocked_ && d[k] == j + k;
      blocked_ = blocked_ && std::equal(rows, rows + below0, rows0);
    }
  }
  s1_.resize(static_cast<std::size_t>(count));
  s2_.resize(static_cast<std::size_t>(count));
}

// Eigen's loop over the block column of the columns j, j+1, j+2, reordered without changing any
// sum: every row's terms are still added in column order, every column's gathered sum in row
// order, and the diagonal block first, column by column, as Eigen does.
void ConjugateGradient::within_block(const int* outer, const int* inner, const double* value,
                                     const double* __restrict__ in, double* __restrict__ out,
                                     Eigen::Index j) const {
  const double p0 = in[j], p1 = in[j + 1], p2 = in[j + 2];
  const Eigen::Index d0 = diagonal_[static_cast<std::size_t>(j)];
  const Eigen::Index d1 = diagonal_[static_cast<std::size_t>(j) + 1];
  const Eigen::Index d2 = diagonal_[static_cast<std::size_t>(j) + 2];
  // The diagonal block: (j, j), (j+1, j), (j+2, j); (j+1, j+1), (j+2, j+1); (j+2, j+2).
  out[j] += value[d0] * p0;
  double g0 = 0.0, g1 = 0.0, g2 = 0.0;
  g0 += value[d0 + 1] * p1;
  out[j + 1] += value[d0 + 1] * p0;
  g0 += value[d0 + 2] * p2;
  out[j + 2] += value[d0 + 2] * p0;
  out[j + 1] += value[d1] * p1;
  g1 += value[d1 + 1] * p2;
  out[j + 2] += value[d1 + 1] * p1;
  out[j + 2] += value[d2] * p2;
  // The blocks below, rows within the chunk (scattered and gathered), then past it (gathered).
  const double* v0 = value + d0 + 3;
  const double* v1 = value + d1 + 2;
  const double* v2 = value + d2 + 1;
  const int* rows = inner + d0 + 3;
  const Eigen::Index within = past_chunk_[static_cast<std::size_t>(j)] - (d0 + 3);
  const Eigen::Index count = outer[j + 1] - (d0 + 3);
  Eigen::Index m = 0;
  for (; m < within; ++m) {
    const Eigen::Index i = rows[m];
    const double pi = in[i];
    g0 += v0[m] * pi;
    g1 += v1[m] * pi;
    g2 += v2[m] * pi;
    double t = out[i];
    t += v0[m] * p0;
    t += v1[m] * p1;
    t += v2[m] * p2;
    out[i] = t;
  }
  for (; m < count; ++m) {
    const double pi = in[rows[m]];
    g0 += v0[m] * pi;
    g1 += v1[m] * pi;
    g2 += v2[m] * pi;
  }
  out[j] += g0;
  out[j + 1] += g1;
  out[j + 2] += g2;
}

template <class BeforeBelow, class AfterWithin>
void ConjugateGradient::product(const Matrix& A, const Eigen::VectorXd& p, Eigen::VectorXd& y,
                                int threads, BeforeBelow&& before_below,
                                AfterWithin&& after_within) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  y.resize(n_);
  // Below: chunk c's buffer holds rows [c1, below_end_[c]), summed over its columns in order
  // (in a 3×3 block column, row by row the three columns' terms in column order: the same sums).
  for_each_chunk(n_, threads, [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
    before_below(c0, c1);
    // buffer[i − c1] is row i (indices, not a pointer before the array: below_ may be empty).
    double* buffer = below_.data() + below_first_[static_cast<std::size_t>(c)];
    std::fill(buffer, buffer + (below_end_[static_cast<std::size_t>(c)] - c1), 0.0);
    if (blocked_) {
      for (Eigen::Index j = c0; j < c1; j += 3) {
        const Eigen::Index k0 = past_chunk_[static_cast<std::size_t>(j)];
        const Eigen::Index count = outer[j + 1] - k0;
        const double* v0 = value + k0;
        const double* v1 = value + past_chunk_[static_cast<std::size_t>(j) + 1];
        const double* v2 = value + past_chunk_[static_cast<std::size_t>(j) + 2];
        const double p0 = p[j], p1 = p[j + 1], p2 = p[j + 2];
        for (Eigen::Index m = 0; m < count; ++m) {
          double t = buffer[inner[k0 + m] - c1];
          t += v0[m] * p0;
          t += v1[m] * p1;
          t += v2[m] * p2;
          buffer[inner[k0 + m] - c1] = t;
        }
      }
      return;
    }
    for (Eigen::Index j = c0; j < c1; ++j) {
      const double pj = p[j];
      for (int k = past_chunk_[static_cast<std::size_t>(j)]; k < outer[j + 1]; ++k)
        buffer[inner[k] - c1] += value[k] * pj;
    }
  });
  // Within: Eigen's loop (sparse_selfadjoint_time_dense_product) over the chunk's columns, its
  // rows started from the earlier chunks' buffers. Where one earlier chunk at most reaches a
  // row (a band narrower than a chunk), each row's sum is Eigen's, term for term.
  for_each_chunk(n_, threads, [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
    double* __restrict__ out = y.data();
    const double* __restrict__ in = p.data();
    std::fill(out + c0, out + c1, 0.0);
    for (Eigen::Index e = 0; e < c; ++e) {
      const Eigen::Index end = std::min(c1, below_end_[static_cast<std::size_t>(e)]);
      const Eigen::Index e1 = (e + 1) * kSize;
      const double* buffer = below_.data() + below_first_[static_cast<std::size_t>(e)];
      for (Eigen::Index i = c0; i < end; ++i) out[i] += buffer[i - e1];
    }
    if (blocked_) {
      for (Eigen::Index j = c0; j < c1; j += 3) within_block(outer, inner, value, in, out, j);
    } else {
      for (Eigen::Index j = c0; j < c1; ++j) {
        Eigen::Index k = diagonal_[static_cast<std::size_t>(j)];
        const Eigen::Index past = past_chunk_[static_cast<std::size_t>(j)], end = outer[j + 1];
        const double pj = in[j];
        if (k < end && inner[k] == j) {
          out[j] += value[k] * pj;
          ++k;
        }
        double gathered = 0.0;
        for (; k < past; ++k) {
          gathered += value[k] * in[inner[k]];
          out[inner[k]] += value[k] * pj;
        }
        for (; k < end; ++k) gathered += value[k] * in[inner[k]];
        out[j] += gathered;
      }
    }
    after_within(c, c0, c1);
  });
}

void ConjugateGradient::multiply(const Matrix& A, const Eigen::VectorXd& p, Eigen::VectorXd& y,
                                 int threads) {
  product(
      A, p, y, threads, [](Eigen::Index, Eigen::Index) {},
      [](Eigen::Index, Eigen::Index, Eigen::Index) {});
}

double ConjugateGradient::sum(const std::vector<double>& per_chunk) const {
  double total = per_chunk.empty() ? 0.0 : per_chunk[0];
  for (std::size_t c = 1; c < per_chunk.size(); ++c) total += per_chunk[c];
  return total;
}

double ConjugateGradient::dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int threads) {
  for_each_chunk(a.size(), threads, [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
    s1_[static_cast<std::size_t>(c)] = ordered_dot(a.data(), b.data(), c0, c1);
  });
  return sum(s1_);
}

CgResult ConjugateGradient::solve(const Matrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                  double tolerance, int max_iterations, int threads,
                                  const Preconditioner& precondition) {
  CgResult result;
  const bool jacobi = !precondition;
  const double b2 = dot(b, b, threads);
  if (b2 == 0.0) {
    x.setZero();
    result.converged = true;
    return result;
  }
  const double threshold = std::max(tolerance * tolerance * b2, std::numeric_limits<double>::min());
  r_.resize(n_);
  multiply(A, x, ap_, threads);
  for_each_chunk(n_, threads, [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
    for (Eigen::Index i = c0; i < c1; ++i) r_[i] = b[i] - ap_[i];
    s1_[static_cast<std::size_t>(c)] = ordered_dot(r_.data(), r_.data(), c0, c1);
  });
  double r2 = sum(s1_);
  if (r2 < threshold) {
    result.error = std::sqrt(r2 / b2);
    result.converged = result.error <= tolerance;
    return result;
  }
  p_.resize(n_);
  if (jacobi) {
    // Eigen's DiagonalPreconditioner: 1 / A_jj, or 1 where the diagonal is absent or zero.
    inverse_diagonal_.resize(n_);
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const double* value = A.valuePtr();
    for_each_chunk(n_, threads, [&](Eigen::Index, Eigen::Index c0, Eigen::Index c1) {
      for (Eigen::Index j = c0; j < c1; ++j) {
        const int k = diagonal_[static_cast<std::size_t>(j)];
        inverse_diagonal_[j] =
            k < outer[j + 1] && inner[k] == j && value[k] != 0.0 ? 1.0 / value[k] : 1.0;
        p_[j] = inverse_diagonal_[j] * r_[j];
      }
    });
  } else {
    precondition(r_, p_);
  }
  double rz = dot(r_, p_, threads);
  double beta = 0.0;
  int i = 0;
  while (i < max_iterations) {
    // p = z + β p (from the second iteration), chunk by chunk just before its columns are
    // scattered; then A p and p·Ap, each chunk's part as soon as its rows are complete.
    const bool update = i > 0;
    product(
        A, p_, ap_, threads,
        [&](Eigen::Index c0, Eigen::Index c1) {
          if (!update) return;
          if (jacobi) {
            for (Eigen::Index j = c0; j < c1; ++j)
              p_[j] = inverse_diagonal_[j] * r_[j] + beta * p_[j];
          } else {
            for (Eigen::Index j = c0; j < c1; ++j) p_[j] = z_[j] + beta * p_[j];
          }
        },
        [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
          s1_[static_cast<std::size_t>(c)] = ordered_dot(p_.data(), ap_.data(), c0, c1);
        });
    const double alpha = rz / sum(s1_);
    // x += α p, r −= α Ap, |r|², and with Jacobi r·z for z = r / A_jj (not stored: the update
    // of p recomputes it, to the same bits).
    for_each_chunk(n_, threads, [&](Eigen::Index c, Eigen::Index c0, Eigen::Index c1) {
      for (Eigen::Index j = c0; j < c1; ++j) {
        x[j] += alpha * p_[j];
        r_[j] -= alpha * ap_[j];
      }
      s1_[static_cast<std::size_t>(c)] = ordered_dot(r_.data(), r_.data(), c0, c1);
      if (!jacobi) return;
      s2_[static_cast<std::size_t>(c)] = ordered_sum(
          c0, c1, [&](Eigen::Index j) { return r_[j] * (inverse_diagonal_[j] * r_[j]); });
    });
    r2 = sum(s1_);
    if (r2 < threshold) break;
    double rz_new;
    if (jacobi) {
      rz_new = sum(s2_);
    } else {
      z_.resize(n_);
      precondition(r_, z_);
      rz_new = dot(r_, z_, threads);
    }
    beta = rz_new / rz;
    rz = rz_new;
    ++i;
  }
  result.iterations = i;
  result.error = std::sqrt(r2 / b2);
  result.converged = result.error <= tolerance;
  return result;
}

}  // namespace ressort
