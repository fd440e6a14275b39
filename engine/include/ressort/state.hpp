#pragma once
/// \file
/// The per-instance state of a network: what a step reads and writes.

#include <Eigen/Core>
#include <cstdint>

namespace ressort {

/// Positions and velocities of every particle at time t. Columns are particles.
struct State {
  Eigen::Matrix3Xd x;     ///< positions, m, 3×N
  Eigen::Matrix3Xd v;     ///< velocities, m/s, 3×N
  double t = 0.0;         ///< time, s
  std::int64_t step = 0;  ///< number of steps taken since t = 0
};

}  // namespace ressort
