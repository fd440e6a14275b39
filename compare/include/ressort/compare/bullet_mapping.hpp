#pragma once
/// \file
/// How a scene's network is put into Bullet 3.24, and what Bullet cannot represent of it
/// (compare/README.md §7). One mapping is planned per scene and Bullet mode; the adapter
/// (bullet_network.hpp) builds exactly what it says, and the report lists its limitations, so
/// nothing is approximated silently.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ressort/compare/bullet_mode.hpp"
#include "ressort/model.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/state.hpp"

namespace ressort::compare {

/// The parameters Bullet gets for one of the scene's springs.
struct LinkParameters {
  double stiffness = 0.0;  ///< k Bullet uses, N/m (the physical k that kLST stands for, classic)
  double damping = 0.0;    ///< c Bullet uses, N·s/m (0 in the classic world, which has none)
  bool bending = false;    ///< flagged m_bbending: uses the spring force's bending_k (deformable)
};

/// One scene body as one btSoftBody (compare/README.md §15): which nodes and links it has, the
/// faces it collides through, and its contact switches.
struct BulletBodyPlan {
  std::string name;        ///< the scene body's name
  int first_particle = 0;  ///< its node 0 in the scene's numbering
  int size = 0;            ///< its number of nodes
  /// The scene springs that are its links, in scene order (indices into Model::springs).
  std::vector<int> springs;
  /// Bullet faces over its nodes (local indices), given only to a body with contact (the body's
  /// triangles, or its lattice's boundary when its drawn surface is embedded; bullet_bodies.hpp).
  std::vector<std::array<int, 3>> faces;
  bool faces_from_lattice = false;  ///< faces are the lattice's boundary, not the drawn surface
  /// Deformable–deformable contact with the other bodies that have it (fCollision::VF_DD in the
  /// deformable world, VF_SS in the classic one).
  bool with_bodies = false;
  bool self = false;  ///< self-collision (setSelfCollision(true); deformable world only)
  /// Collision margin of the soft body, m: half its thickness for a body with contact (a pair
  /// keeps ½ (h_A + h_B), a body itself h, as ressort), else BulletMapping::collision_margin.
  double margin = 1e-3;
  /// m_cfg.kDF: 1 without contact; with contact √μ (deformable: a pair's μ is kDF_A × kDF_B) or
  /// μ (classic: max(kDF_A, kDF_B)), μ the body surface's coefficient for the regime that matters.
  double friction = 1.0;
};

/// The plan for one scene in one Bullet mode.
struct BulletMapping {
  BulletMode mode = BulletMode::deformable_implicit;  ///< the world it is for
  /// Per scene spring, in order: what Bullet's link gets.
  std::vector<LinkParameters> links;
  /// Deformable world: the k and c of its single btDeformableMassSpringForce (N/m, N·s/m), and
  /// the bending_k of links flagged m_bbending (N/m; equal to k when there are none).
  double stiffness = 0.0, damping = 0.0, bending_stiffness = 0.0;
  /// Friction per collider (dimensionless), given to the static rigid body: Bullet's effective
  /// coefficient is the soft body's kDF × this, so it is μ / kDF (μ with kDF = 1, the bodies
  /// without contact; compare/README.md §15).
  std::vector<double> friction;
  /// Per-step velocity factor standing for viscous drag ν: m_cfg.drag (deformable, v ← v (1 −
  /// drag)) or kDP (classic), ≈ ν h / m̄ to first order. 0 without drag.
  double drag = 0.0;
  bool constant_loads = false;  ///< the scene's constant loads are applied (classic only)
  /// Collision margin of the soft body, m: min(1 mm, D / 100) with D the initial bounding-box
  /// diagonal (1 m if 0). Bullet holds nodes at this distance from a collider's surface, where
  /// ressort holds them on it (a limitation says so in scenes with colliders); Bullet's default,
  /// 0.25 m, would float a cloth a quarter metre above a floor.
  double collision_margin = 1e-3;
  /// What Bullet cannot represent in this scene, one sentence each, naming what was done
  /// instead. Empty when the mapping is exact.
  std::vector<std::string> limitations;
  /// Differences of treatment that are not approximations of the scene (e.g. Bullet's explicit
  /// mode solving spring damping implicitly), one sentence each.
  std::vector<std::string> notes;
  /// The soft bodies, in scene order, covering the nodes 0 … N−1 in order: one for a network
  /// (plan from a Model), one per scene body for a scene with several bodies or with contact.
  std::vector<BulletBodyPlan> bodies;
};

/// Plans how `model` (starting at `initial`, stepped with h in s) goes into Bullet's `mode`.
///
/// Springs: the deformable world shares one k and c among all its links plus one bending k
/// (btDeformableMultiBodyDynamicsWorld::addForce merges forces by type): the most common (k, c)
/// pair becomes the spring force, the next most common pair with the same c the bending links;
/// any other spring gets the main k and c, and a limitation says so. The classic world gives
/// each link its own material, so every k is kept (as kLST, see classic_calibration.hpp).
///
/// Friction: Bullet has one coefficient for sticking and sliding. Where μs ≠ μd, the one the
/// scene's outcome turns on is used: μs when a particle rests on that collider at t = 0 (does it
/// start to slide?), otherwise μd (a body arrives moving and slides).
BulletMapping plan_bullet_mapping(const Model& model, const State& initial, double h,
                                  BulletMode mode);

/// Plans how `scene` goes into Bullet's `mode`: the plan of its network (scene.model,
/// scene.initial, as above) with one soft body per scene body (compare/README.md §15). A scene of
/// one body without contact (collision.with_bodies and .self off) gets exactly the network's
/// plan, so its Bullet run is bit for bit the network's. Otherwise each body gets its nodes and
/// links; a body with contact gets faces, a margin of half its thickness and kDF from its
/// surface's friction, and the colliders' friction is divided by kDF so that kDF × friction is
/// still the collider's μ. Whatever Bullet cannot do of the contacts is in `limitations`.
BulletMapping plan_bullet_mapping(const scene::Scene& scene, double h, BulletMode mode);

/// Signed distance from `p` to collider `c`'s surface at t = 0, m (negative inside).
double collider_distance(const Collider& c, const Eigen::Vector3d& p);

}  // namespace ressort::compare
