#include "integrators/fast_mass_spring.hpp"

#include <Eigen/SparseCore>
#include <cmath>
#include <utility>

#include "forces/springs.hpp"

namespace ressort {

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
  lower_rows_ = llt_.matrixL().nestedExpression();
  const std::size_t m = model.springs.size();
  for (auto* v : {&from_, &to_, &row_from_, &row_to_}) v->resize(m);
  for (auto* v : {&weight_, &rest_, &dx_, &dy_, &dz_, &pull_}) v->resize(m);
  for (std::size_t t = 0; t < m; ++t) {
    const Spring& s = model.springs[t];
    const int ri = reduced_[static_cast<std::size_t>(s.i)];
    const int rj = reduced_[static_cast<std::size_t>(s.j)];
    from_[t] = 3 * s.i;
    to_[t] = 3 * s.j;
    row_from_[t] = 3 * (ri >= 0 ? ri : nf);
    row_to_[t] = 3 * (rj >= 0 ? rj : nf);
  }
  b0_.resize(3, nf);
  rhs_.resize(3, nf + 1);  // the spare last column takes the pinned ends' pulls
  p_.resize(3, n);
  x_.resize(3, nf);
  previous_.resize(3, nf);
  z_.resize(3, nf);
  force_.resize(3, n);
  end_.resize(3, n);
}

namespace {
// Σ_k value[k] z_{index[k]} over k in [begin, end) for the three interleaved coordinates of z,
// summed in two interleaved halves: one running sum is a chain of dependent additions, two let
// the processor overlap them.
Eigen::Vector3d sparse_dot(const int* index, const double* value, int begin, int end,
                           const double* z) {
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, b0 = 0.0, b1 = 0.0, b2 = 0.0;
  int k = begin;
  for (; k + 1 < end; k += 2) {
    const double* za = z + 3 * index[k];
    const double* zb = z + 3 * index[k + 1];
    const double va = value[k], vb = value[k + 1];
    a0 += va * za[0];
    a1 += va * za[1];
    a2 += va * za[2];
    b0 += vb * zb[0];
    b1 += vb * zb[1];
    b2 += vb * zb[2];
  }
  if (k < end) {
    const double* za = z + 3 * index[k];
    a0 += value[k] * za[0];
    a1 += value[k] * za[1];
    a2 += value[k] * za[2];
  }
  return {a0 + b0, a1 + b1, a2 + b2};
}
}  // namespace

// A = P⁻¹ L Lᵀ P⁻ᵀ: x = Pᵀ L⁻ᵀ L⁻¹ P b, the substitutions written here over Eigen's factor so
// that one pass over L serves the three coordinates, stored interleaved: Eigen's own solve takes
// them one at a time, 2.3-3× slower on the cloths of engine/README.md §16. Both passes read
// (gather) instead of scattering updates: the forward one by the rows of L (lower_rows_, a
// row-major copy, the diagonal last in each row), the backward one by its columns (Eigen's
// compressed columns, the diagonal first), that is by the rows of Lᵀ. Agrees with Eigen's solve
// to round-off (1e-16 on those cloths).
void FastMassSpring::solve() {
  const Eigen::Index nf = x_.cols();
  for (Eigen::Index r = 0; r < nf; ++r) z_.col(permutation_[r]) = rhs_.col(r);
  double* z = z_.data();
  {  // L y = P b
    const int* start = lower_rows_.outerIndexPtr();
    const int* column = lower_rows_.innerIndexPtr();
    const double* value = lower_rows_.valuePtr();
    for (Eigen::Index j = 0; j < nf; ++j) {
      const int diagonal = start[j + 1] - 1;
      const Eigen::Vector3d sum = sparse_dot(column, value, start[j], diagonal, z);
      for (int c = 0; c < 3; ++c) z[3 * j + c] = (z[3 * j + c] - sum[c]) / value[diagonal];
    }
  }
  {  // Lᵀ z = y
    const auto& L = llt_.matrixL().nestedExpression();
    const int* start = L.outerIndexPtr();
    const int* row = L.innerIndexPtr();
    const double* value = L.valuePtr();
    for (Eigen::Index j = nf - 1; j >= 0; --j) {
      const Eigen::Vector3d sum = sparse_dot(row, value, start[j] + 1, start[j + 1], z);
      for (int c = 0; c < 3; ++c) z[3 * j + c] = (z[3 * j + c] - sum[c]) / value[start[j]];
    }
  }
  for (Eigen::Index r = 0; r < nf; ++r) {
    x_.col(r) = z_.col(permutation_[r]);
    p_.col(free_[static_cast<std::size_t>(r)]) = x_.col(r);
  }
}

