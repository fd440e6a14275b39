#pragma once
/// \file
/// The game's bodies built in code as plain BodyDefs, as a game would without any mesh file
/// (README.md, "Using the engine from C++"): a rectangular cloth (the curtain, the flag) and a
/// lattice jelly cube.

#include <Eigen/Core>

#include "ressort/body_def.hpp"

namespace ressort::game {

/// A rectangular cloth of columns × rows particles (≥ 2 each): particle (c, r) is at
/// origin + c / (columns − 1) · across + r / (rows − 1) · down, index r · columns + c. Structural
/// springs along rows and columns and shear springs on both cell diagonals of stiffness k (N/m),
/// bending springs two particles apart of k / 5, all with damping c (N·s/m); two triangles per
/// cell, counter-clockwise seen from across × down. Mass `mass` (kg) split equally. No pins.
BodyDef cloth_def(int columns, int rows, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& across, const Eigen::Vector3d& down, double mass, double k,
                  double c);

/// A jelly cube: an n × n × n lattice (n ≥ 2) of side `side` m with its lowest corner at
/// `corner`, mass `mass` (kg) split equally, springs of stiffness k (N/m) and damping c (N·s/m)
/// from each particle to its 26 neighbours (edges, face and body diagonals). Its surface is the
/// lattice's boundary faces, two triangles per square, counter-clockwise seen from outside; the
/// surface vertices are the particles (the interior ones belong to no triangle).
BodyDef jelly_cube_def(int n, double side, const Eigen::Vector3d& corner, double mass, double k,
                       double c);

}  // namespace ressort::game
