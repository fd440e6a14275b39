#include "view.hpp"

#include <algorithm>

namespace ressort::playground {

Eigen::AlignedBox3d view_bounds(const Simulation& sim) {
  Eigen::AlignedBox3d box = sim.initial_bounds();
  if (box.isEmpty()) return box;
  const double margin = std::max(0.2 * box.diagonal().maxCoeff(), 0.1);
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

}  // namespace ressort::playground
