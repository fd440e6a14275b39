#pragma once
/// \file
/// Cloth: a surface becomes particles at its vertices joined by structural, shear and bending
/// springs (definitions: meshes/README.md, "Networks").

#include "ressort/meshes/network.hpp"
#include "ressort/meshes/network_options.hpp"

namespace ressort::meshes {

/// The cloth network of `surface` (open or closed). Springs: structural on unique edges (quad
/// sides, not the diagonal that splits a quad); shear between the opposite vertices of two
/// triangles sharing an edge, and both diagonals of each quad; bending between u and w when
/// both are neighbours of a vertex v, each is the other's most opposite neighbour around v, and
/// the angle u–v–w is at least 150°. A pair of particles gets at most one spring (the first
/// kind in that order). Masses lumped by area: each quad gives a quarter of its mass to each
/// corner, each other triangle a third. `name` names the file in messages. Throws MeshError for an
/// unknown pin group, a pin index out of range, or invalid options. The network takes the
/// surface's positions and triangles over (pass an rvalue so that they are not copied).
Network build_cloth(Surface surface, const NetworkOptions& options, std::string_view name);

}  // namespace ressort::meshes
