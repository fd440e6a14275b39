#pragma once
/// \file
/// Contact between bodies and of a cloth with itself: which bodies collide, how thick their
/// surfaces are and how they rub and bounce (engine/README.md, "Collisions between bodies").
/// Off unless a body turns it on: a scene without it pays nothing.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ressort/collider.hpp"

namespace ressort {

/// How one body's surface meets other bodies' surfaces and its own.
struct CollisionSettings {
  bool with_bodies = false;  ///< collide with the other bodies that have it on
  bool self = false;         ///< collide with itself: elements that share no vertex
  /// Distance kept between surfaces, m (> 0): a pair of bodies keeps ½ (h_A + h_B), a body
  /// with itself h. Also the proximity within which contacts (and friction) act.
  double thickness = 0.005;
  Surface surface;  ///< μs ≥ μd ≥ 0 and restitution e in [0, 1] of this body's surface
  /// Collision filter: the body belongs to the groups set in `group` and collides with the
  /// groups set in `mask`; bodies A and B collide iff (A.group & B.mask) and (B.group & A.mask).
  std::uint32_t group = 1;
  std::uint32_t mask = ~std::uint32_t{0};
};

/// What the collision handling between and within bodies did, summed over the steps so far
/// (World::collision_stats; engine/README.md, "Collisions between bodies").
struct CollisionStats {
  std::int64_t proximity = 0;       ///< proximity impulses (resting and sliding contact)
  std::int64_t contact_sweeps = 0;  ///< Gauss–Seidel sweeps over the proximity contacts
  std::int64_t ccd = 0;             ///< continuous-detection impulses (pairs met in a step)
  std::int64_t ccd_passes = 0;      ///< passes of continuous detection
  std::int64_t zone_rounds = 0;     ///< impact-zone rounds (the fail-safe)
  std::int64_t zone_particles = 0;  ///< particles moved as impact zones
  /// Adds another count (one step's) to this one.
  CollisionStats& operator+=(const CollisionStats& o) {
    proximity += o.proximity;
    contact_sweeps += o.contact_sweeps;
    ccd += o.ccd;
    ccd_passes += o.ccd_passes;
    zone_rounds += o.zone_rounds;
    zone_particles += o.zone_particles;
    return *this;
  }
};

/// The coefficients of one contact pair, from the two surfaces (the same surface for
/// self-contact): friction coefficients by geometric mean, √(μ_A μ_B) (1 with 1 is 1, anything
/// with a frictionless surface is frictionless, and μs ≥ μd holds for the pair when it holds for
/// both), restitution by the larger of the two (a rubber ball bounces off a wooden floor).
inline Surface combine(const Surface& a, const Surface& b) {
  return Surface{std::sqrt(a.static_friction * b.static_friction),
                 std::sqrt(a.dynamic_friction * b.dynamic_friction),
                 std::max(a.restitution, b.restitution)};
}

/// Whether the filters of two bodies let them collide.
inline bool filters_pass(const CollisionSettings& a, const CollisionSettings& b) {
  return (a.group & b.mask) != 0 && (b.group & a.mask) != 0;
}

}  // namespace ressort
