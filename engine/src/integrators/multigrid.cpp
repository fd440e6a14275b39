#include "integrators/multigrid.hpp"

#include <algorithm>
#include <cmath>

namespace ressort {

namespace {

// A level of at most this many particles is factored instead of coarsened.
constexpr std::size_t kCoarsest = 64;
// Damped-Jacobi sweeps before and after each coarse correction.
constexpr int kSweeps = 2;
// The coarse correction scaled up: a piecewise-constant prolongator undershoots the smooth error
// (its coarse energy is too high), which over-correction offsets (Blaheta 1986; Vaněk's
// unsmoothed aggregation). Any scale below 2 keeps the cycle positive definite (the two-level
// error propagation I − α P Ac⁻¹ Pᵀ A has eigenvalues 1 and 1 − α); 1.5 took 50 CG iterations
// on the 128² hanging cloth where 1.0 took 57.5 (1.8: 50.7), and 63.5 against 77.5 at 256².
constexpr double kOverCorrection = 1.5;

// The particle graph of a lower triangle of 3×3 blocks: each particle's neighbours (itself
// excluded) in increasing order, from the blocks below the diagonal and their mirrors.
std::vector<std::vector<int>> block_graph(const Multigrid::Matrix& A) {
  const Eigen::Index n = A.cols() / 3;
  std::vector<std::vector<int>> graph(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j)
    for (Multigrid::Matrix::InnerIterator it(A, 3 * j); it; ++it) {
      const Eigen::Index i = it.row() / 3;
      if (i <= j) continue;
      graph[static_cast<std::size_t>(i)].push_back(static_cast<int>(j));
      graph[static_cast<std::size_t>(j)].push_back(static_cast<int>(i));
    }
  for (auto& near : graph) {
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
  }
  return graph;
}

// Greedy aggregation (Vaněk, Mandel & Brezina 1996, §3): a particle whose neighbours are all
// free starts an aggregate of itself and them; then each particle left joins the aggregate of
// a neighbour from that first pass; any still left (isolated) is an aggregate alone. In particle
// order, so the same pattern gives the same aggregates. Returns their count.
int aggregate(const std::vector<std::vector<int>>& graph, std::vector<int>& of) {
  const std::size_t n = graph.size();
  of.assign(n, -1);
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (of[i] >= 0) continue;
    bool free = true;
    for (int j : graph[i]) free = free && of[static_cast<std::size_t>(j)] < 0;
    if (!free) continue;
    of[i] = count;
    for (int j : graph[i]) of[static_cast<std::size_t>(j)] = count;
    ++count;
  }
  const std::vector<int> first = of;
  for (std::size_t i = 0; i < n; ++i) {
    if (of[i] >= 0) continue;
    for (int j : graph[i])
      if (first[static_cast<std::size_t>(j)] >= 0) {
        of[i] = first[static_cast<std::size_t>(j)];
        break;
      }
    if (of[i] < 0) of[i] = count++;
  }
  return count;
}

// Where entry (r, c), r ≥ c, of a fine lower triangle adds in the coarse one (Pᵀ A P, P the
// aggregates' indicator per coordinate): Ac(3I+p, 3J+q) sums A(3i+p, 3j+q) over i ∈ I, j ∈ J,
// both halves of the symmetric A. So the entry adds to (3I+p, 3J+q) if I > J, to its mirror if
// I < J; within one aggregate I, a diagonal block's entry adds to (3I+p, 3I+q), and an entry
// of a pair i > j adds once for A_ij and once for A_ji = A_ijᵀ: to the lower one of (p, q) and
// (q, p), twice if p = q.
struct Coarse {
  Eigen::Index row, col;
  bool twice;
};
Coarse coarse_entry(Eigen::Index r, Eigen::Index c, const std::vector<int>& of) {
  const Eigen::Index i = r / 3, j = c / 3, p = r % 3, q = c % 3;
  const Eigen::Index I = of[static_cast<std::size_t>(i)], J = of[static_cast<std::size_t>(j)];
  if (I > J) return {3 * I + p, 3 * J + q, false};
  if (I < J) return {3 * J + q, 3 * I + p, false};
  if (i == j) return {3 * I + p, 3 * I + q, false};
  return {3 * I + std::max(p, q), 3 * I + std::min(p, q), p == q};
}

}  // namespace

