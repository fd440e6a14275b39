#pragma once
/// \file
/// What the cloth and jelly builders share: collecting springs by kind, and turning springs,
/// lumped weights and options into the engine Model (masses, stiffness, pins).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ressort/meshes/network.hpp"
#include "ressort/meshes/network_options.hpp"

namespace ressort::meshes::detail {

/// Candidate springs of every kind, one per particle pair at most (the first kind offered).
/// Pairs offered again are removed by unique(), not as they come: a hash set of the pairs took
/// a node per spring (14 MB of small blocks for the 256² cloth's 260,610 springs, the peak of
/// loading it), where sorting an index takes 5 bytes a candidate, for the time of the sort.
struct SpringList {
  std::vector<std::pair<int, int>> ends;  ///< particle pairs, smaller index first
  std::vector<SpringKind> kinds;          ///< kind of each pair

  /// Offers the spring {i, j} of `kind` (nothing if i == j). Until unique(), a pair may be
  /// listed more than once.
  void add(int i, int j, SpringKind kind);
  /// Removes every pair listed before in the list (the spring keeps the kind first offered),
  /// keeping the order of the others: the list an add() refusing known pairs would have made.
  void unique();
  /// True if {i, j} had a spring at the last unique() (offers since are not seen).
  bool has(int i, int j) const;

 private:
  std::size_t unique_count_ = 0;  ///< ends.size() at the last unique()
  /// Edge keys of the first unique_count_ pairs, ascending: sorted by the first has() only
  /// (the cloth never asks), emptied by unique().
  mutable std::vector<std::uint64_t> sorted_;
};

/// Throws MeshError (naming `name`) for options no network can be built with.
void validate_options(const NetworkOptions& options, std::string_view name);

/// Completes `network` (whose `rest` is set): makes `springs` unique() and keeps the springs whose
/// kind `options` enables, with rest length from `rest`, stiffness from the kind's stiffness or
/// modulus (V = `modulus_volume`, m³) and damping; masses proportional to `lumped` (any positive
/// scale) summing to options.mass.total, or to its density times `measure` (m² cloth, m³ jelly), or
/// to 1 kg; and the pins. `groups` maps group names to particles, for pins by group.
void finish_network(Network& network, SpringList& springs, const Eigen::VectorXd& lumped,
                    double measure, double modulus_volume, const NetworkOptions& options,
                    const std::map<std::string, std::vector<int>>& groups, std::string_view name);

}  // namespace ressort::meshes::detail
