#include "ressort/meshes/topology.hpp"

#include <numeric>
#include <unordered_map>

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
  // triangle goes from the smaller to the larger index): two agreeing triangles give ±2.
  struct Use {
    int count = 0;
    int direction = 0;
  };
  std::unordered_map<std::uint64_t, Use> edges;
  edges.reserve(triangles.size() * 2);
  std::vector<char> used(static_cast<std::size_t>(vertex_count), 0);
  DisjointSets sets(vertex_count);
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)];
      const int b = t[static_cast<std::size_t>((k + 1) % 3)];
      Use& use = edges[detail::edge_key(a, b)];
      ++use.count;
      use.direction += a < b ? 1 : -1;
      used[static_cast<std::size_t>(a)] = 1;
      sets.unite(a, b);
    }
  }
  Topology topology;
  topology.edges = static_cast<int>(edges.size());
  for (const auto& [key, use] : edges) {
    if (use.count == 1) ++topology.boundary_edges;
    if (use.count >= 3) ++topology.non_manifold_edges;
    if (use.count == 2 && use.direction != 0) ++topology.misoriented_edges;
  }
  for (int i = 0; i < vertex_count; ++i) {
    if (!used[static_cast<std::size_t>(i)]) continue;
    ++topology.vertices;
    if (sets.find(i) == i) ++topology.components;
  }
  return topology;
}

}  // namespace ressort::meshes
