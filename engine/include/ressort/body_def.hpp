#pragma once
/// \file
/// The definition of a body added to a World: a plain struct with defaults and units, checked by
/// check_body() (definition.hpp) before the world accepts it. The meshes library builds one from
/// a mesh file (ressort::meshes::body_def).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <optional>
#include <vector>

#include "ressort/collision.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "ressort/wind.hpp"

namespace ressort {

/// A particle/spring network and its surface. Field paths in check_body()'s messages follow the
/// scene format (README.md, "Scene format"): /particles/i/position, /springs/k/stiffness, ...
struct BodyDef {
  Eigen::Matrix3Xd positions;   ///< initial particle positions, m, 3×N (N ≥ 1)
  Eigen::Matrix3Xd velocities;  ///< initial velocities, m/s, 3×N; empty = at rest
  Eigen::VectorXd masses;       ///< m_i, kg (> 0), N entries; empty = total_mass / N each
  double total_mass = 1.0;      ///< kg (> 0), split equally when `masses` is empty
  std::vector<Spring> springs;  ///< Hooke springs: L0 m, k N/m, c N·s/m (model.hpp)
  /// Pinned particles (zero inverse mass), each listed once. A pin stays where it is unless
  /// World::drive_pin moves it (a kinematic pin: a flag pole, a hand).
  std::vector<int> pins;
  double viscous_drag = 0.0;                   ///< ν, N·s/m: force −ν v_i on every particle
  std::vector<ConstantForce> constant_forces;  ///< constant loads, N; empty = none
  std::optional<Gravitation> gravitation;      ///< pairwise gravitation within the body; O(N²)
  /// Surface triangles over the surface vertices, counter-clockwise seen from the front side:
  /// drawn, grabbed and blown on by the wind. Empty: a body without a surface.
  std::vector<std::array<int, 3>> triangles;
  /// Surface vertices × particles weights (rows sum to 1): surface vertex s is at
  /// Σ_i embedding(s, i) x_i. Empty: the surface vertices are the particles (a cloth). A lattice
  /// jelly's surface rides its cells with trilinear weights.
  Eigen::SparseMatrix<double, Eigen::RowMajor> embedding;
  Aerodynamics aerodynamics;  ///< how the surface feels World::set_wind (C_d, C_l)
  /// Contact with other bodies and with itself through the surface (the triangles; the
  /// particles alone when there are none). Off by default.
  CollisionSettings collision;

  /// Number of particles.
  int size() const { return static_cast<int>(positions.cols()); }
  /// Number of surface vertices: embedding rows, or N without an embedding.
  int surface_size() const {
    return embedding.rows() > 0 ? static_cast<int>(embedding.rows()) : size();
  }
};

/// The network of a body definition as the engine steps it: masses (total_mass split equally
/// when `masses` is empty), pins, springs, drag, gravitation and constant loads; no gravity (the
/// world's) and no colliders (the world's). Call check_body first: `def` must be valid.
Model to_model(const BodyDef& def);
/// The same, taking `def`'s masses, springs and constant loads instead of copying them (its
/// positions and velocities stay, for an initial_state(BodyDef&&) after it: def.size() is read
/// from the positions).
Model to_model(BodyDef&& def);

/// The body's state at t = 0: its positions, and its velocities or rest.
State initial_state(const BodyDef& def);
/// The same, taking `def`'s positions and velocities instead of copying them (the rest stays,
/// for to_model).
State initial_state(BodyDef&& def);

/// A collider definition: its shape in its own frame, its surface and its motion. The world
/// places it by a pose (World::set_collider_pose), the identity when it is added, and moves it
/// with `velocity` between pose updates.
using ColliderDef = Collider;

}  // namespace ressort
