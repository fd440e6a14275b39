#include "integrators/fast_mass_spring.hpp"

#include <Eigen/SparseCore>

#include "forces/springs.hpp"

namespace ressort {

namespace {
// The direction part of the local step: d = L0 u, the point of the sphere |d| = L0 nearest to
// the spring's current vector e = x_j − x_i (Liu et al. 2013, §4.2). A degenerate spring has no
// direction: d = e, so it pulls nothing, as spring_force takes its force as zero; a spring of
// zero rest length keeps d = 0 (force k e, smooth through ℓ = 0).
Eigen::Vector3d projected(const forces::SpringFrame& f, const Spring& s) {
  if (s.rest_length == 0.0) return Eigen::Vector3d::Zero();
  if (f.degenerate) return f.d;
  return s.rest_length * f.u;
}
}  // namespace

bool FastMassSpring::matrix_is_current(double h) {
  if (factored_ && generation_ == dyn_.generation() && signature_.front() == h) return true;
  generation_ = dyn_.generation();
  // Compared in place, rewritten only on a difference: a game's input force changes the
  // generation every frame, and that must cost neither an allocation nor a factorization.
  const Model& model = dyn_.model();
  const std::size_t size = 2 + static_cast<std::size_t>(model.size()) + 2 * model.springs.size();
  bool same = factored_ && signature_.size() == size;
  std::size_t k = 0;
  auto record = [&](double value) {
    if (same && signature_[k] != value) same = false;
    if (!same) {
      if (signature_.size() != size) signature_.resize(size);
      signature_[k] = value;
    }
    ++k;
  };
  record(h);
  record(model.viscous_drag);
  for (int i = 0; i < model.size(); ++i) record(model.is_pinned(i) ? 0.0 : model.mass[i]);
  for (const Spring& s : model.springs) {
    record(s.stiffness);
    record(s.damping);
  }
  return same;
}

void FastMassSpring::factor(double h) {
  const Model& model = dyn_.model();
  const int n = model.size();
  reduced_.assign(static_cast<std::size_t>(n), -1);
  free_.clear();
  for (int i = 0; i < n; ++i) {
    if (model.is_pinned(i)) continue;
    reduced_[static_cast<std::size_t>(i)] = static_cast<int>(free_.size());
    free_.push_back(i);
  }
  const int nf = static_cast<int>(free_.size());
  // A = M + h ν I + Σ_s (h² k_s + h c_s) (e_i − e_j)(e_i − e_j)ᵀ over the free particles, lower
  // triangle only (SimplicialLLT reads that half); couplings to pinned particles go to the
  // right-hand side. Duplicate entries are summed by setFromTriplets.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(nf) + 3 * model.springs.size());
  for (int r = 0; r < nf; ++r)
    entries.emplace_back(r, r,
                         model.mass[free_[static_cast<std::size_t>(r)]] + h * model.viscous_drag);
  for (const Spring& s : model.springs) {
    const double w = h * h * s.stiffness + h * s.damping;
    const int ri = reduced_[static_cast<std::size_t>(s.i)];
    const int rj = reduced_[static_cast<std::size_t>(s.j)];
    if (ri >= 0) entries.emplace_back(ri, ri, w);
    if (rj >= 0) entries.emplace_back(rj, rj, w);
    if (ri >= 0 && rj >= 0) entries.emplace_back(std::max(ri, rj), std::min(ri, rj), -w);
  }
  Eigen::SparseMatrix<double> A(nf, nf);
  A.setFromTriplets(entries.begin(), entries.end());
  llt_.compute(A);  // SPD: M > 0 and a weighted graph Laplacian ≥ 0
  factored_ = llt_.info() == Eigen::Success;
  ++factorizations_;
  permutation_ = llt_.permutationP().indices();
  b0_.resize(3, nf);
  rhs_.resize(3, nf);
  x_.resize(3, nf);
  previous_.resize(3, nf);
  z_.resize(3, nf);
  force_.resize(3, n);
  end_.resize(3, n);
}

// A = P⁻¹ L Lᵀ P⁻ᵀ: x = Pᵀ L⁻ᵀ L⁻¹ P b, the substitutions written here over Eigen's factor
// (compressed columns, the diagonal first in each) so that one pass over L serves the three
// coordinates, stored interleaved: Eigen's own solve takes them one at a time, 2.3-3× slower
// on the cloths of engine/README.md §16 (measured 0.93 / 0.40 ms at 32², 6.4 / 2.7 ms at 64²).
// Agrees with Eigen's solve to round-off (1e-16 on those cloths).
void FastMassSpring::solve() {
  const auto& L = llt_.matrixL().nestedExpression();
  const int* start = L.outerIndexPtr();
  const int* row = L.innerIndexPtr();
  const double* value = L.valuePtr();
  const Eigen::Index nf = x_.cols();
  for (Eigen::Index r = 0; r < nf; ++r) z_.col(permutation_[r]) = rhs_.col(r);
  for (Eigen::Index j = 0; j < nf; ++j) {  // L y = P b, forward by columns
    const Eigen::Vector3d y = z_.col(j) / value[start[j]];
    z_.col(j) = y;
    for (int k = start[j] + 1; k < start[j + 1]; ++k) z_.col(row[k]) -= value[k] * y;
  }
  for (Eigen::Index j = nf - 1; j >= 0; --j) {  // Lᵀ z = y, backward by rows of Lᵀ
    Eigen::Vector3d y = z_.col(j);
    for (int k = start[j] + 1; k < start[j + 1]; ++k) y -= value[k] * z_.col(row[k]);
    z_.col(j) = y / value[start[j]];
  }
  for (Eigen::Index r = 0; r < nf; ++r) x_.col(r) = z_.col(permutation_[r]);
}

void FastMassSpring::step(Buffers& buf, const State& in, State& out, double h, int iterations,
                          SolverStats& stats) {
  if (!matrix_is_current(h)) factor(h);
  const Model& model = dyn_.model();
  const int n = model.size();
  if (!buf.has_start(dyn_)) dyn_.acceleration(in.x, in.v, buf.a);

  // Where the pinned particles are at t + h (a driven pin moves at its velocity; the world then
  // sets it exactly), and F_explicit = F(x_n, v_n) − [elastic + implicit damping](x_n, v_n).
  end_ = in.x + h * in.v;
  for (int i = 0; i < n; ++i) force_.col(i) = model.mass[i] * buf.a.col(i);
  force_ += model.viscous_drag * in.v;
  for (const Spring& s : model.springs) {
    const forces::SpringFrame f = forces::spring_frame(in.x.col(s.i), in.x.col(s.j), s.rest_length);
    const Eigen::Vector3d elastic = s.stiffness * (f.d - projected(f, s));  // on i
    const Eigen::Vector3d isotropic = s.damping * (in.v.col(s.j) - in.v.col(s.i));
    force_.col(s.i) -= elastic + isotropic;
    force_.col(s.j) += elastic + isotropic;
  }

  // The constant part of the right-hand side: M (x_n + h v_n) + h² F_explicit + h D x_n and the
  // couplings to pinned particles at t + h.
  const double h2 = h * h;
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const int i = free_[r];
    b0_.col(static_cast<Eigen::Index>(r)) = model.mass[i] * (in.x.col(i) + h * in.v.col(i)) +
                                            h2 * force_.col(i) +
                                            h * model.viscous_drag * in.x.col(i);
  }
  for (const Spring& s : model.springs) {
    const int ri = reduced_[static_cast<std::size_t>(s.i)];
    const int rj = reduced_[static_cast<std::size_t>(s.j)];
    const Eigen::Vector3d damped = h * s.damping * (in.x.col(s.i) - in.x.col(s.j));
    const double w = h2 * s.stiffness + h * s.damping;
    if (ri >= 0) {
      b0_.col(ri) += damped;
      if (rj < 0) b0_.col(ri) += w * end_.col(s.j);
    }
    if (rj >= 0) {
      b0_.col(rj) -= damped;
      if (ri < 0) b0_.col(rj) += w * end_.col(s.i);
    }
  }

