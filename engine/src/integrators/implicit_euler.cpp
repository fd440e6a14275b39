#include "integrators/implicit_euler.hpp"

#include <algorithm>

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"

namespace ressort {

ImplicitEuler::ImplicitEuler(const Dynamics& dyn) : dyn_(dyn) {
  const Model& model = dyn.model();
  const int n = model.size();
  reduced_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (!model.is_pinned(i)) {
      reduced_[static_cast<std::size_t>(i)] = static_cast<int>(free_.size());
      free_.push_back(i);
    }
  }
  const int nf = static_cast<int>(free_.size());

  // Sparsity pattern: explicit zeros in every block that any step may write — the diagonal block
  // of each free particle and, A being symmetric, the lower block of each coupled pair of free
  // particles (block row > block column; the solvers read the lower triangle only, and the upper
  // entries of a diagonal block are stored but unread). Built column by column into reserved
  // space (no triplet list, no transposed copy: at 256² the triplets alone took 85 MB, and the
  // lower half holds 35 MB of the full matrix's 63, engine/README.md §16); the block columns'
  // neighbours sorted and unique.
  std::vector<int> first(static_cast<std::size_t>(nf) + 1, 0), neighbours;
  auto for_each_pair = [&](auto&& f) {
    for (const Spring& s : model.springs) f(s.i, s.j);
    if (model.gravitation) {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) f(i, j);
    }
  };
  auto reduced = [&](int i) { return reduced_[static_cast<std::size_t>(i)]; };
  for_each_pair([&](int i, int j) {
    if (reduced(i) < 0 || reduced(j) < 0) return;
    ++first[static_cast<std::size_t>(std::min(reduced(i), reduced(j))) + 1];
  });
  for (int r = 0; r < nf; ++r) {
    ++first[static_cast<std::size_t>(r) + 1];  // the diagonal block
    first[static_cast<std::size_t>(r) + 1] += first[static_cast<std::size_t>(r)];
  }
  neighbours.resize(static_cast<std::size_t>(first.back()));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int r = 0; r < nf; ++r)
    neighbours[static_cast<std::size_t>(fill[static_cast<std::size_t>(r)]++)] = r;
  for_each_pair([&](int i, int j) {
    const int ri = reduced(i), rj = reduced(j);
    if (ri < 0 || rj < 0) return;
    neighbours[static_cast<std::size_t>(fill[static_cast<std::size_t>(std::min(ri, rj))]++)] =
        std::max(ri, rj);
  });
  Eigen::VectorXi per_column(3 * nf);
  std::vector<int> unique_end(static_cast<std::size_t>(nf));
  for (int r = 0; r < nf; ++r) {
    auto begin = neighbours.begin() + first[static_cast<std::size_t>(r)];
    auto end = neighbours.begin() + first[static_cast<std::size_t>(r) + 1];
    std::sort(begin, end);
    end = std::unique(begin, end);
    unique_end[static_cast<std::size_t>(r)] = static_cast<int>(end - neighbours.begin());
    per_column.segment<3>(3 * r).setConstant(3 * static_cast<int>(end - begin));
  }
  A_.resize(3 * nf, 3 * nf);
  // A body with every particle pinned has no unknowns: nothing to reserve or compress (Eigen's
  // reserve of an empty pattern then makeCompressed() reads past its arrays, as ASan reports).
  if (nf > 0) {
    A_.reserve(per_column);
    for (int r = 0; r < nf; ++r)
      for (int q = 0; q < 3; ++q)
        for (int k = first[static_cast<std::size_t>(r)];
             k < unique_end[static_cast<std::size_t>(r)]; ++k)
          for (int p = 0; p < 3; ++p)
            A_.insert(3 * neighbours[static_cast<std::size_t>(k)] + p, 3 * r + q) = 0.0;
    A_.makeCompressed();
    cg_ = ConjugateGradient(A_);
  }

  // Offsets of every block, so assembly writes values without searching.
  for (int r = 0; r < nf; ++r) diagonal_.push_back(block_offsets(r, r));
  for (const Spring& s : model.springs) spring_couplings_.push_back(make_coupling(s.i, s.j));
  if (model.gravitation) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) gravitation_couplings_.push_back(make_coupling(i, j));
  }

  force_.resize(3, n);
  kv_.resize(3, n);
  q_.resize(3, n);
  rhs_.resize(3 * nf);
  dv_ = Eigen::VectorXd::Zero(3 * nf);
  prescribed_.resize(3 * nf);
  constrained_rhs_.resize(3 * nf);
  reaction_ = Eigen::VectorXd::Zero(3 * nf);
  fixed_dof_.assign(static_cast<std::size_t>(3 * nf), 0);
}

