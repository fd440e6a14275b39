#pragma once
/// \file
/// What the cloth and jelly builders share: collecting springs by kind, and turning springs,
/// lumped weights and options into the engine Model (masses, stiffness, pins).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ressort/meshes/network.hpp"
#include "ressort/meshes/network_options.hpp"

namespace ressort::meshes::detail {

/// Candidate springs of every kind, one per particle pair at most (the first kind offered).
struct SpringList {
  std::vector<std::pair<int, int>> ends;  ///< particle pairs
  std::vector<SpringKind> kinds;          ///< kind of each pair
  std::unordered_set<std::uint64_t> pairs;

  /// Adds the spring {i, j} of `kind` unless i == j or the pair already has a spring.
  bool add(int i, int j, SpringKind kind);
  /// True if {i, j} already has a spring.
  bool has(int i, int j) const;
};

/// Throws MeshError (naming `name`) for options no network can be built with.
void validate_options(const NetworkOptions& options, std::string_view name);

/// Completes `network` (whose `rest` is set): keeps the springs whose kind `options` enables,
/// with rest length from `rest`, stiffness from the kind's stiffness or modulus (V =
/// `modulus_volume`, m³) and damping; masses proportional to `lumped` (any positive scale)
/// summing to options.mass.total, or to its density times `measure` (m² cloth, m³ jelly), or
/// to 1 kg; and the pins. `groups` maps group names to particles, for pins by group.
void finish_network(Network& network, const SpringList& springs, const Eigen::VectorXd& lumped,
                    double measure, double modulus_volume, const NetworkOptions& options,
                    const std::map<std::string, std::vector<int>>& groups, std::string_view name);

}  // namespace ressort::meshes::detail