// In three passes so that the middle one, the square roots and divisions that dominate, is
// vectorised: gather each spring's x_j − x_i, then its pull factor, then scatter the pulls.
// The pull h² k d_s with d_s = L0 (x_j − x_i)/|x_j − x_i| (Liu et al. 2013, §4.2) is
// h² k L0/ℓ times x_j − x_i; a degenerate spring keeps d = x_j − x_i (factor h² k: it pulls
// nothing, as spring_force takes its force as zero), one of zero rest length d = 0 (factor 0).
void FastMassSpring::local_step() {
  const Eigen::Index nf = b0_.cols();
  rhs_.leftCols(nf) = b0_;
  rhs_.col(nf).setZero();
  const std::size_t m = from_.size();
  const double* p = p_.data();
  for (std::size_t t = 0; t < m; ++t) {
    const double* a = p + from_[t];
    const double* b = p + to_[t];
    dx_[t] = b[0] - a[0];
    dy_[t] = b[1] - a[1];
    dz_[t] = b[2] - a[2];
  }
  for (std::size_t t = 0; t < m; ++t) {
    const double length = std::sqrt(dx_[t] * dx_[t] + dy_[t] * dy_[t] + dz_[t] * dz_[t]);
    const double L0 = rest_[t];
    const double ratio = L0 / (length > 0.0 ? length : 1.0);
    const bool direction = (length > 1e-12 * L0) & (length != 0.0);  // as spring_frame
    const double along = L0 != 0.0 ? (direction ? ratio : 1.0) : 0.0;
    pull_[t] = weight_[t] * along;
  }
  double* r = rhs_.data();
  for (std::size_t t = 0; t < m; ++t) {
    const double c = pull_[t];
    const double px = c * dx_[t], py = c * dy_[t], pz = c * dz_[t];
    double* ri = r + row_from_[t];
    double* rj = r + row_to_[t];
    ri[0] -= px;
    ri[1] -= py;
    ri[2] -= pz;
    rj[0] += px;
    rj[1] += py;
    rj[2] += pz;
  }
}

void FastMassSpring::find_supports(const State& in, const contacts::StageSupports& supports) {
  previous_reactions_.swap(reactions_);
  reactions_.clear();
  normals_.clear();
  sliding_.clear();
  if (supports.model == nullptr || supports.colliders.empty()) return;
  std::size_t warm = 0;  // both lists are by particle, then collider
  for (const int i : free_) {
    for (std::size_t j = 0; j < supports.colliders.size(); ++j) {
      const contacts::Proximity p = contacts::proximity(supports.colliders[j], in.x.col(i), in.t);
      if (p.distance > contacts::kTouching) continue;
      SupportReaction r{i, static_cast<int>(j), Eigen::Vector3d::Zero()};
      while (warm < previous_reactions_.size() &&
             std::pair(previous_reactions_[warm].particle, previous_reactions_[warm].collider) <
                 std::pair(r.particle, r.collider))
        ++warm;
      if (warm < previous_reactions_.size() && previous_reactions_[warm].particle == i &&
          previous_reactions_[warm].collider == r.collider)
        r.reaction = previous_reactions_[warm].reaction;
      reactions_.push_back(r);
      normals_.push_back(p.normal);
      sliding_.push_back(false);
    }
  }
}

