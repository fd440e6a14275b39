#pragma once
/// \file
/// The World of a scene, and its state in the scene's particle numbering (meshes/scene/README.md,
/// "Bodies"). Every command steps a scene through these, so a scene of several bodies, or of one
/// that collides with itself, runs with its contacts everywhere.

#include <memory>

#include "ressort/scene/scene.hpp"
#include "ressort/world.hpp"

namespace ressort::scene {

/// True if a body of the scene has collisions on (with other bodies, or with itself): its bodies
/// then act on each other, which no closed-form solution of the joined network knows of.
bool bodies_collide(const Scene& scene);

/// True if stepping the scene needs the world of several bodies: it has more than one body, or a
/// body with collisions on.
bool needs_body_world(const Scene& scene);

/// A world for the scene under `settings` (the scene's own, or a study's variant). A scene of one
/// body without collisions gets World(model, initial, settings), the study world, so its results
/// are those of the network alone; any other gets the scene's gravity and colliders and one
/// World body per scene body, added in order.
World make_world(const Scene& scene, const WorldSettings& settings);

/// make_world() for a program that keeps the scene beside its world: a scene of one body
/// without collisions gets a world that shares the scene's model instead of copying it (and
/// keeps `scene` alive), so the network is held once until a runtime change needs a copy.
World make_world(std::shared_ptr<const Scene> scene, const WorldSettings& settings);

/// make_world() started from `start` (x, v 3×N in the scene's numbering) instead of the scene's
/// initial state, as if the file had said so: a scene of one body without collisions gets
/// World(model, start, settings), any other one body per scene body from its columns of
/// `start`. Unlike set_scene_state() on a world already built, the guard's energy reference and
/// ω_max are those of `start`.
World make_world(const Scene& scene, const WorldSettings& settings, const State& start);

/// The world's state in the scene's numbering: every body's positions and velocities
/// concatenated in scene order (time and step from the world). `world` is make_world(scene, ...).
State scene_state(const Scene& scene, const World& world);

/// scene_state() without a copy where there is nothing to join: the world's own state for a
/// scene that make_world() gives a one-body world, else scene_state() written into `storage`.
/// The reference is valid until the world steps or `storage` changes.
const State& scene_state(const Scene& scene, const World& world, State& storage);

/// Sets every body of `world` from `state` in the scene's numbering (World::set_state per body).
void set_scene_state(const Scene& scene, World& world, const State& state);

// What a study reads of its one-body world, for a world of the scene's bodies: each is the
// one-body convenience itself (bit for bit) for a scene that make_world() gives the study world.

/// The energy of every body, summed term by term, J (bodies exchange no potential energy).
Energy scene_energy(const Scene& scene, const World& world);

/// The distance from equilibrium: the largest of the bodies' World::residual() (each field on
/// its own), dimensionless. Like World::residual(), it counts the contact forces of the supports
/// and of the collisions between and within bodies.
Residual scene_residual(const Scene& scene, const World& world);

/// The largest of the bodies' ω_max at the state they were added in, rad/s: the block-diagonal
/// stiffness of bodies that do not act on each other has the largest frequency of its blocks.
double scene_omega_max(const Scene& scene, const World& world);

/// The same ω_max from the scene alone, before its world is built (the same estimate on the
/// same model and positions, so the same bits): a check that runs first does not hold its
/// work arrays beside the world's.
double scene_omega_max(const Scene& scene);

}  // namespace ressort::scene