void ImplicitEuler::solve(const Eigen::VectorXd& rhs, const SolverSettings& settings,
                          SolverStats& stats) {
  ++stats.solves;
  auto iterate = [&](const ConjugateGradient::Preconditioner& precondition) {
    // Warm start: Δv changes slowly between steps.
    const CgResult cg = cg_.solve(A_, rhs, dv_, settings.tolerance, settings.max_iterations,
                                  dyn_.threads(), precondition);
    stats.last_iterations = cg.iterations;
    stats.last_error = cg.error;
    stats.total_iterations += cg.iterations;
    if (!cg.converged) ++stats.unconverged;
  };
  switch (settings.method) {
    case LinearSolver::cg_jacobi:
      iterate({});
      return;
    case LinearSolver::cg_incomplete_cholesky:
      incomplete_cholesky_.compute(A_);
      iterate(
          [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = incomplete_cholesky_.solve(r); });
      return;
    case LinearSolver::cg_multigrid:
      multigrid_.compute(A_, dyn_.threads());
      iterate([&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { multigrid_.apply(r, z); });
      return;
    case LinearSolver::direct_ldlt: {
      // The pattern never changes (solve_constrained rewrites values only): order once.
      if (!analyzed_) ldlt_.analyzePattern(A_);
      analyzed_ = true;
      ldlt_.factorize(A_);
      dv_ = ldlt_.solve(rhs);
      const double b = rhs.norm();
      stats.last_iterations = 0;
      stats.last_error =
          b > 0.0 ? (A_.selfadjointView<Eigen::Lower>() * dv_ - rhs).norm() / b : 0.0;
      if (ldlt_.info() != Eigen::Success || !(stats.last_error <= settings.tolerance))
        ++stats.unconverged;
      return;
    }
  }
}

void ImplicitEuler::solve_constrained(const std::vector<Hold>& holds,
                                      const SolverSettings& settings, SolverStats& stats) {
  // The step's unconstrained matrix, kept for the reactions and for the next solve of the same
  // step (each one rewrites A_'s values). The pattern never changes: it is copied once, and
  // every later step copies the values only.
  if (!saved_) {
    if (A0_.nonZeros() != A_.nonZeros()) {
      A0_ = A_;
    } else {
      std::copy(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), A0_.valuePtr());
    }
    saved_ = true;
  } else {
    std::copy(A0_.valuePtr(), A0_.valuePtr() + A0_.nonZeros(), A_.valuePtr());
  }
  if (blocks_.empty()) {
    for (int bj = 0; bj < static_cast<int>(free_.size()); ++bj)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A_, 3 * bj); it; ++it)
        if (it.row() % 3 == 0) {
          const int bi = static_cast<int>(it.row() / 3);
          blocks_.push_back({bi, bj, block_offsets(bi, bj)});
        }
    rotated_.assign(free_.size(), 0);
    frames_.assign(free_.size(), Eigen::Matrix3d::Identity());
    impulse_.resize(rhs_.size());
  }
  // In each held particle's frame R (Q = diag(R)): Qᵀ A Q Δv' = Qᵀ (b + f), Δv = Q Δv', so that
  // a held normal is one degree of freedom (Baraff & Witkin §5.3 filter the same directions).
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const Hold& hold = holds[static_cast<std::size_t>(free_[r])];
    const auto seg = 3 * static_cast<Eigen::Index>(r);
    rotated_[r] = hold.held == 1;
    frames_[r] = rotated_[r] ? hold.frame : Eigen::Matrix3d::Identity();
    impulse_.segment<3>(seg) = hold.impulse;
    constrained_rhs_.segment<3>(seg) =
        frames_[r].transpose() * (rhs_.segment<3>(seg) + hold.impulse);
    const Eigen::Vector3d dv = frames_[r].transpose() * hold.dv;
    dv_.segment<3>(seg) = frames_[r].transpose() * dv_.segment<3>(seg);  // the warm start
    for (int k = 0; k < 3; ++k) {
      fixed_dof_[3 * r + static_cast<std::size_t>(k)] = k < hold.held;
      prescribed_[seg + k] = k < hold.held ? dv[k] : 0.0;
    }
  }
  double* values = A_.valuePtr();
  for (const Block& b : blocks_) {
    if (!rotated_[static_cast<std::size_t>(b.bi)] && !rotated_[static_cast<std::size_t>(b.bj)])
      continue;
    Eigen::Matrix3d m;
    for (int q = 0; q < 3; ++q)
      for (int p = 0; p < 3; ++p) m(p, q) = values[b.o.column[q] + p];
    m = frames_[static_cast<std::size_t>(b.bi)].transpose() * m *
        frames_[static_cast<std::size_t>(b.bj)];
    for (int q = 0; q < 3; ++q)
      for (int p = 0; p < 3; ++p) values[b.o.column[q] + p] = m(p, q);
  }
  // Symmetric elimination: b_free −= A_free,held Δv_held; then rows and columns of the held
  // unknowns become the identity with right-hand side Δv_held, so the solver returns them.
  constrained_rhs_ -= A_.selfadjointView<Eigen::Lower>() * prescribed_;
  for (Eigen::Index col = 0; col < A_.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A_, col); it; ++it) {
      if (fixed_dof_[static_cast<std::size_t>(it.row())] ||
          fixed_dof_[static_cast<std::size_t>(col)]) {
        it.valueRef() = it.row() == col ? 1.0 : 0.0;
      }
    }
    if (fixed_dof_[static_cast<std::size_t>(col)]) {
      constrained_rhs_[col] = prescribed_[col];
      dv_[col] = prescribed_[col];
    }
  }
  solve(constrained_rhs_, settings, stats);
  for (std::size_t r = 0; r < free_.size(); ++r) {
    if (!rotated_[r]) continue;
    const auto seg = 3 * static_cast<Eigen::Index>(r);
    dv_.segment<3>(seg) = frames_[r] * dv_.segment<3>(seg);
  }
  reaction_ = A0_.selfadjointView<Eigen::Lower>() * dv_ - rhs_ - impulse_;
}

