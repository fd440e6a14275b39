#include "ressort/meshes/jelly.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>

#include "meshes/edge_key.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/network_builder.hpp"
#include "ressort/meshes/memory_limit.hpp"

namespace ressort::meshes {

namespace {

using detail::fail;

/// Samples per cell along each axis for the inside fraction of a lattice cell.
constexpr int samples = 4;

/// Side of the line A→B, canonically computed, on which the point q lies in the (y, z) plane:
/// +1 left, −1 right. A point exactly on the line is moved by (ε, ε²) (simulation of
/// simplicity), so it is never on it; computing with the lower vertex index first makes two
/// triangles sharing the edge see the same answer, so a ray through an edge or a vertex of a
/// closed surface still crosses it an odd or even number of times as it should.
int side(const Eigen::Matrix3Xd& x, int a, int b, double qy, double qz) {
  const bool swapped = a > b;
  if (swapped) std::swap(a, b);
  const double dy = x(1, b) - x(1, a), dz = x(2, b) - x(2, a);
  const double e = dy * (qz - x(2, a)) - dz * (qy - x(1, a));
  int s = e > 0 ? 1 : e < 0 ? -1 : dz != 0 ? (dz > 0 ? -1 : 1) : (dy > 0 ? 1 : dy < 0 ? -1 : 0);
  return swapped ? -s : s;
}

/// The regular lattice over a bounding box: cubic cells of side h from `origin`.
struct Lattice {
  Eigen::Vector3d origin;
  double h = 0.0;
  std::array<int, 3> cells{};  // along x, y, z
  int cell(int i, int j, int k) const { return i + cells[0] * (j + cells[1] * k); }
  int node(int i, int j, int k) const { return i + (cells[0] + 1) * (j + (cells[1] + 1) * k); }
  int node_count() const { return (cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1); }
  int cell_count() const { return cells[0] * cells[1] * cells[2]; }
};

/// Inside samples per cell: scanlines along x through the centres of samples³ sub-cells; a
/// sample is inside when an odd number of triangles cross its line before it (a closed surface).
std::vector<int> inside_samples(const Surface& s, const Lattice& lattice) {
  const double hs = lattice.h / samples;
  const int ny = lattice.cells[1] * samples, nz = lattice.cells[2] * samples;
  const int nx = lattice.cells[0] * samples;
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(ny) *
                                             static_cast<std::size_t>(nz));
  const Eigen::Matrix3Xd& x = s.positions;
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d lo = x(Eigen::all, t).rowwise().minCoeff();
    const Eigen::Vector3d hi = x(Eigen::all, t).rowwise().maxCoeff();
    const int j0 =
        std::max(0, static_cast<int>(std::ceil((lo.y() - lattice.origin.y()) / hs - 0.5)));
    const int j1 =
        std::min(ny - 1, static_cast<int>(std::floor((hi.y() - lattice.origin.y()) / hs - 0.5)));
    const int k0 =
        std::max(0, static_cast<int>(std::ceil((lo.z() - lattice.origin.z()) / hs - 0.5)));
    const int k1 =
        std::min(nz - 1, static_cast<int>(std::floor((hi.z() - lattice.origin.z()) / hs - 0.5)));
    for (int k = k0; k <= k1; ++k) {
      const double qz = lattice.origin.z() + (k + 0.5) * hs;
      for (int j = j0; j <= j1; ++j) {
        const double qy = lattice.origin.y() + (j + 0.5) * hs;
        const int s0 = side(x, t[1], t[2], qy, qz);
        const int s1 = side(x, t[2], t[0], qy, qz);
        const int s2 = side(x, t[0], t[1], qy, qz);
        if (s0 == 0 || s0 != s1 || s1 != s2) continue;
        // Where the line meets the triangle's plane: barycentric weights from the projected
        // sub-triangle areas.
        const auto area = [&](int a, int b) {
          return (x(1, b) - x(1, a)) * (qz - x(2, a)) - (x(2, b) - x(2, a)) * (qy - x(1, a));
        };
        const double w0 = area(t[1], t[2]), w1 = area(t[2], t[0]), w2 = area(t[0], t[1]);
        const double sum = w0 + w1 + w2;
        if (sum == 0.0) continue;  // the triangle is edge-on to the line
        crossings[static_cast<std::size_t>(j + ny * k)].push_back(
            (w0 * x(0, t[0]) + w1 * x(0, t[1]) + w2 * x(0, t[2])) / sum);
      }
    }
  }
  std::vector<int> count(static_cast<std::size_t>(lattice.cell_count()), 0);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      std::vector<double>& line = crossings[static_cast<std::size_t>(j + ny * k)];
      if (line.empty()) continue;
      std::sort(line.begin(), line.end());
      std::size_t passed = 0;
      for (int i = 0; i < nx; ++i) {
        const double qx = lattice.origin.x() + (i + 0.5) * hs;
        while (passed < line.size() && line[passed] < qx) ++passed;
        if (passed % 2 == 1)
          ++count[static_cast<std::size_t>(lattice.cell(i / samples, j / samples, k / samples))];
      }
    }
  }
  return count;
}

