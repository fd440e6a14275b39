#pragma once
/// \file
/// Welding vertices by position.

#include <Eigen/Core>
#include <vector>

namespace ressort::meshes::detail {

/// The result of welding: which particle each input vertex became.
struct Weld {
  std::vector<int> particle_of;  ///< particle index of each input vertex
  std::vector<int> first_input;  ///< for each particle, the input vertex that founded it
};

/// Greedy welding in input order: a vertex joins the first earlier particle whose founding
/// vertex lies within `tolerance` (m, ≥ 0; 0: exactly the same position, −0 equal to +0);
/// otherwise it founds a new particle at its own position. A tolerance under 1e-15 of the largest
/// coordinate is below double resolution and taken as 0. Comparing with founders only (not
/// with every member) keeps a chain of close vertices from collapsing into one. A spatial hash
/// with cells of the tolerance makes it O(n).
Weld weld_positions(const Eigen::Matrix3Xd& positions, double tolerance);

}  // namespace ressort::meshes::detail
