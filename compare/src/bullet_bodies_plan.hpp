#pragma once
// Private to ressort::compare: the per-body part of plan_bullet_mapping(scene, …)
// (compare/README.md §15).

#include "ressort/compare/bullet_mapping.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::compare::detail {

/// Replaces m.bodies by one plan per scene body (nodes, links, faces, contact switches, margin,
/// kDF), sets the colliders' friction to μ / kDF, and adds what Bullet cannot do of the contacts
/// to m.limitations (and the exact rules to m.notes). `m` is the plan of scene.model. Throws
/// std::invalid_argument if the bodies do not cover the nodes in order or a spring joins two.
void plan_bodies(const scene::Scene& scene, BulletMapping& m);

}  // namespace ressort::compare::detail
