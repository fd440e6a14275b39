// Implicit Euler's conjugate gradients split in chunks (integrators/conjugate_gradient.hpp,
// engine/README.md §16): the product with a lower triangle equals Eigen's, bit for bit on a band
// narrower than a chunk and to rounding on any pattern; solves are bit-identical on every thread
// count and reach what Eigen's ConjugateGradient reaches.
#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <random>
#include <vector>

#include "integrators/conjugate_gradient.hpp"
#include "integrators/multigrid.hpp"
#include "parallel.hpp"

namespace ressort {
namespace {

constexpr Eigen::Index kUnknowns = 3 * parallel::kChunk;  // one chunk of the solver

// A symmetric, diagonally dominant (so positive-definite) matrix of n unknowns stored as its
// lower triangle, with `per_column` off-diagonal entries per column at most `reach` rows below
// the diagonal.
Eigen::SparseMatrix<double> random_spd(Eigen::Index n, int per_column, Eigen::Index reach,
                                       unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    std::uniform_int_distribution<Eigen::Index> below(1, reach);
    for (int k = 0; k < per_column; ++k) {
      const Eigen::Index i = j + below(rng);
      if (i >= n) continue;
      const double a = value(rng);
      entries.emplace_back(static_cast<int>(i), static_cast<int>(j), a);
      row_sum[i] += std::abs(a);
      row_sum[j] += std::abs(a);
    }
  }
  for (Eigen::Index j = 0; j < n; ++j)
    entries.emplace_back(static_cast<int>(j), static_cast<int>(j), 1.0 + row_sum[j]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// Implicit Euler's pattern (integrators/implicit_euler.cpp): a full 3×3 block on the diagonal
// (its upper entries stored and unread) and random 3×3 blocks at most `reach` block rows below
// it, diagonally dominant; the product then takes the columns three at a time.
Eigen::SparseMatrix<double> random_block_spd(Eigen::Index blocks, int per_column,
                                             Eigen::Index reach, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(3 * blocks);
  for (Eigen::Index b = 0; b < blocks; ++b) {
    std::uniform_int_distribution<Eigen::Index> below(1, reach);
    for (int k = 0; k < per_column; ++k) {
      const Eigen::Index a = b + below(rng);
      if (a >= blocks) continue;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          const double v = value(rng);
          entries.emplace_back(static_cast<int>(3 * a + p), static_cast<int>(3 * b + q), v);
          row_sum[3 * a + p] += std::abs(v);
          row_sum[3 * b + q] += std::abs(v);
        }
    }
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const double v = p == q ? 0.0 : 0.25 * value(rng);
        entries.emplace_back(static_cast<int>(3 * b + p), static_cast<int>(3 * b + q), v);
        row_sum[3 * b + p] += std::abs(v);
      }
  }
  for (Eigen::Index j = 0; j < 3 * blocks; ++j)
    entries.emplace_back(static_cast<int>(j), static_cast<int>(j), 1.0 + 2.0 * row_sum[j]);
  Eigen::SparseMatrix<double> A(3 * blocks, 3 * blocks);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

Eigen::VectorXd random_vector(Eigen::Index n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = value(rng);
  return v;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

// A band of 800 unknowns (a 256-wide cloth's is 3 × 257) over 2.4 chunks: only the chunk
// before reaches a row, so each row sums Eigen's terms in Eigen's order, scalar entries or 3×3
// blocks taken three columns at a time.
TEST(ConjugateGradient, ProductIsEigensBitForBitOnABand) {
  const Eigen::Index n = 2 * kUnknowns + kUnknowns / 2;
  for (const Eigen::SparseMatrix<double>& A :
       {random_spd(n, 6, 800, 1), random_block_spd(n / 3, 3, 260, 8)}) {
    const Eigen::VectorXd p = random_vector(n, 2);
    const Eigen::VectorXd eigen = A.selfadjointView<Eigen::Lower>() * p;
    ConjugateGradient cg(A);
    for (int threads : {1, 2, 3}) {
      Eigen::VectorXd y;
      cg.multiply(A, p, y, threads);
      EXPECT_TRUE(same_bits(y, eigen)) << threads << " threads, " << A.nonZeros() << " entries";
    }
  }
}

// Entries reaching two and three chunks down: rows then add several chunks' sums, in chunk
// order. Equal to Eigen's to rounding (relative 1e-13 of the row's magnitude: a few ulps of
// sums of a dozen terms of size 1), and bit-identical on 1, 2 and 3 threads.
TEST(ConjugateGradient, ProductOverSeveralChunksIsTheSameOnEveryThreadCount) {
  const Eigen::Index n = 3 * kUnknowns + 99;
  for (const Eigen::SparseMatrix<double>& A :
       {random_spd(n, 4, 2 * kUnknowns + 50, 3), random_block_spd(n / 3, 2, kUnknowns, 9)}) {
    const Eigen::VectorXd p = random_vector(n, 4);
    const Eigen::VectorXd eigen = A.selfadjointView<Eigen::Lower>() * p;
    ConjugateGradient cg(A);
    Eigen::VectorXd one;
    cg.multiply(A, p, one, 1);
    EXPECT_LT((one - eigen).cwiseAbs().maxCoeff(), 1e-13 * eigen.cwiseAbs().maxCoeff());
    EXPECT_FALSE(same_bits(one, eigen)) << "no row summed several chunks: the test lost its point";
    for (int threads : {2, 3}) {
      Eigen::VectorXd y;
      cg.multiply(A, p, y, threads);
      EXPECT_TRUE(same_bits(y, one)) << threads << " threads";
    }
  }
}

// A solve from a warm start on both preconditioners: the same bits on 1, 2 and 3 threads, and
// Eigen's ConjugateGradient's answer. The reductions differ from Eigen's in rounding only, so
// the iteration counts agree within one and the solutions within the tolerance's reach.
TEST(ConjugateGradient, SolvesAreTheSameOnEveryThreadCountAndMatchEigen) {
  const Eigen::Index n = 2 * kUnknowns + 333;
  for (const Eigen::SparseMatrix<double>& A :
       {random_spd(n, 6, kUnknowns + 10, 5), random_block_spd(n / 3, 3, kUnknowns / 3 + 5, 10)}) {
    const Eigen::VectorXd b = random_vector(n, 6);
    const Eigen::VectorXd guess = 0.1 * random_vector(n, 7);
    constexpr double kTolerance = 1e-10;
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> eigen;
    eigen.setTolerance(kTolerance);
    eigen.compute(A);
    const Eigen::VectorXd reference = eigen.solveWithGuess(b, guess);
    Eigen::IncompleteCholesky<double, Eigen::Lower> ic;
    ic.compute(A);
    for (const bool jacobi : {true, false}) {
      ConjugateGradient::Preconditioner precondition;
      if (!jacobi)
        precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = ic.solve(r); };
      Eigen::VectorXd first;
      int iterations = -1;
      for (int threads : {1, 2, 3}) {
        ConjugateGradient cg(A);
        Eigen::VectorXd x = guess;
        const CgResult r = cg.solve(A, b, x, kTolerance, 1000, threads, precondition);
        EXPECT_TRUE(r.converged);
        EXPECT_LE(r.error, kTolerance);
        // Each solution is within κ · tolerance · |x*| of the exact one; by Gershgorin κ is at most
        // 1 + 4 · (largest row sum of |a_ij|), under 40 here: 1e-8 bounds the two solutions'
        // distance.
        EXPECT_LT((x - reference).norm(), 1e-8 * reference.norm()) << jacobi << " " << threads;
        if (threads == 1) {
          first = x;
          iterations = r.iterations;
          if (jacobi) {
            EXPECT_NEAR(r.iterations, static_cast<int>(eigen.iterations()), 1);
          }
        } else {
          EXPECT_TRUE(same_bits(x, first)) << jacobi << " " << threads << " threads";
          EXPECT_EQ(r.iterations, iterations);
        }
      }
    }
  }
}

// The system of a stiff n×n grid of particles: A = m I + κ L ⊗ I₃, L the grid's graph Laplacian
// with diagonal neighbours (a cloth's structural and shear springs, isotropic), lower triangle
// in implicit Euler's layout (full diagonal blocks). κ/m = 300: the h² k / m of the 128² hanging
// cloth at h = 1/240 s, where Jacobi's iterations double with the side.
Eigen::SparseMatrix<double> stiff_grid(int n) {
  std::vector<Eigen::Triplet<double>> entries;
  const double m = 1.0, kappa = 300.0;
  auto id = [n](int a, int b) { return a * n + b; };
  std::vector<double> degree(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const int neighbours[4][2] = {{a, b + 1}, {a + 1, b}, {a + 1, b + 1}, {a + 1, b - 1}};
      for (const auto& q : neighbours) {
        if (q[0] >= n || q[1] < 0 || q[1] >= n) continue;
        const int i = id(a, b), j = id(q[0], q[1]);
        const int lo = std::min(i, j), hi = std::max(i, j);
        for (int d = 0; d < 3; ++d) entries.emplace_back(3 * hi + d, 3 * lo + d, -kappa);
        degree[static_cast<std::size_t>(i)] += kappa;
        degree[static_cast<std::size_t>(j)] += kappa;
      }
    }
  for (int i = 0; i < n * n; ++i)
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        entries.emplace_back(3 * i + p, 3 * i + q,
                             p == q ? m + degree[static_cast<std::size_t>(i)] : 0.0);
  Eigen::SparseMatrix<double> A(3 * n * n, 3 * n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// Multigrid-preconditioned CG (integrators/multigrid.hpp) reaches the direct solution, and its
// iterations barely grow when the grid's side doubles, where Jacobi's double (the point of it:
// engine/README.md §16).
TEST(Multigrid, IterationsBarelyGrowWithTheGrid) {
  int jacobi_iterations[2] = {0, 0}, multigrid_iterations[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const Eigen::SparseMatrix<double> A = stiff_grid(k == 0 ? 32 : 64);
    const Eigen::VectorXd b = random_vector(A.rows(), 11);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> direct(A);
    const Eigen::VectorXd exact = direct.solve(b);
    ConjugateGradient cg(A);
    Multigrid multigrid;
    multigrid.compute(A, 1);
    EXPECT_GE(multigrid.levels(), 3);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const CgResult with =
        cg.solve(A, b, x, 1e-10, 2000, 1,
                 [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { multigrid.apply(r, z); });
    EXPECT_TRUE(with.converged);
    // κ(A) ≤ 1 + 16 κ/m (Gershgorin) ≈ 4.8e3: |x − x*| ≤ κ · 1e-10 · |x*| < 1e-6 |x*|.
    EXPECT_LT((x - exact).norm(), 1e-6 * exact.norm());
    multigrid_iterations[k] = with.iterations;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
    jacobi_iterations[k] = cg.solve(A, b, y, 1e-10, 2000, 1).iterations;
  }
  EXPECT_GT(jacobi_iterations[1], 1.7 * jacobi_iterations[0]);
  EXPECT_LT(multigrid_iterations[1], 1.4 * multigrid_iterations[0]);
  EXPECT_LT(4 * multigrid_iterations[1], jacobi_iterations[1]);
}

// Its products are ConjugateGradient's chunked ones and everything else runs in a fixed order:
// on a grid of two chunks (72² particles) a solve is the same bits on 1, 2 and 3 threads.
TEST(Multigrid, SolvesAreTheSameOnEveryThreadCount) {
  const Eigen::SparseMatrix<double> A = stiff_grid(72);
  const Eigen::VectorXd b = random_vector(A.rows(), 12);
  Eigen::VectorXd first;
  for (int threads : {1, 2, 3}) {
    ConjugateGradient cg(A);
    Multigrid multigrid;
    multigrid.compute(A, threads);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const CgResult r =
        cg.solve(A, b, x, 1e-10, 2000, threads,
                 [&](const Eigen::VectorXd& q, Eigen::VectorXd& z) { multigrid.apply(q, z); });
    EXPECT_TRUE(r.converged);
    if (threads == 1) {
      first = x;
    } else {
      EXPECT_TRUE(same_bits(x, first)) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace ressort
