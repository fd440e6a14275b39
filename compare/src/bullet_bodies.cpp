#include "ressort/compare/bullet_bodies.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ressort::compare {

namespace {

/// Whether the sorted list `list` holds `i`.
bool holds(const std::vector<int>& list, int i) {
  return std::binary_search(list.begin(), list.end(), i);
}

/// A boundary-candidate square of a cell: its corners in cyclic order and its cell's centre.
struct Square {
  std::array<int, 4> corners{};
  Eigen::Vector3d cell_centre = Eigen::Vector3d::Zero();
  int cells = 0;  // how many cells have it
};

}  // namespace

std::vector<std::array<int, 3>> lattice_boundary_faces(const BodyDef& def) {
  const int n = def.size();
  double a = INFINITY;
  for (const Spring& s : def.springs)
    if (s.rest_length > 0.0) a = std::min(a, s.rest_length);
  if (!std::isfinite(a)) return {};
  // Springs by rest length: cell edges a, face diagonals √2 a, body diagonals √3 a (bending
  // springs, 2 a, take no part). The lattice is built at its rest lengths, so they agree to
  // round-off.
  const double tol = 1e-6;
  const auto is = [&](double length, double ratio) {
    return std::abs(length / a - ratio) <= tol * ratio;
  };
  std::vector<std::vector<int>> edge(static_cast<std::size_t>(n)), face(edge);
  std::vector<std::pair<int, int>> diagonals;
  for (const Spring& s : def.springs) {
    const auto i = static_cast<std::size_t>(s.i), j = static_cast<std::size_t>(s.j);
    if (is(s.rest_length, 1.0)) {
      edge[i].push_back(s.j);
      edge[j].push_back(s.i);
    } else if (is(s.rest_length, std::sqrt(2.0))) {
      face[i].push_back(s.j);
      face[j].push_back(s.i);
    } else if (is(s.rest_length, std::sqrt(3.0))) {
      diagonals.emplace_back(s.i, s.j);
    }
  }
  for (auto* lists : {&edge, &face})
    for (auto& l : *lists) std::sort(l.begin(), l.end());

  // Each cell from one of its four body diagonals (p, q): p's three edge neighbours A_k are q's
  // face-diagonal neighbours, and the corner between A_i and A_j is an edge neighbour of both
  // and of q. Local coordinates: p = 000, A_k = e_k, B_ij = e_i + e_j, q = 111.
  std::set<std::array<int, 8>> cells;
  std::map<std::array<int, 4>, Square> squares;
  for (const auto& [p, q] : diagonals) {
    std::vector<int> A;
    for (int r : edge[static_cast<std::size_t>(p)])
      if (holds(face[static_cast<std::size_t>(q)], r)) A.push_back(r);
    if (A.size() != 3) continue;
    int B[3][3] = {};
    bool complete = true;
    for (int i = 0; i < 3 && complete; ++i)
      for (int j = i + 1; j < 3 && complete; ++j) {
        int found = -1;
        for (int r : edge[static_cast<std::size_t>(A[static_cast<std::size_t>(i)])])
          if (r != p && holds(edge[static_cast<std::size_t>(A[static_cast<std::size_t>(j)])], r) &&
              holds(edge[static_cast<std::size_t>(q)], r))
            found = r;
        B[i][j] = B[j][i] = found;
        complete = found >= 0;
      }
    if (!complete) continue;
    std::array<int, 8> key{p, q, A[0], A[1], A[2], B[0][1], B[0][2], B[1][2]};
    std::sort(key.begin(), key.end());
    if (!cells.insert(key).second) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int c : key) centre += def.positions.col(c);
    centre /= 8.0;
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const int ak = A[static_cast<std::size_t>(k)];
      const std::array<std::array<int, 4>, 2> both{
          std::array<int, 4>{p, A[static_cast<std::size_t>(i)], B[i][j],
                             A[static_cast<std::size_t>(j)]},
          std::array<int, 4>{ak, B[k][i], q, B[k][j]}};
      for (const std::array<int, 4>& cyclic : both) {
        std::array<int, 4> sorted = cyclic;
        std::sort(sorted.begin(), sorted.end());
        Square& sq = squares[sorted];
        if (sq.cells++ == 0) {
          sq.corners = cyclic;
          sq.cell_centre = centre;
        }
      }
    }
  }

  std::vector<std::array<int, 3>> faces;
  for (const auto& [key, sq] : squares) {
    if (sq.cells != 1) continue;
    const auto& [v0, v1, v2, v3] = sq.corners;
    const Eigen::Vector3d x0 = def.positions.col(v0);
    const Eigen::Vector3d normal = (def.positions.col(v1) - x0).cross(def.positions.col(v2) - x0);
    const Eigen::Vector3d middle =
        0.25 * (x0 + def.positions.col(v1) + def.positions.col(v2) + def.positions.col(v3));
    if (normal.dot(middle - sq.cell_centre) >= 0.0) {
      faces.push_back({v0, v1, v2});
      faces.push_back({v0, v2, v3});
    } else {
      faces.push_back({v0, v3, v2});
      faces.push_back({v0, v2, v1});
    }
  }
  return faces;
}

std::vector<std::array<int, 3>> bullet_faces(const BodyDef& def) {
  return def.embedding.rows() == 0 ? def.triangles : lattice_boundary_faces(def);
}

namespace {

/// Per body, the triangles of `kind` (computed once per run: the lattice's boundary is a search).
std::vector<std::vector<std::array<int, 3>>> body_triangles(const scene::Scene& scene,
                                                            SurfaceKind kind) {
  std::vector<std::vector<std::array<int, 3>>> t;
  for (std::size_t k = 0; k < scene.bodies.size(); ++k)
    t.push_back(kind == SurfaceKind::drawn ? scene.bodies[k].triangles()
                                           : bullet_faces(scene::body_def(scene, k)));
  return t;
}

std::vector<SurfaceMesh> meshes_at(const scene::Scene& scene, const Eigen::Matrix3Xd& x,
                                   SurfaceKind kind,
                                   const std::vector<std::vector<std::array<int, 3>>>& triangles) {
  std::vector<SurfaceMesh> out;
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    const scene::SceneBody& b = scene.bodies[k];
    const Eigen::Matrix3Xd xb = x.middleCols(b.first_particle, b.size());
    SurfaceMesh m;
    if (kind == SurfaceKind::drawn && b.own.embedding.rows() > 0) {
      m.vertices = xb * b.own.embedding.transpose();
    } else {
      m.vertices = xb;
    }
    m.triangles = triangles[k];
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

std::vector<SurfaceMesh> surface_meshes(const scene::Scene& scene, const Eigen::Matrix3Xd& x,
                                        SurfaceKind kind) {
  return meshes_at(scene, x, kind, body_triangles(scene, kind));
}

std::vector<std::vector<SurfaceMesh>> surface_frames(const scene::Scene& scene,
                                                     const Trajectory& trajectory,
                                                     SurfaceKind kind) {
  const auto triangles = body_triangles(scene, kind);
  std::vector<std::vector<SurfaceMesh>> frames;
  frames.reserve(trajectory.x.size());
  for (const Eigen::Matrix3Xd& x : trajectory.x)
    frames.push_back(meshes_at(scene, x, kind, triangles));
  return frames;
}

}  // namespace ressort::compare
