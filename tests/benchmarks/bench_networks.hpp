#pragma once
// The networks the step benchmarks time (engine/README.md §16) and the counter they report,
// shared by step_cost_bench (Ressort) and bullet_step_bench (the same networks in Bullet).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <utility>

#include "networks.hpp"

namespace ressort::bench {

/// A network and its state at t = 0.
struct Network {
  Model model;
  State state;
};

/// The hanging cloth of n×n particles: 1 m, 1 kg, hung in the xy plane from its two top corners
/// (pinned), structural and both shear springs, k = 1000 N/m, c = 0.05 N·s/m, gravity; with
/// `bending`, springs two spacings long at 100 N/m as compare/scenes/hanging_cloth.json.
inline Network hanging_cloth(int n, bool bending = false) {
  Network net;
  Model& model = net.model;
  State& state = net.state;
  state.x = test::add_cloth_grid(model, n, 1.0, 0.0, 1.0, 1000.0, 0.05, bending);
  for (Spring& s : model.springs)
    if (s.rest_length > 1.9 / (n - 1)) s.stiffness = 100.0;
  // Hung in the xy plane: rows go down from y = 0.
  for (int i = 0; i < n * n; ++i) std::swap(state.x(1, i), state.x(2, i));
  state.x.row(1) = -state.x.row(1).array() - 0.5;
  state.v = Eigen::Matrix3Xd::Zero(3, n * n);
  model.pinned.assign(static_cast<std::size_t>(n * n), false);
  model.pinned[0] = model.pinned[static_cast<std::size_t>(n - 1)] = true;
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  return net;
}

/// A lattice jelly of n×n×n particles in x-fastest order: a 0.2 m cube of 8 kg in free fall,
/// springs along the cell edges, face diagonals and body diagonals (the lattice jelly's
/// structural and shear springs, meshes/README.md), k = 2000 N/m, c = 0.5 N·s/m.
inline Network lattice_jelly(int n) {
  Network net;
  const double a = 0.2 / (n - 1);
  const auto id = [n](int i, int j, int k) { return i + n * (j + n * k); };
  net.state.x.resize(3, n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) net.state.x.col(id(i, j, k)) = a * Eigen::Vector3d(i, j, k);
  net.state.v = Eigen::Matrix3Xd::Zero(3, n * n * n);
  net.model.mass = Eigen::VectorXd::Constant(n * n * n, 8.0 / (n * n * n));
  // Every cell's corner pairs differing in one, two or three coordinates, each pair once: from
  // each particle to the neighbours with a larger index among the 13 forward offsets.
  const int offsets[13][3] = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},  {1, 1, 0},  {1, -1, 0},
                              {1, 0, 1},  {1, 0, -1}, {0, 1, 1},  {0, 1, -1}, {1, 1, 1},
                              {1, 1, -1}, {1, -1, 1}, {1, -1, -1}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& o : offsets) {
          const int i2 = i + o[0], j2 = j + o[1], k2 = k + o[2];
          if (i2 < 0 || j2 < 0 || k2 < 0 || i2 >= n || j2 >= n || k2 >= n) continue;
          const int p = id(i, j, k), q = id(i2, j2, k2);
          const double rest = (net.state.x.col(q) - net.state.x.col(p)).norm();
          net.model.springs.push_back({p, q, rest, 2000.0, 0.5});
        }
  net.model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  return net;
}

/// The per-spring time of a step (real or CPU time, as the benchmark reports) and the spring
/// count, as counters.
inline void per_spring(benchmark::State& st, double springs) {
  st.counters["per_spring"] = benchmark::Counter(
      springs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["springs"] = springs;
}

}  // namespace ressort::bench