ImplicitEuler::BlockOffsets ImplicitEuler::block_offsets(int bi, int bj) const {
  BlockOffsets o{};
  for (int q = 0; q < 3; ++q) {
    const int col = 3 * bj + q;
    const int* begin = A_.innerIndexPtr() + A_.outerIndexPtr()[col];
    const int* end = A_.innerIndexPtr() + A_.outerIndexPtr()[col + 1];
    const int* row = std::lower_bound(begin, end, 3 * bi);
    o.column[q] = static_cast<int>(row - A_.innerIndexPtr());
  }
  return o;
}

ImplicitEuler::Coupling ImplicitEuler::make_coupling(int i, int j) const {
  Coupling c{};
  c.i = i;
  c.j = j;
  const int ri = reduced_[static_cast<std::size_t>(i)], rj = reduced_[static_cast<std::size_t>(j)];
  c.i_free = ri >= 0;
  c.j_free = rj >= 0;
  if (c.i_free) c.ii = block_offsets(ri, ri);
  if (c.j_free) c.jj = block_offsets(rj, rj);
  if (c.i_free && c.j_free) c.lower = block_offsets(std::max(ri, rj), std::min(ri, rj));
  return c;
}

void ImplicitEuler::add_block(const BlockOffsets& o, const Eigen::Matrix3d& m) {
  double* values = A_.valuePtr();
  for (int q = 0; q < 3; ++q)
    for (int p = 0; p < 3; ++p) values[o.column[q] + p] += m(p, q);
}

// A pair force depends on x_j − x_i and v_j − v_i only, so ∂F_i/∂x_i = −∂F_i/∂x_j. With
// block = h ∂F_i/∂v_j + h² ∂F_i/∂x_j, A = M − h ∂F/∂v − h² ∂F/∂x gets A_ii += block, A_jj += block,
// A_ij −= block, A_ji −= block; the block is symmetric (every pair force's is), so A_ij = A_ji and
// only the lower one is stored.
void ImplicitEuler::add_coupling(const Coupling& c, const Eigen::Matrix3d& block) {
  if (c.i_free) add_block(c.ii, block);
  if (c.j_free) add_block(c.jj, block);
  if (c.i_free && c.j_free) add_block(c.lower, -block);
}

namespace {

// Bullet's stiffness block ∂F_i/∂x_j = k [u uᵀ + (1 − L0/ℓ)(I − u uᵀ)], N/m, without the clamp of
// forces::spring_stiffness_block: btDeformableMassSpringForce::addScaledElasticForceDifferential
// (btDeformableMassSpringForce.h, Bullet 3.24) keeps the negative transverse term of a
// compressed spring, and the predicted-position variant reproduces Bullet's step exactly.
Eigen::Matrix3d unclamped_stiffness_block(const forces::SpringFrame& f, const Spring& s) {
  if (f.degenerate) {
    return s.rest_length == 0.0 ? Eigen::Matrix3d(s.stiffness * Eigen::Matrix3d::Identity())
                                : Eigen::Matrix3d::Zero();
  }
  const Eigen::Matrix3d uu = f.u * f.u.transpose();
  const double geometric = 1.0 - s.rest_length / f.length;
  return s.stiffness * (uu + geometric * (Eigen::Matrix3d::Identity() - uu));
}

}  // namespace