void FastMassSpring::update_reactions(const State& in, double h,
                                      const contacts::StageSupports& supports) {
  const Model& model = dyn_.model();
  for (std::size_t k = 0; k < reactions_.size(); ++k) {
    SupportReaction& r = reactions_[k];
    const contacts::PlacedCollider& c = supports.colliders[static_cast<std::size_t>(r.collider)];
    const Eigen::Vector3d& n = normals_[k];
    const Eigen::Index row = reduced_[static_cast<std::size_t>(r.particle)];
    // The displacement over the step relative to the collider, and the reaction that would
    // cancel it (Richardson's step with the particle's mass).
    const Eigen::Vector3d moved = x_.col(row) - in.x.col(r.particle) - h * c.velocity;
    Eigen::Vector3d next = r.reaction - model.mass[r.particle] * moved;
    const double normal = next.dot(n);
    if (normal <= 0.0) {  // a support only pushes: released
      r.reaction.setZero();
      sliding_[k] = false;
      continue;
    }
    Eigen::Vector3d tangential = next - normal * n;
    const double friction = tangential.norm();
    const Surface& s = c.def.surface;
    sliding_[k] = friction > s.static_friction * normal;
    if (sliding_[k])  // outside the static cone: sliding, μd
      tangential *= s.dynamic_friction * normal / friction;
    r.reaction = normal * n + tangential;
  }
}

void FastMassSpring::hold_supported(const State& in, double h,
                                    const contacts::StageSupports& supports) {
  for (std::size_t k = 0; k < reactions_.size(); ++k) {
    const SupportReaction& r = reactions_[k];
    if (r.reaction.isZero()) continue;  // released
    const contacts::PlacedCollider& c = supports.colliders[static_cast<std::size_t>(r.collider)];
    const Eigen::Index row = reduced_[static_cast<std::size_t>(r.particle)];
    const Eigen::Vector3d start = in.x.col(r.particle) + h * c.velocity;
    Eigen::Vector3d moved = x_.col(row) - start;
    moved = sliding_[k] ? Eigen::Vector3d(moved - moved.dot(normals_[k]) * normals_[k])
                        : Eigen::Vector3d::Zero();
    x_.col(row) = start + moved;
  }
}

void FastMassSpring::step(Buffers& buf, const State& in, State& out, double h, int iterations,
                          SolverStats& stats, const contacts::StageSupports& supports) {
  if (!matrix_is_current(h)) factor(h);
  const Model& model = dyn_.model();
  const int n = model.size();
  if (!buf.has_start(dyn_)) dyn_.acceleration(in.x, in.v, buf.a);

  // Where the pinned particles are at t + h (a driven pin moves at its velocity; the world then
  // sets it exactly), and F_explicit = F(x_n, v_n) less the springs and the drag, which are
  // all in the minimization (their damping in D, isotropic: engine/README.md §3.11).
  end_ = in.x + h * in.v;
  for (int i = 0; i < n; ++i) force_.col(i) = model.mass[i] * buf.a.col(i);
  force_ += model.viscous_drag * in.v;
  for (const Spring& s : model.springs) {
    const forces::SpringFrame f = forces::spring_frame(in.x.col(s.i), in.x.col(s.j), s.rest_length);
    const Eigen::Vector3d spring = forces::spring_force(f, in.v.col(s.i), in.v.col(s.j), s);
    force_.col(s.i) -= spring;
    force_.col(s.j) += spring;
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

  // x⁰ = x_n + h v_n, the drift without the explicit forces or the supports' reactions (Liu et
  // al. 2013, §4.3, start from y): from it a body at rest is an exact fixed point of any number
  // of iterations, where from y ten left drape.json 2.7e-3 m g away (engine/README.md §3.11).
  // A translation does not turn the springs, so a free fall is still exact after one. p_ holds
  // it with the pinned particles at t + h. h² k and L0 are read here, once per step: a rest
  // length may change between steps without changing the matrix.
  p_ = end_;
  for (std::size_t r = 0; r < free_.size(); ++r)
    x_.col(static_cast<Eigen::Index>(r)) = end_.col(free_[r]);
  for (std::size_t t = 0; t < model.springs.size(); ++t) {
    weight_[t] = h2 * model.springs[t].stiffness;
    rest_[t] = model.springs[t].rest_length;
  }
  find_supports(in, supports);  // the resting contacts, with their last reactions (the header)
  for (int k = 0; k < iterations; ++k) {
    // Local step: each spring's direction from the current iterate; global step: one solve,
    // with the supports' reactions.
    local_step();
    for (const SupportReaction& r : reactions_)
      rhs_.col(reduced_[static_cast<std::size_t>(r.particle)]) += r.reaction;
    previous_ = x_;
    solve();
  }
  // The reactions from the step's result, then what they decided held exactly (the header).
  if (!reactions_.empty()) {
    update_reactions(in, h, supports);
    hold_supported(in, h, supports);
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
