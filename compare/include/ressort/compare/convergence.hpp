#pragma once
/// \file
/// Measured convergence orders of a sweep (compare/README.md §11): the mean of
/// log2(err(h) / err(h/2)) over consecutive halvings, next to each scheme's theoretical order.

#include <optional>
#include <string>
#include <vector>

#include "ressort/compare/sweep.hpp"

namespace ressort::compare {

/// The measured order of one scheme.
struct ConvergenceOrder {
  std::string integrator;  ///< the integrator column of work_precision.csv
  int theory = 0;          ///< the scheme's order (Bullet's schemes: 1)
  /// Mean of log2(err(h) / err(h/2)) over the finest `halvings` consecutive pairs of measured
  /// points (is_measured()), for the final-time and the max-over-frames error; none with fewer
  /// than kOrderHalvings pairs.
  std::optional<double> order_final, order_max;
  int halvings = 0;     ///< pairs averaged (at most kOrderHalvings)
  double dt_min = 0.0;  ///< the finest step of those pairs, s
  double dt_max = 0.0;  ///< the coarsest, s
  /// why there is no order, that the local orders of the pairs averaged disagree by more
  /// than 0.5 (not yet asymptotic), or that the error does not fall with h (an order below
  /// 0.5: the scheme converges to another solution); "" otherwise
  std::string note;
};

/// Halvings averaged per order: the finest four, the asymptotic end of the sweep
/// (engine/README.md §10: "over ≥ 4 halvings"); coarser steps are often outside the asymptotic
/// regime.
inline constexpr int kOrderHalvings = 4;

/// The theoretical order of the scheme named in the integrator column: integrator_order() for
/// ressort's, 1 for implicit-euler-predicted and for Bullet's (backward or symplectic Euler, and
/// the classic world's position-based step); none for an unknown name.
std::optional<int> theoretical_order(const std::string& integrator);

/// Orders of every scheme in `points` (in order of first appearance). Points of one scheme
/// are paired by consecutive halvings of dt (dt / 2 within 1e-9); a pair with an unmeasured
/// point breaks the run of pairs.
std::vector<ConvergenceOrder> convergence_orders(const std::vector<SweepPoint>& points);

}  // namespace ressort::compare
