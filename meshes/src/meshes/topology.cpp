#include "ressort/meshes/topology.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "meshes/edge_key.hpp"

namespace ressort::meshes {

namespace {

/// Union–find with path halving, for connected components.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      auto& p = parent[static_cast<std::size_t>(i)];
      p = parent[static_cast<std::size_t>(p)];
      i = p;
    }
    return i;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

}  // namespace

Topology analyze_topology(const std::vector<std::array<int, 3>>& triangles, int vertex_count) {
  // Per undirected edge: how many triangles use it, and the sum of directions (+1 when a
  // triangle goes from the smaller to the larger index): two agreeing triangles give ±2. The
  // triangles' sides sorted by edge, with the direction in the lowest bit, take 8 bytes a side
  // (a hash map of the edges took a 32-byte node each, 12.5 MB for the 256² cloth).
  std::vector<std::uint64_t> sides;
  sides.reserve(3 * triangles.size());
  std::vector<char> used(static_cast<std::size_t>(vertex_count), 0);
  DisjointSets sets(vertex_count);
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)];
      const int b = t[static_cast<std::size_t>((k + 1) % 3)];
      // Indices are below 2³¹, so the key has its top bit free for the shift.
      sides.push_back(detail::edge_key(a, b) << 1 | (a < b ? 1u : 0u));
      used[static_cast<std::size_t>(a)] = 1;
      sets.unite(a, b);
    }
  }
  std::sort(sides.begin(), sides.end());
  Topology topology;
  for (std::size_t r = 0; r < sides.size();) {
    std::size_t end = r;
    int direction = 0;
    for (; end < sides.size() && sides[end] >> 1 == sides[r] >> 1; ++end)
      direction += (sides[end] & 1u) != 0 ? 1 : -1;
    const std::size_t count = end - r;
    ++topology.edges;
    if (count == 1) ++topology.boundary_edges;
    if (count >= 3) ++topology.non_manifold_edges;
    if (count == 2 && direction != 0) ++topology.misoriented_edges;
    r = end;
  }
  for (int i = 0; i < vertex_count; ++i) {
    if (!used[static_cast<std::size_t>(i)]) continue;
    ++topology.vertices;
    if (sets.find(i) == i) ++topology.components;
  }
  return topology;
}

}  // namespace ressort::meshes
