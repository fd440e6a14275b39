#include "ressort/scene/scene_world.hpp"

#include <algorithm>
#include <cassert>

#include "ressort/stability.hpp"

namespace ressort::scene {

bool bodies_collide(const Scene& scene) {
  return std::any_of(scene.bodies.begin(), scene.bodies.end(), [](const SceneBody& b) {
    return b.own.collision.with_bodies || b.own.collision.self;
  });
}

bool needs_body_world(const Scene& scene) {
  return scene.bodies.size() != 1 || bodies_collide(scene);
}

BodyDef body_def(const Scene& scene, std::size_t k) {
  const SceneBody& b = scene.bodies[k];
  BodyDef def = b.own;
  const int first = b.first_particle, n = b.size();
  def.positions = scene.initial.x.middleCols(first, n);
  def.velocities = scene.initial.v.middleCols(first, n);
  def.masses = scene.model.mass.segment(first, n);
  const auto springs = scene.model.springs.begin() + static_cast<std::ptrdiff_t>(b.first_spring);
  def.springs.assign(springs, springs + static_cast<std::ptrdiff_t>(b.spring_count));
  for (Spring& s : def.springs) {
    s.i -= first;
    s.j -= first;
  }
  if (b.mesh) def.triangles = b.mesh->triangles;
  return def;
}

World make_world(const Scene& scene, const WorldSettings& settings) {
  if (!needs_body_world(scene)) return World(scene.model, scene.initial, settings);
  World world(settings, scene.model.gravity);
  for (const Collider& c : scene.model.colliders) world.add_collider(c);
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) world.add_body(body_def(scene, k));
  return world;
}

World make_world(std::shared_ptr<const Scene> scene, const WorldSettings& settings) {
  if (needs_body_world(*scene)) return make_world(*scene, settings);
  // The aliasing constructor: a pointer to the scene's model that owns the scene.
  const std::shared_ptr<const Model> model(scene, &scene->model);
  return World(model, scene->initial, settings);
}

World make_world(const Scene& scene, const WorldSettings& settings, const State& start) {
  assert(start.x.cols() == scene.model.size() && start.v.cols() == scene.model.size());
  if (!needs_body_world(scene)) return World(scene.model, start, settings);
  World world(settings, scene.model.gravity);
  for (const Collider& c : scene.model.colliders) world.add_collider(c);
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    const SceneBody& b = scene.bodies[k];
    BodyDef def = body_def(scene, k);
    def.positions = start.x.middleCols(b.first_particle, b.size());
    def.velocities = start.v.middleCols(b.first_particle, b.size());
    world.add_body(def);
  }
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

const State& scene_state(const Scene& scene, const World& world, State& storage) {
  if (!needs_body_world(scene)) return world.state();
  storage = scene_state(scene, world);
  return storage;
}

void set_scene_state(const Scene& scene, World& world, const State& state) {
  if (!needs_body_world(scene)) {
    world.set_state(state);
    return;
  }
  const std::vector<BodyId> ids = world.bodies();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int first = scene.bodies[k].first_particle;
    const int n = scene.bodies[k].size();
    State b;
    b.x = state.x.middleCols(first, n);
    b.v = state.v.middleCols(first, n);
    b.t = state.t;
    b.step = state.step;
    world.set_state(ids[k], b);
  }
}

Energy scene_energy(const Scene& scene, const World& world) {
  if (!needs_body_world(scene)) return world.energy();
  Energy sum;
  for (const BodyId id : world.bodies()) {
    const Energy e = world.energy(id);
    sum.kinetic += e.kinetic;
    sum.gravity += e.gravity;
    sum.gravitation += e.gravitation;
    sum.elastic += e.elastic;
    sum.external += e.external;
  }
  return sum;
}

Residual scene_residual(const Scene& scene, const World& world) {
  if (!needs_body_world(scene)) return world.residual();
  Residual worst;
  for (const BodyId id : world.bodies()) {
    const Residual r = world.residual(id);
    worst.force = std::max(worst.force, r.force);
    worst.speed = std::max(worst.speed, r.speed);
  }
  return worst;
}

double scene_omega_max(const Scene& scene, const World& world) {
  if (!needs_body_world(scene)) return world.omega_max();
  double omega = 0.0;
  for (const BodyId id : world.bodies()) omega = std::max(omega, world.omega_max(id));
  return omega;
}

double scene_omega_max(const Scene& scene) {
  // As the world computes it: World::omega_max() of the one-body world (the scene's model at
  // its initial positions), or of each body added from its definition (to_model, as add_body).
  if (!needs_body_world(scene))
    return estimate_omega_max(scene.model, scene.initial.x).power_iteration;
  double omega = 0.0;
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) {
    const BodyDef def = body_def(scene, k);
    omega = std::max(omega, estimate_omega_max(to_model(def), def.positions).power_iteration);
  }
  return omega;
}

}  // namespace ressort::scene
