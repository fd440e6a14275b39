#include "ressort/scene/scene_world.hpp"

#include <cassert>

namespace ressort::scene {

bool needs_body_world(const Scene& scene) {
  if (scene.bodies.size() != 1) return true;
  const CollisionSettings& c = scene.bodies.front().def.collision;
  return c.with_bodies || c.self;
}

World make_world(const Scene& scene, const WorldSettings& settings) {
  if (!needs_body_world(scene)) return World(scene.model, scene.initial, settings);
  World world(settings, scene.model.gravity);
  for (const Collider& c : scene.model.colliders) world.add_collider(c);
  for (const SceneBody& b : scene.bodies) world.add_body(b.def);
  return world;
}

State scene_state(const Scene& scene, const World& world) {
  if (!needs_body_world(scene)) return world.state();
  State s;
  s.x.resize(3, scene.model.size());
  s.v.resize(3, scene.model.size());
  const std::vector<BodyId> ids = world.bodies();
  assert(ids.size() == scene.bodies.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const State& b = world.state(ids[k]);
    const int first = scene.bodies[k].first_particle;
    s.x.middleCols(first, b.x.cols()) = b.x;
    s.v.middleCols(first, b.v.cols()) = b.v;
  }
  s.t = world.time();
  s.step = world.step_count();
  return s;
}

void set_scene_state(const Scene& scene, World& world, const State& state) {
  if (!needs_body_world(scene)) {
    world.set_state(state);
    return;
  }
  const std::vector<BodyId> ids = world.bodies();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int first = scene.bodies[k].first_particle;
    const int n = scene.bodies[k].def.size();
    State b;
    b.x = state.x.middleCols(first, n);
    b.v = state.v.middleCols(first, n);
    b.t = state.t;
    b.step = state.step;
    world.set_state(ids[k], b);
  }
}

}  // namespace ressort::scene
