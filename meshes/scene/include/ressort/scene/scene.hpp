#pragma once
/// \file
/// A scene: one network, its initial state and how long and how finely to simulate it. Loaded
/// from a JSON scene file by load_scene() (format: meshes/scene/README.md).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ressort/body_def.hpp"
#include "ressort/meshes/network.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort::scene {

/// One body of a scene. Its particles and springs are held once, by the scene: they are the
/// columns [first_particle, first_particle + particle_count) of Scene::initial and entries of
/// Scene::model, its springs the range [first_spring, first_spring + spring_count) of
/// Scene::model.springs (particle indices in the scene's numbering). body_def(scene, k) makes
/// the definition World::add_body takes. (A 256² cloth's springs are 8.3 MB: held in the body
/// and again in the joined model, they were a fifth of a run's memory.)
struct SceneBody {
  std::string name;  ///< its "name", or the scene's name for a scene of one body
  /// What the body holds of its definition itself, in local particle indices: pins, constant
  /// loads, viscous drag, gravitation, embedding, aerodynamics and collision settings, and the
  /// triangles of a body without a mesh (a mesh body's are mesh->triangles). Its positions,
  /// velocities, masses and springs are empty: they are the scene's (see above).
  BodyDef own;
  /// Its "mesh" section's network, or null: surface triangles, embedding, spring kinds, topology
  /// and import report. Its rest positions, masses and springs are moved into the scene (empty
  /// here); its springs are the body's, in the order of the network's kinds.
  std::shared_ptr<const meshes::Network> mesh;
  int first_particle = 0;        ///< index of its particle 0 in model / initial
  int particle_count = 0;        ///< its number of particles (≥ 1)
  std::size_t first_spring = 0;  ///< index of its first spring in model.springs
  std::size_t spring_count = 0;  ///< its number of springs

  /// Number of particles.
  int size() const { return particle_count; }
  /// The surface triangles over its surface vertices (BodyDef::triangles): the mesh's, or its own.
  const std::vector<std::array<int, 3>>& triangles() const {
    return mesh ? mesh->triangles : own.triangles;
  }
};

/// Everything needed to build a World and run it for a fixed time.
struct Scene {
  std::string name;              ///< the scene's "name", or the file stem when it has none
  Model model;                   ///< masses, pins, springs and force terms
  State initial;                 ///< positions (m) and velocities (m/s) at t = 0, 3×N
  WorldSettings settings;        ///< integrator, step dt (s), CG solver and blow-up guard
  double duration = 0.0;         ///< simulated time, s (> 0)
  double frame_rate = 0.0;       ///< output frames per simulated second, 1/s (> 0)
  std::filesystem::path source;  ///< the file the scene was loaded from, as given
  /// Every file the scene was made from: `source`, then the files of each "mesh" section in
  /// body order (paths as resolved), so that a checkpoint can tell when any of them changed.
  std::vector<std::filesystem::path> inputs;
  /// The network of the scene's "mesh" section (surface, embedding, spring kinds, import
  /// report), or null for a scene that lists its particles; the first mesh body's
  /// SceneBody::mesh.
  std::shared_ptr<const meshes::Network> mesh;
  /// The scene's bodies, at least one: the one body of a scene without a "bodies" list.
  /// `model` and `initial` are all of them concatenated (without the contacts between them:
  /// make_world() builds the world that has those).
  std::vector<SceneBody> bodies;

  /// Number of steps of settings.dt a run takes: round(duration / dt). A duration that is not a
  /// multiple of dt therefore ends at the nearest multiple (at most dt/2 away). load_scene()
  /// guarantees 1 ≤ step_count() ≤ 10¹².
  std::int64_t step_count() const { return std::llround(duration / settings.dt); }
};

/// The definition of body k of `scene` as World::add_body takes it: SceneBody::own with the
/// body's positions, velocities, masses and springs from the scene (local indices), and a mesh
/// body's triangles. A copy: a world of several bodies makes one for each add_body.
BodyDef body_def(const Scene& scene, std::size_t k);

}  // namespace ressort::scene