void ImplicitEuler::step(const State& in, State& out, double h, const SolverSettings& settings,
                         SolverStats& stats) {
  const Model& model = dyn_.model();
  if (free_.empty()) {  // everything pinned: nothing moves
    out.x = in.x;
    out.v = in.v;
    return;
  }
  const bool predicted = settings.linearization == ImplicitLinearization::predicted_position;
  // Linearization point: x (Baraff & Witkin) or the predicted q = x + h v (Bullet's variant:
  // btDeformableBodySolver::updateTempPosition sets m_q = m_x + h m_v with m_v = v(n) before its
  // single Newton step, btDeformableBodySolver.cpp).
  if (predicted) q_ = in.x + h * in.v;
  const Eigen::Matrix3Xd& at = predicted ? q_ : in.x;
  dyn_.forces(at, in.v, force_);

  // Assemble A = M + h D + h² K (D = −∂F/∂v, K = −∂F/∂x, both symmetric positive semidefinite
  // for springs in the clamped form) and accumulate (∂F/∂x) v for the right-hand side.
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
  const double drag = model.viscous_drag;
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const double m = model.mass[free_[r]];
    add_block(diagonal_[r], (m + h * drag) * Eigen::Matrix3d::Identity());
  }
  kv_.setZero();
  for (std::size_t k = 0; k < model.springs.size(); ++k) {
    const Spring& s = model.springs[k];
    const forces::SpringFrame f = forces::spring_frame(in.x.col(s.i), in.x.col(s.j), s.rest_length);
    if (!predicted) {
      const Eigen::Matrix3d K = forces::spring_stiffness_block(f, s);
      const Eigen::Matrix3d D = forces::spring_damping_block(f, s);
      add_coupling(spring_couplings_[k], h * D + (h * h) * K);
      const Eigen::Vector3d kv = K * (in.v.col(s.j) - in.v.col(s.i));
      kv_.col(s.i) += kv;
      kv_.col(s.j) -= kv;
      continue;
    }
    // Bullet's variant: elastic force and stiffness at q; the axial damping force and its
    // Jacobian keep the direction of x (addScaledDampingForce and
    // addScaledDampingForceDifferential read m_x, btDeformableMassSpringForce.h). F was
    // evaluated with the direction of q: swap the damping term for the one along x's direction.
    const forces::SpringFrame fq = forces::spring_frame(q_.col(s.i), q_.col(s.j), s.rest_length);
    add_coupling(spring_couplings_[k], h * forces::spring_damping_block(f, s) +
                                           (h * h) * unclamped_stiffness_block(fq, s));
    if (s.damping != 0.0) {
      const Eigen::Vector3d w = in.v.col(s.j) - in.v.col(s.i);
      const Eigen::Vector3d fix = s.damping * (w.dot(f.u) * f.u - w.dot(fq.u) * fq.u);
      force_.col(s.i) += fix;
      force_.col(s.j) -= fix;
    }
  }
  if (model.gravitation) {
    for (const Coupling& c : gravitation_couplings_) {
      const Eigen::Matrix3d J = forces::gravitation_block(
          *model.gravitation, model.mass[c.i], model.mass[c.j], at.col(c.j) - at.col(c.i));
      add_coupling(c, (h * h) * J);
      if (predicted) continue;
      const Eigen::Vector3d jv = J * (in.v.col(c.j) - in.v.col(c.i));
      kv_.col(c.i) += jv;
      kv_.col(c.j) -= jv;
    }
  }

  // b = h (F + h (∂F/∂x) v) on the free particles (Baraff & Witkin), or b = h F(q, v) when
  // linearized at q, where kv_ stays zero (the h ∂F/∂x v term is already in F(q)).
  for (std::size_t r = 0; r < free_.size(); ++r) {
    rhs_.segment<3>(3 * static_cast<Eigen::Index>(r)) =
        h * (force_.col(free_[r]) + h * kv_.col(free_[r]));
  }

  saved_ = false;  // A_ is this step's unconstrained matrix again
  solve(rhs_, settings, stats);

  // v' = v + Δv, x' = x + h v' (pinned particles keep v = 0).
  out.v = in.v;
  for (std::size_t r = 0; r < free_.size(); ++r) {
    out.v.col(free_[r]) += dv_.segment<3>(3 * static_cast<Eigen::Index>(r));
  }
  out.x = in.x + h * out.v;
}

}  // namespace ressort