void Multigrid::compute(const Matrix& fine, int threads) {
  threads_ = threads;
  const bool same_pattern = pattern_size_ == fine.nonZeros() && !levels_.empty() && levels_[0].A &&
                            levels_[0].A->cols() == fine.cols();
  if (!same_pattern) {
    // The hierarchy of this pattern: aggregates, coarse patterns (full 3×3 blocks, as the fine
    // one), and each fine entry's coarse entry.
    levels_.clear();
    coarse_.clear();
    const Matrix* A = &fine;
    while (static_cast<std::size_t>(A->cols() / 3) > kCoarsest) {
      Level level;
      const int count = aggregate(block_graph(*A), level.aggregate);
      if (4 * static_cast<Eigen::Index>(count) > 3 * (A->cols() / 3)) break;  // no coarsening
      // The coarse blocks: one per distinct pair of aggregates that fine entries join (listed
      // per fine block column, without repeats, so the list stays near the count of fine
      // blocks), each stored whole with explicit zeros, as ConjugateGradient takes columns
      // three at a time.
      std::vector<std::pair<int, int>> pairs, column;  // (block column, block row), row ≥ column
      for (Eigen::Index j = 0; j < A->cols() / 3; ++j) {
        column.clear();
        for (Eigen::Index c = 3 * j; c < 3 * j + 3; ++c)
          for (Matrix::InnerIterator it(*A, c); it; ++it) {
            if (it.row() < c) continue;
            const Coarse e = coarse_entry(it.row(), c, level.aggregate);
            column.emplace_back(static_cast<int>(e.col / 3), static_cast<int>(e.row / 3));
          }
        std::sort(column.begin(), column.end());
        column.erase(std::unique(column.begin(), column.end()), column.end());
        pairs.insert(pairs.end(), column.begin(), column.end());
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      std::vector<Eigen::Triplet<double>> blocks;
      blocks.reserve(9 * pairs.size());
      for (const auto& [J, I] : pairs)
        for (int q = 0; q < 3; ++q)
          for (int p = 0; p < 3; ++p) blocks.emplace_back(3 * I + p, 3 * J + q, 0.0);
      Matrix Ac(3 * static_cast<Eigen::Index>(count), 3 * static_cast<Eigen::Index>(count));
      Ac.setFromTriplets(blocks.begin(), blocks.end());
      Ac.makeCompressed();
      for (Eigen::Index c = 0; c < A->cols(); ++c)
        for (Matrix::InnerIterator it(*A, c); it; ++it) {
          if (it.row() < c) {
            level.target.push_back(-1);
            level.twice.push_back(0);
            continue;
          }
          const Coarse e = coarse_entry(it.row(), c, level.aggregate);
          const int* begin = Ac.innerIndexPtr() + Ac.outerIndexPtr()[e.col];
          const int* end = Ac.innerIndexPtr() + Ac.outerIndexPtr()[e.col + 1];
          level.target.push_back(
              static_cast<int>(std::lower_bound(begin, end, e.row) - Ac.innerIndexPtr()));
          level.twice.push_back(e.twice ? 1 : 0);
        }
      level.A = A;
      level.product = ConjugateGradient(*A);
      level.t.resize(A->cols());
      level.coarse_b.resize(3 * static_cast<Eigen::Index>(count));
      level.coarse_x.resize(3 * static_cast<Eigen::Index>(count));
      coarse_.push_back(std::move(Ac));
      levels_.push_back(std::move(level));
      A = &coarse_.back();
    }
    direct_.analyzePattern(levels_.empty() ? fine : coarse_.back());
    pattern_size_ = fine.nonZeros();
  }
  // Values, level by level: Jacobi's weights, then the coarse sums.
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    if (l == 0) level.A = &fine;
    const Matrix& A = *level.A;
    Eigen::VectorXd& row = level.t;  // Σ_j |a_ij| over the full row
    row.setZero();
    level.inverse_diagonal.resize(A.cols());
    const double* value = A.valuePtr();
    double* coarse = coarse_[l].valuePtr();
    std::fill(coarse, coarse + coarse_[l].nonZeros(), 0.0);
    Eigen::Index k = 0;
    for (Eigen::Index c = 0; c < A.cols(); ++c)
      for (Matrix::InnerIterator it(A, c); it; ++it, ++k) {
        if (it.row() < c) continue;
        const double a = value[k];
        row[c] += std::abs(a);
        if (it.row() == c) {
          level.inverse_diagonal[c] = 1.0 / a;
        } else {
          row[it.row()] += std::abs(a);
        }
        coarse[level.target[static_cast<std::size_t>(k)]] += a;
        if (level.twice[static_cast<std::size_t>(k)])
          coarse[level.target[static_cast<std::size_t>(k)]] += a;
      }
    // Gershgorin: ρ(D⁻¹A) ≤ max_i Σ_j |a_ij| / a_ii, so ω ρ ≤ 4/3 < 2 and Jacobi converges.
    level.omega = 4.0 / (3.0 * (row.array() * level.inverse_diagonal.array()).maxCoeff());
  }
  direct_.factorize(levels_.empty() ? fine : coarse_.back());
}

void Multigrid::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (l == levels_.size()) {
    x = direct_.solve(b);
    return;
  }
  Level& level = levels_[l];
  const double w = level.omega;
  // Pre-smoothing from x = 0, the coarse correction of the residual, post-smoothing.
  x = w * level.inverse_diagonal.cwiseProduct(b);
  for (int s = 1; s < kSweeps; ++s) {
    level.product.multiply(*level.A, x, level.t, threads_);
    x += w * level.inverse_diagonal.cwiseProduct(b - level.t);
  }
  // The residual b − A x summed over each aggregate, the coarse solve, and its correction spread
  // back (work vectors sized with the hierarchy: nothing is allocated per cycle).
  level.product.multiply(*level.A, x, level.t, threads_);
  level.coarse_b.setZero();
  for (std::size_t i = 0; i < level.aggregate.size(); ++i) {
    const Eigen::Index fine = 3 * static_cast<Eigen::Index>(i);
    level.coarse_b.segment<3>(3 * level.aggregate[i]) +=
        b.segment<3>(fine) - level.t.segment<3>(fine);
  }
  cycle(l + 1, level.coarse_b, level.coarse_x);
  for (std::size_t i = 0; i < level.aggregate.size(); ++i)
    x.segment<3>(3 * static_cast<Eigen::Index>(i)) +=
        kOverCorrection * level.coarse_x.segment<3>(3 * level.aggregate[i]);
  for (int s = 0; s < kSweeps; ++s) {
    level.product.multiply(*level.A, x, level.t, threads_);
    x += w * level.inverse_diagonal.cwiseProduct(b - level.t);
  }
}

void Multigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) { cycle(0, r, z); }

}  // namespace ressort
