#pragma once
/// \file
/// A scene: one network, its initial state and how long and how finely to simulate it. Loaded
/// from a JSON scene file by load_scene() (format: meshes/scene/README.md).

#include <cmath>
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

/// One body of a scene: its definition as World::add_body takes it (local particle indices,
/// surface, embedding, collision settings), and where its particles sit in Scene::model and
/// Scene::initial, which hold the bodies one after the other in file order.
struct SceneBody {
  std::string name;  ///< its "name", or the scene's name for a scene of one body
  BodyDef def;       ///< particles, springs, pins, loads, surface and collision, local indices
  /// Its "mesh" section's network, or null: surface, embedding, spring kinds and import
  /// report. Its model's springs are moved into `def` (the network is held once): they are
  /// def.springs, in the order of the network's kinds.
  std::shared_ptr<const meshes::Network> mesh;
  int first_particle = 0;  ///< index of its particle 0 in model / initial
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
  /// report), or null for a scene that lists its particles; its springs are the body's
  /// (SceneBody::mesh).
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

}  // namespace ressort::scene
