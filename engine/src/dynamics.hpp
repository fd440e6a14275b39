#pragma once
// The right-hand side of the first-order system [x, v]' = [v, a(x, v)], a = M⁻¹ F(x, v)
// (course: "F = m a se ramène à un système du premier ordre"). Built once per body from the
// model; each force term is visited only if the model (or the body's inputs) has it.

#include <Eigen/Core>
#include <cstdint>

#include "forces/spring_pass.hpp"
#include "loads.hpp"
#include "parallel.hpp"
#include "ressort/model.hpp"

namespace ressort {

class Dynamics {
 public:
  /// Forces of `model`, plus the inputs in `loads` when given (both must outlive this object);
  /// the spring pass on up to `threads` threads (bit-identical results for every count).
  explicit Dynamics(const Model& model, const Loads* loads = nullptr, int threads = 1);

  /// Re-reads the masses, pins, springs, gravity, constant loads and input forces after a
  /// change; a new generation().
  void refresh();

  /// F(x, v), N, into F (3×N, overwritten); the springs' elastic energy at x, J, into *elastic
  /// when not null (from the same pass). Counted in evaluations().
  void forces(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F,
              double* elastic = nullptr) const;
  /// a = M⁻¹ F(x, v), m/s², into a (3×N, overwritten); zero on pinned particles. *elastic as
  /// forces().
  void acceleration(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& a,
                    double* elastic = nullptr) const;
  /// M⁻¹ [(∂F/∂x) dx + (∂F/∂v) dv], m/s², into out (3×N, overwritten): the directional
  /// derivative of a (Taylor-2 uses it for ȧ); exact for every term but the wind, whose
  /// derivative is a forward difference (relative error ~1e-7, far below Taylor-2's O(h)).
  void acceleration_derivative(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                               const Eigen::Matrix3Xd& dx, const Eigen::Matrix3Xd& dv,
                               Eigen::Matrix3Xd& out) const;

  /// Applies M⁻¹ column by column: a_i = F_i / m_i, and 0 for pinned particles.
  void scale_by_inverse_mass(Eigen::Matrix3Xd& m) const {
    parallel::for_columns(m.cols(), threads(), [&](Eigen::Index b, Eigen::Index k) {
      m.middleCols(b, k).array().rowwise() *= inverse_mass_.segment(b, k).transpose().array();
    });
  }

  const Model& model() const { return model_; }
  /// Calls of forces() so far (acceleration() included): the "force evaluations" that the
  /// work-precision study reports per run (World::force_evaluations()).
  std::int64_t evaluations() const { return evaluations_; }
  /// 1/m_i, 1/kg; 0 for pinned particles.
  const Eigen::VectorXd& inverse_mass() const { return inverse_mass_; }
  /// Counts refresh() calls: an acceleration computed in an earlier generation is stale.
  std::uint64_t generation() const { return generation_; }
  /// Threads the spring pass uses (1 for bodies of few springs).
  int threads() const { return springs_.threads(); }

 private:
  void add_wind(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F) const;
  void add_grab(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::Matrix3Xd& F) const;

  const Model& model_;
  const Loads* loads_;
  Eigen::VectorXd inverse_mass_;
  Eigen::Matrix3Xd state_independent_force_;  // m_i g plus the constant loads and inputs, N
  mutable Eigen::Matrix3Xd xs_, vs_, fs_;     // the wind's forward difference, sized by refresh
  mutable std::int64_t evaluations_ = 0;      // forces() calls; a counter, not state
  int threads_;
  forces::SpringPass springs_;
  std::uint64_t generation_ = 0;
};

}  // namespace ressort
