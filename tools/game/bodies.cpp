#include "bodies.hpp"

#include <cstdlib>

namespace ressort::game {
namespace {

void add_spring(BodyDef& def, int i, int j, double k, double c) {
  const double rest = (def.positions.col(j) - def.positions.col(i)).norm();
  def.springs.push_back(Spring{i, j, rest, k, c});
}

}  // namespace

BodyDef cloth_def(int columns, int rows, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& across, const Eigen::Vector3d& down, double mass, double k,
                  double c) {
  BodyDef def;
  auto id = [columns](int col, int row) { return row * columns + col; };
  def.positions.resize(3, columns * rows);
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < columns; ++col) {
      def.positions.col(id(col, row)) =
          origin + across * (col / (columns - 1.0)) + down * (row / (rows - 1.0));
    }
  }
  def.total_mass = mass;
  // The usual cloth network (meshes/README.md, "Networks"): structural and
  // shear resist stretch and shear, the weaker bending springs two particles apart resist folds.
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < columns; ++col) {
      const int p = id(col, row);
      if (col + 1 < columns) add_spring(def, p, id(col + 1, row), k, c);
      if (row + 1 < rows) add_spring(def, p, id(col, row + 1), k, c);
      if (col + 1 < columns && row + 1 < rows) {
        add_spring(def, p, id(col + 1, row + 1), k, c);
        add_spring(def, id(col + 1, row), id(col, row + 1), k, c);
        def.triangles.push_back({p, id(col + 1, row), id(col, row + 1)});
        def.triangles.push_back({id(col + 1, row), id(col + 1, row + 1), id(col, row + 1)});
      }
      if (col + 2 < columns) add_spring(def, p, id(col + 2, row), k / 5.0, c);
      if (row + 2 < rows) add_spring(def, p, id(col, row + 2), k / 5.0, c);
    }
  }
  return def;
}

BodyDef jelly_cube_def(int n, double side, const Eigen::Vector3d& corner, double mass, double k,
                       double c) {
  BodyDef def;
  const double a = side / (n - 1);
  auto id = [n](int i, int j, int l) { return (i * n + j) * n + l; };
  def.positions.resize(3, n * n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int l = 0; l < n; ++l) {
        def.positions.col(id(i, j, l)) = corner + a * Eigen::Vector3d(i, j, l);
      }
    }
  }
  def.total_mass = mass;
  // Each particle to every neighbour of its 3 × 3 × 3 block, each pair once.
  for (int p = 0; p < n * n * n; ++p) {
    const int i = p / (n * n), j = (p / n) % n, l = p % n;
    for (int q = p + 1; q < n * n * n; ++q) {
      const int I = q / (n * n), J = (q / n) % n, L = q % n;
      if (std::abs(I - i) <= 1 && std::abs(J - j) <= 1 && std::abs(L - l) <= 1) {
        add_spring(def, p, q, k, c);
      }
    }
  }
  // Boundary faces: for each axis and each of its two sides, the (n − 1)² squares.
  for (int axis = 0; axis < 3; ++axis) {
    for (int layer : {0, n - 1}) {
      for (int u = 0; u + 1 < n; ++u) {
        for (int w = 0; w + 1 < n; ++w) {
          auto at = [&](int uu, int ww) {
            int ijl[3];
            ijl[axis] = layer;
            ijl[(axis + 1) % 3] = uu;
            ijl[(axis + 2) % 3] = ww;
            return id(ijl[0], ijl[1], ijl[2]);
          };
          const int p0 = at(u, w), p1 = at(u + 1, w), p2 = at(u, w + 1), p3 = at(u + 1, w + 1);
          // (axis + 1) × (axis + 2) = +axis: counter-clockwise from outside on the far side,
          // reversed on the near one.
          if (layer == 0) {
            def.triangles.push_back({p0, p2, p1});
            def.triangles.push_back({p1, p2, p3});
          } else {
            def.triangles.push_back({p0, p1, p2});
            def.triangles.push_back({p1, p3, p2});
          }
        }
      }
    }
  }
  return def;
}

}  // namespace ressort::game