/// The cell holding point p (clamped into the lattice) and p's coordinates in it, in [0, 1]³.
std::array<int, 3> cell_of(const Lattice& lattice, const Eigen::Vector3d& p,
                           Eigen::Vector3d& local) {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double u = (p[a] - lattice.origin[a]) / lattice.h;
    c[static_cast<std::size_t>(a)] = std::clamp(static_cast<int>(std::floor(u)), 0,
                                                lattice.cells[static_cast<std::size_t>(a)] - 1);
    local[a] = std::clamp(u - c[static_cast<std::size_t>(a)], 0.0, 1.0);
  }
  return c;
}

/// The 8 corner nodes of cell (i, j, k), corner index = dx + 2 dy + 4 dz.
std::array<int, 8> corners(const Lattice& lattice, int i, int j, int k) {
  std::array<int, 8> c{};
  for (int a = 0; a < 8; ++a)
    c[static_cast<std::size_t>(a)] =
        lattice.node(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
  return c;
}

}  // namespace

Network build_lattice_jelly(const Surface& surface, const NetworkOptions& options,
                            std::string_view name) {
  detail::validate_options(options, name);
  const Topology topology =
      analyze_topology(surface.triangles, static_cast<int>(surface.positions.cols()));
  if (!topology.closed()) {
    fail(name, 0,
         "is not closed: " + std::to_string(topology.boundary_edges) + " boundary edges and " +
             std::to_string(topology.non_manifold_edges) + " non-manifold edges",
         "a jelly needs a closed surface; close the holes in a modeller, or load it as a cloth");
  }
  if (topology.misoriented_edges > 0) {
    fail(name, 0,
         "faces are not consistently oriented: " + std::to_string(topology.misoriented_edges) +
             " edges are traversed the same way by both of their triangles",
         "recalculate the normals outside in a modeller");
  }
  const Eigen::Vector3d lo = surface.positions.rowwise().minCoeff();
  const Eigen::Vector3d hi = surface.positions.rowwise().maxCoeff();
  const double volume = std::abs(enclosed_volume(surface.positions, surface.triangles));
  const Eigen::Vector3d extent = hi - lo;
  if (!(volume > 1e-9 * extent.prod()) || extent.minCoeff() <= 0.0) {
    fail(name, 0, "encloses no volume (" + detail::number(volume) + " m³)",
         "a jelly needs a closed surface around a volume");
  }

  // Lattice: `resolution` cubic cells along the longest side, centred on the bounding box.
  Lattice lattice;
  lattice.h = extent.maxCoeff() / options.lattice_resolution;
  for (int a = 0; a < 3; ++a) {
    const int n = std::max(1, static_cast<int>(std::ceil(extent[a] / lattice.h - 1e-9)));
    lattice.cells[static_cast<std::size_t>(a)] = n;
    lattice.origin[a] = lo[a] - 0.5 * (n * lattice.h - extent[a]);
  }
  // About 2 KiB per lattice node at most: its springs (up to 13 per node at 28 bytes with their
  // kind) and position, mass and state, held by the network, the body, the scene's model and the
  // world (4 copies), and the builder's scratch.
  constexpr double bytes_per_node = 2048.0;
  const std::string memory = memory_problem(
      bytes_per_node * static_cast<double>(lattice.node_count()),
      "a lattice of " + std::to_string(lattice.cells[0]) + " x " +
          std::to_string(lattice.cells[1]) + " x " + std::to_string(lattice.cells[2]) + " cells");
  if (!memory.empty()) fail(name, 0, memory, memory_fix);
  std::vector<int> inside = inside_samples(surface, lattice);
  std::vector<char> active(inside.size(), 0);
  for (std::size_t c = 0; c < inside.size(); ++c) active[c] = inside[c] > 0;
  Eigen::Vector3d local;
  for (Eigen::Index v = 0; v < surface.positions.cols(); ++v) {
    const auto c = cell_of(lattice, surface.positions.col(v), local);
    active[static_cast<std::size_t>(lattice.cell(c[0], c[1], c[2]))] = 1;
  }

  // Particles at the corners of active cells, numbered in lattice order (x fastest).
  std::vector<int> particle(static_cast<std::size_t>(lattice.node_count()), -1);
  Network network;
  std::vector<Eigen::Vector3d> positions;
  const auto for_each_active = [&](auto&& f) {
    for (int k = 0; k < lattice.cells[2]; ++k)
      for (int j = 0; j < lattice.cells[1]; ++j)
        for (int i = 0; i < lattice.cells[0]; ++i)
          if (active[static_cast<std::size_t>(lattice.cell(i, j, k))]) f(i, j, k);
  };
  for_each_active([&](int i, int j, int k) {
    for (const int node : corners(lattice, i, j, k)) particle[static_cast<std::size_t>(node)] = 0;
  });
  for (int k = 0; k <= lattice.cells[2]; ++k) {
    for (int j = 0; j <= lattice.cells[1]; ++j) {
      for (int i = 0; i <= lattice.cells[0]; ++i) {
        int& p = particle[static_cast<std::size_t>(lattice.node(i, j, k))];
        if (p < 0) continue;
        p = static_cast<int>(positions.size());
        positions.push_back(lattice.origin + lattice.h * Eigen::Vector3d(i, j, k));
      }
    }
  }
  network.rest.resize(3, static_cast<Eigen::Index>(positions.size()));
  for (std::size_t p = 0; p < positions.size(); ++p)
    network.rest.col(static_cast<Eigen::Index>(p)) = positions[p];

  // Springs: cell edges (corners differing in one bit), then face diagonals (two bits) and body
  // diagonals (three bits); then bending along each axis across two structural edges.
  detail::SpringList springs;
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(positions.size()));
  for (const int bits : {1, 2, 3}) {
    for_each_active([&](int i, int j, int k) {
      const auto c = corners(lattice, i, j, k);
      for (int a = 0; a < 8; ++a) {
        for (int b = a + 1; b < 8; ++b) {
          if (std::popcount(static_cast<unsigned>(a ^ b)) != bits) continue;
          springs.add(particle[static_cast<std::size_t>(c[static_cast<std::size_t>(a)])],
                      particle[static_cast<std::size_t>(c[static_cast<std::size_t>(b)])],
                      bits == 1 ? SpringKind::structural : SpringKind::shear);
        }
      }
    });
  }
  springs.unique();  // the structural edges that has() looks up below
  for (int k = 0; k <= lattice.cells[2]; ++k) {
    for (int j = 0; j <= lattice.cells[1]; ++j) {
      for (int i = 0; i <= lattice.cells[0]; ++i) {
        const int p = particle[static_cast<std::size_t>(lattice.node(i, j, k))];
        if (p < 0) continue;
        const std::array<std::array<int, 3>, 3> steps = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        for (const auto& d : steps) {
          const int i2 = i + 2 * d[0], j2 = j + 2 * d[1], k2 = k + 2 * d[2];
          if (i2 > lattice.cells[0] || j2 > lattice.cells[1] || k2 > lattice.cells[2]) continue;
          const int q =
              particle[static_cast<std::size_t>(lattice.node(i + d[0], j + d[1], k + d[2]))];
          const int r = particle[static_cast<std::size_t>(lattice.node(i2, j2, k2))];
          if (q < 0 || r < 0 || !springs.has(p, q) || !springs.has(q, r)) continue;
          springs.add(p, r, SpringKind::bending);
        }
      }
    }
  }

  // Masses: each cell's sampled share of the body (at least one sample, so a cell kept for a
  // surface vertex alone still gives its corners mass), an eighth to each corner.
  for_each_active([&](int i, int j, int k) {
    const double share = std::max(inside[static_cast<std::size_t>(lattice.cell(i, j, k))], 1) / 8.0;
    for (const int node : corners(lattice, i, j, k))
      lumped[particle[static_cast<std::size_t>(node)]] += share;
  });
  network.lattice_cells = static_cast<int>(std::count(active.begin(), active.end(), 1));

  // Surface vertices carried by their cell's corners with trilinear weights.
  const auto s = static_cast<Eigen::Index>(surface.positions.cols());
  std::vector<Eigen::Triplet<double>> weights;
  for (Eigen::Index v = 0; v < s; ++v) {
    const auto c = cell_of(lattice, surface.positions.col(v), local);
    const auto nodes = corners(lattice, c[0], c[1], c[2]);
    for (int a = 0; a < 8; ++a) {
      const double w = ((a & 1) ? local.x() : 1 - local.x()) *
                       (((a >> 1) & 1) ? local.y() : 1 - local.y()) *
                       (((a >> 2) & 1) ? local.z() : 1 - local.z());
      if (w != 0.0)
        weights.emplace_back(
            v, particle[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])], w);
    }
  }
  network.embedding.resize(s, network.rest.cols());
  network.embedding.setFromTriplets(weights.begin(), weights.end());
  network.triangles = surface.triangles;
  network.topology = topology;
  network.report = surface.report;
  network.area = surface_area(surface.positions, surface.triangles);
  network.volume = volume;

  // A group pins the lattice particles that carry its surface vertices.
  std::map<std::string, std::vector<int>> groups;
  for (const Group& g : surface.groups) {
    std::vector<int>& members = groups[g.name];
    for (const int v : g.vertices) {
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(network.embedding, v); it;
           ++it) {
        members.push_back(static_cast<int>(it.col()));
      }
    }
  }
  detail::finish_network(network, springs, lumped, volume, volume, options, groups, name);
  return network;
}

