#include "ressort/meshes/cloth.hpp"

#include <algorithm>
#include <span>
#include <unordered_map>

#include "meshes/edge_key.hpp"
#include "meshes/network_builder.hpp"

namespace ressort::meshes {

namespace {

/// cos 150°: bending springs join u and w only if the path u–v–w turns by at most 30°.
constexpr double max_bending_cos = -0.86602540378443865;

/// Structural edges: the sides of quads and the edges of the other triangles (a quad's
/// splitting diagonal is not an edge of the cloth).
void add_structural(const Surface& s, const std::vector<char>& quad_half,
                    detail::SpringList& springs) {
  for (const auto& q : s.quads) {
    for (int k = 0; k < 4; ++k) {
      springs.add(q[static_cast<std::size_t>(k)], q[static_cast<std::size_t>((k + 1) % 4)],
                  SpringKind::structural);
    }
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (quad_half[t]) continue;
    const auto& tri = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      springs.add(tri[static_cast<std::size_t>(k)], tri[static_cast<std::size_t>((k + 1) % 3)],
                  SpringKind::structural);
    }
  }
}

/// Shear: both diagonals of each quad, and across every edge shared by exactly two triangles
/// (not quad halves) the spring between their two opposite vertices.
void add_shear(const Surface& s, const std::vector<char>& quad_half, detail::SpringList& springs) {
  for (const auto& q : s.quads) {
    springs.add(q[0], q[2], SpringKind::shear);
    springs.add(q[1], q[3], SpringKind::shear);
  }
  // Edge → (number of triangles, opposite vertices of the first two).
  struct Flap {
    int count = 0;
    int opposite[2] = {-1, -1};
  };
  std::unordered_map<std::uint64_t, Flap> flaps;
  std::vector<std::uint64_t> order;  // first-seen order keeps the spring order deterministic
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (quad_half[t]) continue;
    const auto& tri = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t key = detail::edge_key(tri[static_cast<std::size_t>(k)],
                                                 tri[static_cast<std::size_t>((k + 1) % 3)]);
      Flap& flap = flaps[key];
      if (flap.count == 0) order.push_back(key);
      if (flap.count < 2) flap.opposite[flap.count] = tri[static_cast<std::size_t>((k + 2) % 3)];
      ++flap.count;
    }
  }
  for (const std::uint64_t key : order) {
    const Flap& flap = flaps[key];
    if (flap.count == 2) springs.add(flap.opposite[0], flap.opposite[1], SpringKind::shear);
  }
}

/// Bending: around each vertex v, neighbours u and w (through the structural edges, the first
/// `structural` springs of the list) that are each other's most opposite neighbour, with the
/// angle u–v–w at least 150°. On a regular grid these are exactly the springs that skip one
/// vertex along grid lines (Provot 1995, "flexion").
void add_bending(const Surface& s, std::size_t structural, detail::SpringList& springs) {
  const auto n = static_cast<std::size_t>(s.positions.cols());
  // The rings, one flat array: ring of v = neighbours[start[v], start[v + 1]) (a vector per
  // vertex was two small blocks a particle).
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t e = 0; e < structural; ++e) {
    ++start[static_cast<std::size_t>(springs.ends[e].first) + 1];
    ++start[static_cast<std::size_t>(springs.ends[e].second) + 1];
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> neighbours(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < structural; ++e) {
      const auto [a, b] = springs.ends[e];
      neighbours[fill[static_cast<std::size_t>(a)]++] = b;
      neighbours[fill[static_cast<std::size_t>(b)]++] = a;
    }
  }
  std::vector<Eigen::Vector3d> dir;
  std::vector<std::size_t> opposite;
  std::vector<double> cosine;
  for (std::size_t v = 0; v < n; ++v) {
    const auto first = neighbours.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto last = neighbours.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    std::sort(first, last);
    const std::span<const int> ring(neighbours.data() + start[v], start[v + 1] - start[v]);
    const Eigen::Vector3d pv = s.positions.col(static_cast<Eigen::Index>(v));
    dir.clear();
    for (const int u : ring) dir.push_back((s.positions.col(u) - pv).normalized());
    // opposite[a]: the ring index of the neighbour most opposite to ring[a] (lowest cosine;
    // ties go to the lower index, so the choice is deterministic).
    opposite.assign(ring.size(), 0);
    cosine.assign(ring.size(), 0.0);
    for (std::size_t a = 0; a < ring.size(); ++a) {
      double best = 2.0;
      for (std::size_t b = 0; b < ring.size(); ++b) {
        if (b == a) continue;
        const double c = dir[a].dot(dir[b]);
        if (c < best) {
          best = c;
          opposite[a] = b;
        }
      }
      cosine[a] = best;
    }
    for (std::size_t a = 0; a < ring.size(); ++a) {
      const std::size_t b = opposite[a];
      if (ring.size() < 2 || a > b || opposite[b] != a || cosine[a] > max_bending_cos) continue;
      springs.add(ring[a], ring[b], SpringKind::bending);
    }
  }
}

}  // namespace

