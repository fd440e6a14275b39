#pragma once
/// \file
/// Undirected edges as hashable keys, shared by the topology and network builders.

#include <cstdint>
#include <utility>

namespace ressort::meshes::detail {

/// The key of the undirected edge {a, b}: the smaller index in the high 32 bits.
inline std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

/// The two indices of an edge key, smaller first.
inline std::pair<int, int> edge_ends(std::uint64_t key) {
  return {static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)};
}

}  // namespace ressort::meshes::detail
