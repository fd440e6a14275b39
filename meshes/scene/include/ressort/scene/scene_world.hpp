#pragma once
/// \file
/// The World of a scene, and its state in the scene's particle numbering (meshes/scene/README.md,
/// "Bodies"). Every command steps a scene through these, so a scene of several bodies, or of one
/// that collides with itself, runs with its contacts everywhere.

#include "ressort/scene/scene.hpp"
#include "ressort/world.hpp"

namespace ressort::scene {

/// True if stepping the scene needs the world of several bodies: it has more than one body, or a
/// body with collisions on.
bool needs_body_world(const Scene& scene);

/// A world for the scene under `settings` (the scene's own, or a study's variant). A scene of one
/// body without collisions gets World(model, initial, settings), the study world, so its results
/// are those of the network alone; any other gets the scene's gravity and colliders and one
/// World body per scene body, added in order.
World make_world(const Scene& scene, const WorldSettings& settings);

/// The world's state in the scene's numbering: every body's positions and velocities
/// concatenated in scene order (time and step from the world). `world` is make_world(scene, ...).
State scene_state(const Scene& scene, const World& world);

/// Sets every body of `world` from `state` in the scene's numbering (World::set_state per body).
void set_scene_state(const Scene& scene, World& world, const State& state);

}  // namespace ressort::scene