  // x⁰ = y, the inertial prediction with the explicit forces (Liu et al. 2013, §4.3).
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const int i = free_[r];
    x_.col(static_cast<Eigen::Index>(r)) =
        in.x.col(i) + h * in.v.col(i) + h2 * force_.col(i) / model.mass[i];
  }
  auto position = [&](int i) -> Eigen::Vector3d {
    const int r = reduced_[static_cast<std::size_t>(i)];
    return r >= 0 ? Eigen::Vector3d(x_.col(r)) : Eigen::Vector3d(end_.col(i));
  };
  for (int k = 0; k < iterations; ++k) {
    // Local step: each spring's direction from the current iterate; global step: one solve.
    rhs_ = b0_;
    for (const Spring& s : model.springs) {
      const Eigen::Vector3d pull =
          h2 * s.stiffness *
          projected(forces::spring_frame(position(s.i), position(s.j), s.rest_length), s);
      const int ri = reduced_[static_cast<std::size_t>(s.i)];
      const int rj = reduced_[static_cast<std::size_t>(s.j)];
      if (ri >= 0) rhs_.col(ri) -= pull;
      if (rj >= 0) rhs_.col(rj) += pull;
    }
    previous_ = x_;
    solve();
  }

  out.x = end_;
  out.v = in.v;
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const int i = free_[r];
    out.x.col(i) = x_.col(static_cast<Eigen::Index>(r));
    out.v.col(i) = (out.x.col(i) - in.x.col(i)) / h;
  }

  ++stats.solves;
  stats.last_iterations = iterations;
  stats.total_iterations += iterations;
  double moved = 0.0, change = 0.0;
  for (std::size_t r = 0; r < free_.size(); ++r) {
    const int i = free_[r];
    const auto col = x_.col(static_cast<Eigen::Index>(r));
    moved += (col - in.x.col(i)).squaredNorm();
    change += (col - previous_.col(static_cast<Eigen::Index>(r))).squaredNorm();
  }
  stats.last_error = moved > 0.0 ? std::sqrt(change / moved) : 0.0;
}

}  // namespace ressort
