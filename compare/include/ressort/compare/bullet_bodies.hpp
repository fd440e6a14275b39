#pragma once
/// \file
/// The surfaces of a scene's bodies as Bullet collides them and as they are drawn, per frame of
/// a run (compare/README.md §15). Bullet's faces must be on its nodes: a body whose drawn
/// surface rides a lattice (BodyDef::embedding non-empty) collides in Bullet through the
/// lattice's boundary faces instead, which enclose the drawn surface.

#include <array>
#include <vector>

#include "ressort/body_def.hpp"
#include "ressort/compare/intersections.hpp"
#include "ressort/compare/reference.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::compare {

/// The boundary faces of the lattice of `def`, two triangles per boundary square, wound
/// counter-clockwise seen from outside, over its particles (local indices). A cell is found by
/// its body-diagonal springs (rest length √3 a, a the shortest rest length; a lattice jelly's
/// shear springs, meshes/README.md, "Networks"), its corners by the edge (a) and face-diagonal
/// (√2 a) springs that join them; a square is on the boundary when one cell has it. Empty when
/// `def` has no such cells (not a lattice).
std::vector<std::array<int, 3>> lattice_boundary_faces(const BodyDef& def);

/// The faces Bullet gets for `def` when it has contact: its triangles when they are on its
/// particles (no embedding), else lattice_boundary_faces(def).
std::vector<std::array<int, 3>> bullet_faces(const BodyDef& def);

/// Which surface of a body surface_meshes() gives.
enum class SurfaceKind {
  drawn,   ///< BodyDef::triangles over the surface vertices (the embedding applied): what is seen
  bullet,  ///< bullet_faces() over the particles: what Bullet collides
};

/// Every body's surface for the particle positions `x` (3×N, m, in the scene's numbering, as a
/// BulletNetwork's state() or a recorded frame): one mesh per scene body, in order. A body
/// without triangles gets its vertices and no triangles.
std::vector<SurfaceMesh> surface_meshes(const scene::Scene& scene, const Eigen::Matrix3Xd& x,
                                        SurfaceKind kind = SurfaceKind::drawn);

/// surface_meshes() of every recorded frame of a run: [frame][body]. Pass the result of a frame
/// to intersecting_triangle_pairs() to count the intersecting triangle pairs of that frame.
std::vector<std::vector<SurfaceMesh>> surface_frames(const scene::Scene& scene,
                                                     const Trajectory& trajectory,
                                                     SurfaceKind kind = SurfaceKind::drawn);

}  // namespace ressort::compare
