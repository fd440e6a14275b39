#pragma once
/// \file
/// Jelly: a closed volume becomes a particle lattice filling it, or the nodes and edges of a
/// tetrahedral mesh (definitions: meshes/README.md, "Networks").

#include "ressort/meshes/network.hpp"
#include "ressort/meshes/network_options.hpp"
#include "ressort/meshes/tet_mesh.hpp"

namespace ressort::meshes {

/// A lattice jelly filling the closed, consistently oriented `surface`. The lattice has
/// options.lattice_resolution cells along the longest bounding-box side (cubic cells of side h);
/// a cell is kept when part of the body is inside it (sampled at 4³ points) or a surface vertex
/// lies in it; particles sit at the corners of kept cells. Springs: structural on cell edges,
/// shear on face and body diagonals, bending from a particle to the one two cells further along
/// each axis. Each surface vertex is carried by the 8 corners of its cell with trilinear
/// weights. Masses: each cell's share of the body (its inside samples, at least one) is split
/// equally among its 8 corners, scaled to the total. Throws MeshError (naming `name`) for an
/// open or non-manifold surface (with its boundary-edge count), misoriented faces, zero volume,
/// or invalid options.
Network build_lattice_jelly(const Surface& surface, const NetworkOptions& options,
                            std::string_view name);

/// A tet jelly: one particle per node used by a tet, one structural spring per unique tet edge
/// (shear and bending do not apply), masses lumped by volume (a quarter of each tet to each of
/// its nodes). The surface is the boundary: faces used by one tet, oriented outwards. The mesh
/// is placed by options.import.placement. Throws MeshError for a degenerate (zero-volume) tet.
Network build_tet_jelly(const TetMesh& mesh, const NetworkOptions& options, std::string_view name);

}  // namespace ressort::meshes
