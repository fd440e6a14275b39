#include "integrators/multigrid.hpp"

#include <algorithm>
#include <cmath>

namespace ressort {

namespace {

// A level of at most this many particles is factored instead of coarsened.
constexpr Eigen::Index kCoarsest = 64;
// Damped-Jacobi sweeps before and after each coarse correction.
constexpr int kSweeps = 2;

// The particle graph of a full matrix of 3×3 blocks: the particles each particle's block
// column touches, itself excluded, in increasing order.
std::vector<std::vector<int>> block_graph(const Multigrid::Matrix& A) {
  const Eigen::Index n = A.cols() / 3;
  std::vector<std::vector<int>> graph(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) {
    std::vector<int>& near = graph[static_cast<std::size_t>(j)];
    for (int q = 0; q < 3; ++q)
      for (Multigrid::Matrix::InnerIterator it(A, 3 * j + q); it; ++it) {
        const int i = static_cast<int>(it.row() / 3);
        if (i != j) near.push_back(i);
      }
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

// An upper bound of ρ(D⁻¹A) by Gershgorin: max over rows of Σ_j |a_ij| / a_ii.
double jacobi_radius_bound(const Multigrid::Matrix& A, const Eigen::VectorXd& inverse_diagonal) {
  Eigen::VectorXd row = Eigen::VectorXd::Zero(A.rows());
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Multigrid::Matrix::InnerIterator it(A, j); it; ++it) row[it.row()] += std::abs(it.value());
  return (row.array() * inverse_diagonal.array()).maxCoeff();
}

}  // namespace

void Multigrid::compute(const Matrix& lower) {
  const bool same_pattern = analyzed_ && lower.nonZeros() == pattern_size_;
  Matrix current = lower.selfadjointView<Eigen::Lower>();
  std::size_t l = 0;
  while (current.cols() / 3 > kCoarsest) {
    if (!same_pattern) {
      if (levels_.size() <= l) levels_.emplace_back();
      Level& made = levels_[l];
      made.coarse = aggregate(block_graph(current), made.aggregate);
      // Stop where aggregation no longer coarsens (a graph of isolated particles).
      if (made.coarse * 4 > current.cols() / 3 * 3) {
        levels_.resize(l);
        break;
      }
    } else if (l >= levels_.size()) {
      break;
    }
    Level& level = levels_[l];
    level.A = std::move(current);
    const Matrix& A = level.A;
    level.inverse_diagonal = A.diagonal().cwiseInverse();
    const double rho = jacobi_radius_bound(A, level.inverse_diagonal);
    level.omega = 4.0 / (3.0 * rho);
    if (!same_pattern) {
      // Tentative prolongator: each particle's three coordinates take its aggregate's; smoothed,
      // P = (I − ω D⁻¹ A) P0 with ω = 4 / (3 ρ(D⁻¹A)). Made with the first matrix of a pattern
      // and kept: any P of full rank keeps the cycle symmetric positive definite, and the coarse
      // operators below are rebuilt from each step's matrix.
      Matrix P0(A.cols(), 3 * static_cast<Eigen::Index>(level.coarse));
      std::vector<Eigen::Triplet<double>> ones;
      ones.reserve(static_cast<std::size_t>(A.cols()));
      for (std::size_t i = 0; i < level.aggregate.size(); ++i)
        for (int d = 0; d < 3; ++d)
          ones.emplace_back(static_cast<int>(3 * i) + d, 3 * level.aggregate[i] + d, 1.0);
      P0.setFromTriplets(ones.begin(), ones.end());
      Matrix smoothing = level.inverse_diagonal.asDiagonal() * Matrix(A * P0);
      smoothing *= level.omega;
      level.P = P0 - smoothing;
      level.R = level.P.transpose();
    }
    current = level.R * Matrix(A * level.P);
    level.r.resize(A.cols());
    ++l;
  }
  if (!same_pattern) levels_.resize(l);
  coarsest_ = current;
  if (!same_pattern) direct_.analyzePattern(coarsest_);
  direct_.factorize(coarsest_);
  analyzed_ = true;
  pattern_size_ = lower.nonZeros();
}

void Multigrid::cycle(std::size_t l, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (l == levels_.size()) {
    x = direct_.solve(b);
    return;
  }
  Level& level = levels_[l];
  const double w = level.omega;
  // A is symmetric, so A x is computed as Aᵀ x: a gather row by row (dot products of A's
  // columns), where the column-major product would scatter. Pre-smoothing from x = 0, the coarse
  // correction of the residual, post-smoothing.
  x = w * level.inverse_diagonal.cwiseProduct(b);
  for (int s = 1; s < kSweeps; ++s) {
    level.r.noalias() = b - level.A.transpose() * x;
    x += w * level.inverse_diagonal.cwiseProduct(level.r);
  }
  level.r.noalias() = b - level.A.transpose() * x;
  const Eigen::VectorXd coarse_b = level.P.transpose() * level.r;
  Eigen::VectorXd coarse_x;
  cycle(l + 1, coarse_b, coarse_x);
  x += level.P * coarse_x;
  for (int s = 0; s < kSweeps; ++s) {
    level.r.noalias() = b - level.A.transpose() * x;
    x += w * level.inverse_diagonal.cwiseProduct(level.r);
  }
}

void Multigrid::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) { cycle(0, r, z); }

}  // namespace ressort
