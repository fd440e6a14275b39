#pragma once
/// \file
/// The choices that turn a mesh into a particle/spring network: cloth or jelly, spring kinds,
/// mass, lattice resolution, pins. The scene "mesh" section and `ressort info` flags map onto it.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ressort/meshes/import.hpp"

namespace ressort::meshes {

/// What kind of body the mesh becomes.
enum class BodyKind {
  cloth,  ///< the surface itself: particles at vertices, springs on the surface
  jelly,  ///< a volume: a lattice filling a closed surface, or the tets of a tet mesh
};

/// The stiffness and damping of one spring kind. Give either `stiffness` or `modulus`.
struct SpringKindOptions {
  /// k of every spring of this kind, N/m (> 0). Used when modulus is 0.
  double stiffness = 0.0;
  /// Young's modulus E, Pa (> 0), instead of a stiffness: every spring of the kind gets
  /// k_e = E · V / (n · L_e²), where V is the body's volume (cloth: area × thickness), n the
  /// number of springs of the kind and L_e the rest length. Then a strain ε along every spring
  /// stores ½ E ε² V in total, as a bar of modulus E would.
  double modulus = 0.0;
  double damping = 0.0;  ///< c, axial damping, N·s/m (≥ 0)
};

/// The body's mass: exactly one of the two is used (total if set, else density).
struct MassOptions {
  std::optional<double> total;  ///< total mass, kg (> 0)
  /// Density: kg/m² (areal, cloth) or kg/m³ (jelly); total = density · area or volume.
  std::optional<double> density;
};

/// Which particles never move. Every rule adds pins; a particle may be chosen twice.
struct PinOptions {
  std::vector<int> indices;                ///< particle indices (as `ressort info` numbers them)
  std::vector<Eigen::AlignedBox3d> boxes;  ///< every particle inside an axis-aligned box, m
  std::vector<Eigen::Vector3d> nearest;    ///< the particle nearest to each point, m
  std::vector<std::string> groups;         ///< the particles of the faces of named groups
};

/// Everything that decides the network built from a mesh file.
struct NetworkOptions {
  BodyKind body = BodyKind::cloth;  ///< cloth or jelly
  ImportOptions import;             ///< placement, weld tolerance, degenerate-face policy
  std::optional<SpringKindOptions> structural;  ///< edges (lattice or tet edges); absent: none
  std::optional<SpringKindOptions> shear;       ///< across triangle pairs, quad or cell diagonals
  std::optional<SpringKindOptions> bending;     ///< between vertices two edges apart in line
  MassOptions mass;                             ///< default: total 1 kg
  double thickness = 1e-3;                      ///< cloth thickness for a modulus, m (> 0)
  /// Jelly from a surface: lattice cells along the longest bounding-box side (1 … 128).
  int lattice_resolution = 10;
  PinOptions pins;  ///< fixed particles
};

}  // namespace ressort::meshes