Network build_tet_jelly(const TetMesh& mesh, const NetworkOptions& options, std::string_view name) {
  detail::validate_options(options, name);
  const Eigen::Affine3d placement = placement_transform(options.import.placement);
  const Eigen::Matrix3Xd nodes = placement * mesh.nodes;
  const double diagonal = (nodes.rowwise().maxCoeff() - nodes.rowwise().minCoeff()).norm();
  // The same sanity limits as surface imports (a units mistake, not a body).
  const double reach = nodes.cwiseAbs().maxCoeff();
  if (reach > 1e6) {
    fail(name, 0, "absurd size: coordinates reach " + detail::number(reach) + " m, beyond 1e6 m",
         "check the units and scale options");
  }
  if (diagonal < 1e-6) {
    fail(name, 0,
         "absurd size: the bounding-box diagonal is " + detail::number(diagonal) +
             " m, under 1 micrometre",
         "check the units and scale options");
  }

  // Particles: the nodes some tet uses, in file order.
  std::vector<int> particle(static_cast<std::size_t>(nodes.cols()), -1);
  for (const auto& t : mesh.tets)
    for (const int v : t) particle[static_cast<std::size_t>(v)] = 0;
  Network network;
  int n = 0;
  for (int& p : particle) p = p < 0 ? -1 : n++;
  network.rest.resize(3, n);
  for (Eigen::Index v = 0; v < nodes.cols(); ++v) {
    if (particle[static_cast<std::size_t>(v)] >= 0)
      network.rest.col(particle[static_cast<std::size_t>(v)]) = nodes.col(v);
  }
  network.report.input_vertices = static_cast<int>(nodes.cols());
  network.report.unreferenced = static_cast<int>(nodes.cols()) - n;
  network.report.meshes = 1;
  network.tets = static_cast<int>(mesh.tets.size());

  // Springs on unique tet edges; masses a quarter of each tet's volume per node; boundary
  // faces (used by one tet) oriented outwards.
  detail::SpringList springs;
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(n);
  struct FaceUse {
    int count = 0;
    std::array<int, 3> outward{};
    std::size_t order = 0;
  };
  std::map<std::array<int, 3>, FaceUse> faces;
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    std::array<int, 4> p{};
    for (int c = 0; c < 4; ++c)
      p[static_cast<std::size_t>(c)] =
          particle[static_cast<std::size_t>(mesh.tets[t][static_cast<std::size_t>(c)])];
    const Eigen::Vector3d a = network.rest.col(p[0]), b = network.rest.col(p[1]);
    const Eigen::Vector3d c = network.rest.col(p[2]), d = network.rest.col(p[3]);
    const double v6 = (b - a).dot((c - a).cross(d - a));
    // Zero volume: below 1e-12 of the cube of the mesh size (round-off of a flat tet).
    if (!(std::abs(v6) > 1e-12 * diagonal * diagonal * diagonal)) {
      fail(name, 0, "tetrahedron " + std::to_string(t) + " is degenerate (zero volume)",
           "remove flat tetrahedra from the mesh");
    }
    volume += std::abs(v6) / 6.0;
    for (const int v : p) lumped[v] += std::abs(v6) / 24.0;
    for (int x = 0; x < 4; ++x)
      for (int y = x + 1; y < 4; ++y)
        springs.add(p[static_cast<std::size_t>(x)], p[static_cast<std::size_t>(y)],
                    SpringKind::structural);
    // Outward faces of a positively oriented tet (a, b, c, d); reversed when it is negative.
    std::array<std::array<int, 3>, 4> out = {
        {{p[0], p[2], p[1]}, {p[0], p[1], p[3]}, {p[0], p[3], p[2]}, {p[1], p[2], p[3]}}};
    for (auto& f : out) {
      if (v6 < 0) std::swap(f[1], f[2]);
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      FaceUse& use = faces[key];
      if (use.count++ == 0) {
        use.outward = f;
        use.order = 4 * t + static_cast<std::size_t>(&f - out.data());
      }
    }
  }

  // The boundary in tet order, over its own vertex numbering (first use).
  std::vector<const FaceUse*> boundary;
  for (const auto& [key, use] : faces)
    if (use.count == 1) boundary.push_back(&use);
  std::sort(boundary.begin(), boundary.end(),
            [](const FaceUse* x, const FaceUse* y) { return x->order < y->order; });
  std::vector<int> surface_index(static_cast<std::size_t>(n), -1);
  std::vector<Eigen::Triplet<double>> weights;
  for (const FaceUse* use : boundary) {
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const int p = use->outward[static_cast<std::size_t>(c)];
      int& s = surface_index[static_cast<std::size_t>(p)];
      if (s < 0) {
        s = static_cast<int>(weights.size());
        weights.emplace_back(s, p, 1.0);
      }
      tri[static_cast<std::size_t>(c)] = s;
    }
    network.triangles.push_back(tri);
  }
  network.embedding.resize(static_cast<Eigen::Index>(weights.size()), n);
  network.embedding.setFromTriplets(weights.begin(), weights.end());
  network.topology = analyze_topology(network.triangles, static_cast<int>(weights.size()));
  network.area = surface_area(network.surface_positions(network.rest), network.triangles);
  network.volume = volume;
  if (!options.pins.groups.empty()) {
    fail(name, 0, "tet meshes have no groups to pin", "pin by index, box or nearest point");
  }
  detail::finish_network(network, springs, lumped, volume, volume, options, {}, name);
  return network;
}

}  // namespace ressort::meshes
