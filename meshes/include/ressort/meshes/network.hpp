#pragma once
/// \file
/// A particle/spring network built from a mesh: the engine Model, the rest positions, the kind
/// of every spring and the surface to render and export.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ressort/meshes/surface.hpp"
#include "ressort/meshes/topology.hpp"
#include "ressort/model.hpp"

namespace ressort::meshes {

/// The role of a spring in a mesh network (definitions: meshes/README.md, "Networks").
enum class SpringKind : unsigned char {
  structural,  ///< a mesh edge, lattice edge or tet edge
  shear,       ///< across two triangles, a quad diagonal, a lattice face or body diagonal
  bending,     ///< between two vertices two edges apart on a nearly straight line
};

/// "structural", "shear" or "bending".
std::string_view spring_kind_name(SpringKind kind);

/// A body ready for the engine. The mesh is the rest shape: every spring's rest length is its
/// length in `rest`.
struct Network {
  Model model;                    ///< masses (kg), pins and springs; no force terms
  Eigen::Matrix3Xd rest;          ///< rest and initial positions, m, 3×N
  std::vector<SpringKind> kinds;  ///< kinds[s]: the kind of model.springs[s]
  /// The rendered surface: its triangles index surface vertices, whose positions are
  /// x · embeddingᵀ (one row per surface vertex, weights summing to 1). A cloth's surface
  /// vertices are its particles; a lattice jelly's are carried by trilinear weights of the
  /// lattice cell they sit in; a tet jelly's are its boundary nodes.
  std::vector<std::array<int, 3>> triangles;
  Eigen::SparseMatrix<double, Eigen::RowMajor> embedding;  ///< surface vertices × particles
  Topology topology;      ///< of the surface (cloth) or of the boundary (jelly)
  ImportReport report;    ///< what the import merged and dropped
  int tets = 0;           ///< tetrahedra read (tet jelly), else 0
  int lattice_cells = 0;  ///< active lattice cells (lattice jelly), else 0
  double area = 0.0;      ///< surface area at rest, m²
  double volume = 0.0;    ///< enclosed volume at rest (jelly), m³; 0 for a cloth

  /// Number of particles.
  int size() const { return model.size(); }
  /// Number of springs of `kind`.
  int spring_count(SpringKind kind) const;
  /// Surface vertex positions for particle positions `x` (3×N, m), m, 3×S.
  Eigen::Matrix3Xd surface_positions(const Eigen::Matrix3Xd& x) const;
};

}  // namespace ressort::meshes
