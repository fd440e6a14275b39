#pragma once
// Bodies built in code for the World API tests (engine/README.md §12–14).

#include <Eigen/Core>

#include "networks.hpp"
#include "ressort/ressort.hpp"

namespace ressort::test {

/// An n×n cloth of `side` m in the horizontal plane at height y (centred on x = dx), total mass
/// 0.1 kg, structural + shear + bending springs k (N/m), c (N·s/m), two triangles per cell.
inline BodyDef cloth_def(int n, double side = 1.0, double y = 1.0, double k = 500.0,
                         double c = 0.05, double dx = 0.0) {
  Model m;
  BodyDef def;
  def.positions = add_cloth_grid(m, n, side, y, 0.1, k, c, /*bending=*/true);
  def.positions.row(0).array() += dx;
  def.masses = m.mass;
  def.springs = m.springs;
  for (int r = 0; r + 1 < n; ++r)
    for (int col = 0; col + 1 < n; ++col) {
      const int a = r * n + col, b = a + 1, d = a + n, e = d + 1;
      def.triangles.push_back({a, d, b});
      def.triangles.push_back({b, d, e});
    }
  return def;
}

/// A jelly cube: an n×n×n lattice of side `side` m with its lowest corner at `corner`, total
/// mass `mass` kg, springs k (N/m), c (N·s/m) to the 26 neighbours (edges, face and body
/// diagonals); its surface is the lattice's boundary faces, two triangles per square, and its
/// surface vertices are the particles (interior particles belong to no triangle).
inline BodyDef jelly_cube_def(int n, double side, const Eigen::Vector3d& corner, double mass = 1.0,
                              double k = 2000.0, double c = 0.5) {
  BodyDef def;
  const double a = side / (n - 1);
  auto id = [n](int i, int j, int l) { return (i * n + j) * n + l; };
  def.positions.resize(3, n * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        def.positions.col(id(i, j, l)) = corner + a * Eigen::Vector3d(i, j, l);
  def.total_mass = mass;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj)
            for (int dl = -1; dl <= 1; ++dl) {
              const int p = id(i, j, l);
              const int I = i + di, J = j + dj, L = l + dl;
              if (I < 0 || J < 0 || L < 0 || I >= n || J >= n || L >= n) continue;
              const int q = id(I, J, L);
              if (q <= p) continue;
              const double rest = (def.positions.col(q) - def.positions.col(p)).norm();
              def.springs.push_back(Spring{p, q, rest, k, c});
            }
  // Boundary faces: for each axis and each of its two sides, the n−1 × n−1 squares.
  for (int axis = 0; axis < 3; ++axis)
    for (int side_index : {0, n - 1})
      for (int u = 0; u + 1 < n; ++u)
        for (int w = 0; w + 1 < n; ++w) {
          auto at = [&](int uu, int ww) {
            int c3[3];
            c3[axis] = side_index;
            c3[(axis + 1) % 3] = uu;
            c3[(axis + 2) % 3] = ww;
            return id(c3[0], c3[1], c3[2]);
          };
          const int p0 = at(u, w), p1 = at(u + 1, w), p2 = at(u, w + 1), p3 = at(u + 1, w + 1);
          if (side_index == 0) {
            def.triangles.push_back({p0, p2, p1});
            def.triangles.push_back({p1, p2, p3});
          } else {
            def.triangles.push_back({p0, p1, p2});
            def.triangles.push_back({p1, p3, p2});
          }
        }
  return def;
}

/// True if two matrices are equal bit for bit (NaN never equal).
inline bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && (a.array() == b.array()).all();
}
inline bool same_bits(const State& a, const State& b) {
  return same_bits(a.x, b.x) && same_bits(a.v, b.v);
}

}  // namespace ressort::test