Network build_cloth(Surface surface, const NetworkOptions& options, std::string_view name) {
  detail::validate_options(options, name);
  Network network;
  network.report = surface.report;
  network.topology =
      analyze_topology(surface.triangles, static_cast<int>(surface.positions.cols()));
  network.area = surface_area(surface.positions, surface.triangles);

  std::vector<char> quad_half(surface.triangles.size(), 0);
  for (const auto& halves : surface.quad_triangles) {
    quad_half[static_cast<std::size_t>(halves[0])] = 1;
    quad_half[static_cast<std::size_t>(halves[1])] = 1;
  }
  // Structural and shear candidates: at most 6 a quad and 3 + 3/2 a lone triangle.
  const std::size_t lone = surface.triangles.size() - 2 * surface.quads.size();
  detail::SpringList springs;
  springs.ends.reserve(6 * surface.quads.size() + 5 * lone);
  springs.kinds.reserve(springs.ends.capacity());
  add_structural(surface, quad_half, springs);
  springs.unique();  // the bending rings are the structural edges, each once
  const std::size_t structural = springs.ends.size();
  add_shear(surface, quad_half, springs);
  // Bending springs come last, so a cloth without them has the same springs with or without.
  if (options.bending) add_bending(surface, structural, springs);

  // Lumped by area: a quarter of each quad's area to each of its corners, a third of each other
  // triangle's to each of its corners.
  const auto n = static_cast<Eigen::Index>(surface.positions.cols());
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(n);
  const auto area = [&](const std::array<int, 3>& t) {
    const Eigen::Vector3d a = surface.positions.col(t[0]);
    return 0.5 * (surface.positions.col(t[1]) - a).cross(surface.positions.col(t[2]) - a).norm();
  };
  for (std::size_t q = 0; q < surface.quads.size(); ++q) {
    const auto& halves = surface.quad_triangles[q];
    const double quarter = (area(surface.triangles[static_cast<std::size_t>(halves[0])]) +
                            area(surface.triangles[static_cast<std::size_t>(halves[1])])) /
                           4.0;
    for (const int v : surface.quads[q]) lumped[v] += quarter;
  }
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    if (quad_half[t]) continue;
    const double third = area(surface.triangles[t]) / 3.0;
    for (const int v : surface.triangles[t]) lumped[v] += third;
  }

  // The surface vertices are the particles: the network takes the surface's arrays over.
  network.rest = std::move(surface.positions);
  network.triangles = std::move(surface.triangles);
  surface.quads = {};
  surface.quad_triangles = {};
  quad_half = {};
  network.embedding.resize(n, n);
  network.embedding.setIdentity();

  std::map<std::string, std::vector<int>> groups;
  for (Group& g : surface.groups) groups[g.name] = std::move(g.vertices);
  detail::finish_network(network, springs, lumped, network.area, network.area * options.thickness,
                         options, groups, name);
  return network;
}

}  // namespace ressort::meshes
