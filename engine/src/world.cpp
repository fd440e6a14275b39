#include "ressort/world.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "body.hpp"
#include "contacts/contact_solver.hpp"
#include "ressort/checkpoint.hpp"
#include "ressort/definition.hpp"
#include "ressort/stability.hpp"

namespace ressort {

using contacts::PlacedCollider;

namespace {

// Each world gets its own id so that a handle from another world is recognised (never 0, so a
// default-constructed handle is never valid).
std::uint16_t next_world_id() {
  static std::atomic<std::uint32_t> counter{0};
  return static_cast<std::uint16_t>(counter.fetch_add(1) % 65535u + 1u);
}

std::string handle_text(const char* kind, std::uint32_t index, std::uint16_t generation) {
  return std::string(kind) + " handle {index " + std::to_string(index) + ", generation " +
         std::to_string(generation) + "}";
}

// Self-collision keeps non-adjacent elements `thickness` apart: in a flat cloth, a vertex is
// about 0.7 of an edge from the nearest triangle it is not a corner of, so a thickness of half
// the shortest surface edge or more would push the cloth apart within itself.
void check_self_thickness(const Body& b) {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : b.edges.edges)
    shortest =
        std::min(shortest, (b.surface.at(b.state.x, e[0]) - b.surface.at(b.state.x, e[1])).norm());
  if (b.collision.thickness < 0.5 * shortest) return;
  char value[32], limit[32];
  std::snprintf(value, sizeof value, "%g", b.collision.thickness);
  std::snprintf(limit, sizeof limit, "%g", 0.5 * shortest);
  throw DefinitionError(
      "body definition",
      DefinitionIssue{"/collision/thickness",
                      std::string("must be below half the shortest surface edge (") + limit +
                          " m) for self-collision",
                      value, "a thinner collision thickness, or a finer mesh"});
}

// A frame of n·h is n steps even when frame_dt / h rounds just below n (1e-9 of a step).
constexpr double kStepSlack = 1e-9;

}  // namespace

struct World::Impl {
  struct BodySlot {
    std::unique_ptr<Body> body;
    std::uint16_t generation = 0;
  };
  struct ColliderSlot {
    std::uint16_t generation = 0;
    bool alive = false;
  };

  WorldSettings settings;
  std::optional<Eigen::Vector3d> gravity;
  std::optional<Wind> wind;
  std::uint16_t id = next_world_id();

  std::vector<BodySlot> bodies;  // stepped in slot order
  std::vector<std::uint32_t> free_bodies;
  std::vector<ColliderSlot> collider_slots;
  std::vector<PlacedCollider> colliders;   // the live ones, in the order they were added
  std::vector<std::uint32_t> collider_of;  // colliders[k] lives in slot collider_of[k]

  // Time: t = t_base + (step − step_base) h, so it does not drift over millions of steps.
  double t = 0.0, t_base = 0.0;
  std::int64_t step = 0, step_base = 0;
  double accumulator = 0.0;  // frame time not yet stepped, s

  StepStatus status;
  FrameReport frame;
  std::vector<BodyEvent> events;
  SolverStats solver_stats;
  std::optional<SurfaceHit> grab;
  collide::CollisionSolver collision_solver;
  std::vector<collide::CollisionBody> participants;
  CollisionStats collision_stats;
  std::vector<GuardVerdict> verdicts;  // of the last step, by body slot

  // --- handles ---
  Body& body(BodyId id) const {
    if (id.generation == 0)
      throw HandleError("null body handle (use the handle add_body returned)");
    if (id.world != this->id)
      throw HandleError(
          handle_text("body", id.index, id.generation) +
          " belongs to another world (use the handle this world's add_body returned)");
    if (id.index >= bodies.size() || bodies[id.index].generation != id.generation ||
        !bodies[id.index].body)
      throw HandleError(handle_text("body", id.index, id.generation) +
                        " is stale: that body was removed (use the handle add_body returned for "
                        "a body of this world)");
    return *bodies[id.index].body;
  }
  std::size_t collider(ColliderId id) const {
    if (id.generation == 0)
      throw HandleError("null collider handle (use the handle add_collider returned)");
    if (id.world != this->id)
      throw HandleError(handle_text("collider", id.index, id.generation) +
                        " belongs to another world (use the handle this world's add_collider "
                        "returned)");
    if (id.index >= collider_slots.size() || collider_slots[id.index].generation != id.generation ||
        !collider_slots[id.index].alive)
      throw HandleError(handle_text("collider", id.index, id.generation) +
                        " is stale: that collider was removed (use the handle add_collider "
                        "returned for a collider of this world)");
    for (std::size_t k = 0; k < collider_of.size(); ++k)
      if (collider_of[k] == id.index) return k;
    assert(false);
    return 0;
  }
  Body& only_body() const {
    Body* found = nullptr;
    int count = 0;
    for (const BodySlot& s : bodies)
      if (s.body) {
        found = s.body.get();
        ++count;
      }
    if (count != 1)
      throw std::logic_error(
          "this World call without a body handle needs exactly one body; the "
          "world has " +
          std::to_string(count) + " (pass the BodyId)");
    return *found;
  }
  BodyId id_of(std::size_t slot) const {
    return BodyId{static_cast<std::uint32_t>(slot), bodies[slot].generation, id};
  }
  template <class F>
  void each_body(F&& f) {
    for (BodySlot& s : bodies)
      if (s.body) f(*s.body);
  }

  BodyId insert(std::unique_ptr<Body> b) {
    std::uint32_t slot;
    if (!free_bodies.empty()) {
      slot = free_bodies.back();
      free_bodies.pop_back();
    } else {
      slot = static_cast<std::uint32_t>(bodies.size());
      bodies.emplace_back();
    }
    BodySlot& s = bodies[slot];
    s.generation = static_cast<std::uint16_t>(s.generation % 65535u + 1u);  // never 0
    b->loads.wind = wind;
    b->refresh();
    s.body = std::move(b);
    return id_of(slot);
  }

  ColliderId insert(const Collider& def, double t_ref) {
    std::uint32_t slot = 0;
    while (slot < collider_slots.size() && collider_slots[slot].alive) ++slot;
    if (slot == collider_slots.size()) collider_slots.emplace_back();
    ColliderSlot& s = collider_slots[slot];
    s.generation = static_cast<std::uint16_t>(s.generation % 65535u + 1u);
    s.alive = true;
    colliders.push_back(PlacedCollider::place(def, t_ref));
    collider_of.push_back(slot);
    return ColliderId{slot, s.generation, id};
  }

  // Every body restarts its multistep history and warm start (after a change that affects all).
  void restart_all() {
    each_body([](Body& b) { b.restart(); });
  }

  // --- stepping ---

  // One internal step of body b into b.next, with the supports' projection; the guard judges it
  // after the collisions (step_once).
  void integrate(Body& b, double h, std::int64_t next_step, double next_t) {
    const Dynamics& dyn = *b.dynamics;
    const std::int64_t evaluations_before = dyn.evaluations();
    Buffers& buf = b.buffers;
    State& next = b.next;
    buf.want_elastic = wants_energy();
    buf.prepare(settings.integrator);
    const contacts::StageSupports supports{b.model.get(), colliders};
    // The integrator, chosen once per step (never per spring).
    switch (settings.integrator) {
      case Integrator::explicit_euler:
        explicit_euler_step(dyn, buf, b.state, next, h);
        break;
      case Integrator::semi_implicit_euler:
        semi_implicit_euler_step(dyn, buf, b.state, next, h);
        break;
      case Integrator::stormer_verlet:
        stormer_verlet_step(dyn, buf, b.state, next, h, supports);
        break;
      case Integrator::leapfrog:
        leapfrog_step(dyn, buf, b.state, next, h, supports);
        break;
      case Integrator::taylor2:
        taylor2_step(dyn, buf, b.state, next, h);
        break;
      case Integrator::midpoint:
        midpoint_step(dyn, buf, b.state, next, h, supports);
        break;
      case Integrator::heun:
        heun_step(dyn, buf, b.state, next, h, supports);
        break;
      case Integrator::rk4:
        rk4_step(dyn, buf, b.state, next, h, supports);
        break;
      case Integrator::implicit_euler:
        if (!b.implicit) b.implicit = std::make_unique<ImplicitEuler>(dyn);
        b.implicit->step(b.state, next, h, settings.solver, solver_stats);
        break;
      case Integrator::fast_mass_spring:
        if (!b.fast) b.fast = std::make_unique<FastMassSpring>(dyn);
        b.fast->step(buf, b.state, next, h, settings.solver.local_global_iterations, solver_stats,
                     supports);
        break;
    }
    next.step = next_step;
    next.t = next_t;

    // Driven pins follow their prescribed motion exactly, whatever the integrator did with their
    // (zero) acceleration; Störmer–Verlet's and leapfrog's history follow them too.
    for (const DrivenPin& p : b.driven) {
      next.x.col(p.particle) = p.position + (next_t - p.t_ref) * p.velocity;
      next.v.col(p.particle) = p.velocity;
      if (settings.integrator == Integrator::stormer_verlet && buf.history_valid)
        buf.history.col(p.particle) = next.x.col(p.particle) - b.state.x.col(p.particle);
      if (settings.integrator == Integrator::leapfrog && buf.history_valid)
        buf.history.col(p.particle) = p.velocity;
    }

    // Supports: a projection of the predicted state (contacts/contact_solver.hpp). It changes the
    // state behind the back of Störmer–Verlet and leapfrog, which then restart from [x, v].
    b.contacts = 0;
    // Implicit Euler keeps this step's contacts for its constrained solve (implicit_supports.cpp).
    std::vector<contacts::SupportContact>* records = nullptr;
    if (b.implicit) {
      b.implicit->support_contacts().clear();
      if (settings.integrator == Integrator::implicit_euler)
        records = &b.implicit->support_contacts();
    }
    if (!colliders.empty()) {
      b.contacts =
          contacts::resolve_contacts(*b.model, colliders, b.state, next, h, b.touched, records);
      // Fast mass-spring's held particles rest on their support with no velocity left for the
      // projection to take: they touch it all the same (their reaction is in contact_forces()).
      if (settings.integrator == Integrator::fast_mass_spring) {
        for (const FastMassSpring::SupportReaction& r : b.fast->support_reactions()) {
          char& touched = b.touched[static_cast<std::size_t>(r.particle)];
          if (r.reaction.isZero() || touched) continue;
          touched = 1;
          ++b.contacts;
        }
      }
      if (b.contacts > 0) buf.history_valid = false;
    }
    b.step_evaluations += dyn.evaluations() - evaluations_before;
  }

  // Contact between bodies and within bodies (collide/collision_solver.hpp), over the bodies
  // that have it on. A body it moved gets collided_any, and its multistep history restarts
  // (the step changed behind the back of Störmer–Verlet and leapfrog, as with the supports).
  // `again`: a second projection of the same step (implicit Euler's, after its constrained
  // solve), which keeps the particles the first one moved marked: they were held where it put
  // them, and their contact forces are over the whole step.
  void collide(double h, bool again = false) {
    participants.clear();
    int with_bodies = 0;
    bool self = false;
    each_body([&](Body& b) {
      b.collided_any = false;
      if (!b.collides()) return;
      if (!again) std::fill(b.collided.begin(), b.collided.end(), 0);
      with_bodies += b.collision.with_bodies;
      self = self || b.collision.self;
      participants.push_back(participant(b));
    });
    if (!self && with_bodies < 2) return;
    collision_stats += collision_solver.solve(participants, h, again);
    each_body([](Body& b) {
      if (!b.collides()) return;
      b.collided_any = std::find(b.collided.begin(), b.collided.end(), 1) != b.collided.end();
      if (b.collided_any) b.buffers.history_valid = false;
    });
  }

  // Body b as the collision solver sees it (its step's start and predicted states).
  static collide::CollisionBody participant(Body& b) {
    return {b.model.get(), &b.surface, &b.edges, &b.collision, &b.state, &b.next, &b.collided};
  }

  // The collision part of a checkpoint: the solver's carried state, its last bodies as
  // positions among the live ones (bodies() order, that of Checkpoint::bodies).
  CollisionCheckpoint collision_checkpoint() const {
    CollisionCheckpoint c;
    c.stats = collision_stats;
    collision_solver.save(c);
    for (const collide::CollisionBody& p : collision_solver.last_bodies()) {
      int position = 0;
      bool found = false;
      for (const BodySlot& s : bodies) {
        if (!s.body) continue;
        if (&s.body->surface == p.surface) {
          found = true;
          break;
        }
        ++position;
      }
      // Removed since: the next solve's bodies differ, so it finds new candidates with fresh
      // caches, as a restored solver without candidates does.
      if (!found) {
        c.bodies.clear();
        c.candidates_valid = false;
        c.loose_boxes.clear();
        c.vertex_triangle.clear();
        c.edge_edge.clear();
        return c;
      }
      c.bodies.push_back(position);
    }
    return c;
  }

  // Implicit Euler re-solves with the supports as constraints (stick or slide decided on the
  // constrained solve, implicit_supports.cpp) and the particles a collision moved held where
  // they were put, then the collisions project once more: the re-solve moves the free particles.
  void implicit_constrained_solve(double h) {
    bool resolved = false;
    each_body([&](Body& b) {
      const bool collided = b.collided_any;
      if (b.contacts == 0 && !collided) return;
      b.contacts =
          b.implicit->solve_with_supports(collided ? &b.collided : nullptr, b.state, b.next, h,
                                          b.touched, settings.solver, solver_stats);
      if (collided) {
        for (std::size_t i = 0; i < b.touched.size(); ++i)
          b.collided[i] = b.collided[i] || b.touched[i];
      }
      resolved = resolved || collided;
    });
    if (resolved) collide(h, /*again=*/true);
  }

  StepStatus diagnosis(const Body& b, const GuardVerdict& v, double h) const {
    StepStatus s;
    s.outcome = v.outcome;
    s.step = b.next.step;
    s.t = b.next.t;
    s.integrator = settings.integrator;
    s.dt = h;
    s.particle = v.particle;
    s.max_coordinate = settings.guard.max_coordinate;
    s.energy = v.energy;
    s.initial_energy = b.guard.reference_energy();
    s.omega_max = omega_of(b);
    // The advice includes the damping (engine/README.md §6.1), once per body and integrator.
    auto [it, added] = b.stable_dt.try_emplace(settings.integrator);
    if (added)
      it->second = damped_stable_step(*b.model, b.initial_x, settings.integrator, s.omega_max);
    s.stable_dt = it->second;
    return s;
  }
  double omega_of(const Body& b) const {
    if (b.omega_max < 0.0) b.omega_max = estimate_omega_max(*b.model, b.initial_x).power_iteration;
    return b.omega_max;
  }

  // Rebases the energy reference of bodies that inputs did work on (engine/README.md,
  // "Blow-up guard"): the check then measures growth since the last input, not since t = 0.
  void rebase_guards() {
    each_body([](Body& b) {
      if (b.rebase_guard || b.working_inputs()) {
        b.guard.rebase(*b.model, b.state, b.input_load());
        b.rebase_guard = false;
      }
    });
  }

  bool wants_energy() const { return settings.guard.enabled && settings.guard.energy_factor > 0.0; }

  // The step's last force pass (engine/README.md §16), once b.next is final (after supports,
  // collisions and implicit Euler's re-solve): the schemes that start from a(x, v) evaluate it
  // here at b.next, with the springs' elastic energy for the guard from the same lengths, and the
  // next step reuses it as its first stage if this one is accepted (first same as last).
  // Störmer–Verlet and leapfrog evaluated a at next.x inside the step: its energy holds unless a
  // support, a collision or a driven pin moved a particle since. Implicit Euler, and those moved
  // states, leave the energy to the guard's own pass over the springs.
  std::optional<double> finish_step(Body& b) {
    Buffers& buf = b.buffers;
    buf.start_valid = false;
    const bool energy = wants_energy();
    switch (settings.integrator) {
      case Integrator::implicit_euler:
        return std::nullopt;
      case Integrator::stormer_verlet:
      case Integrator::leapfrog: {
        const bool moved = b.contacts > 0 || b.collided_any || !b.driven.empty();
        if (energy && !moved) return buf.elastic;
        return std::nullopt;
      }
      default: {
        const Dynamics& dyn = *b.dynamics;
        const std::int64_t before = dyn.evaluations();
        double elastic = 0.0;
        dyn.acceleration(b.next.x, b.next.v, buf.a, energy ? &elastic : nullptr);
        b.step_evaluations += dyn.evaluations() - before;
        buf.start_generation = dyn.generation();
        if (energy) return elastic;
        return std::nullopt;
      }
    }
  }

  // The guard's verdict on every body's step, into verdicts[slot]. Bodies that collide with each
  // other exchange energy (a cloth hit by a jelly gains what the jelly loses), so their energy
  // check is on their sum: refused when Σ E − Σ E_ref > (f − 1) Σ E_scale. That sum passes
  // whenever each body passes, and fails only if some body fails alone, which keeps its verdict.
  void judge_bodies() {
    verdicts.assign(bodies.size(), GuardVerdict{});
    double energy = 0.0, reference = 0.0, scale = 0.0;
    for (std::size_t slot = 0; slot < bodies.size(); ++slot) {
      Body* b = bodies[slot].body.get();
      if (!b) continue;
      verdicts[slot] = b->guard.check(*b->model, b->next, finish_step(*b), b->dynamics->threads());
      if (!b->collision.with_bodies) continue;
      energy += verdicts[slot].energy;
      reference += b->guard.reference_energy();
      scale += b->guard.energy_scale();
    }
    const double factor = settings.guard.energy_factor;
    if (factor > 0.0 && std::isfinite(energy) && energy - reference <= (factor - 1.0) * scale) {
      for (std::size_t slot = 0; slot < bodies.size(); ++slot) {
        Body* b = bodies[slot].body.get();
        if (b && b->collision.with_bodies && verdicts[slot].outcome == StepOutcome::energy_growth)
          verdicts[slot].outcome = StepOutcome::ok;
      }
    }
  }

  // One internal step of every body. Returns false if the world refused it.
  bool step_once() {
    if (!status.ok()) return false;
    const double h = settings.dt;
    const std::int64_t next_step = step + 1;
    const double next_t = t_base + static_cast<double>(next_step - step_base) * h;
    bool refused = false;
    each_body([&](Body& b) { integrate(b, h, next_step, next_t); });
    collide(h);
    if (settings.integrator == Integrator::implicit_euler) implicit_constrained_solve(h);
    judge_bodies();
    for (std::size_t slot = 0; slot < bodies.size(); ++slot) {
      Body* b = bodies[slot].body.get();
      if (!b) continue;
      const GuardVerdict& v = verdicts[slot];
      if (v.ok()) continue;
      BodyEvent e{id_of(slot), diagnosis(*b, v, h), settings.policy == BlowUpPolicy::reset_body};
      events.push_back(e);
      if (!e.reset) {
        if (!refused) status = e.status;
        refused = true;
        continue;
      }
      // Reset: back to the last good state at rest (pins keep their drive), then it takes no
      // part in this step's swap below.
      b->next = b->state;
      b->next.v.setZero();
      for (const DrivenPin& p : b->driven) b->next.v.col(p.particle) = p.velocity;
    }
    if (refused) return false;
    const bool first_same_as_last = settings.integrator != Integrator::implicit_euler &&
                                    settings.integrator != Integrator::stormer_verlet &&
                                    settings.integrator != Integrator::leapfrog;
    each_body([&](Body& b) {
      std::swap(b.state, b.next);
      b.buffers.start_valid = first_same_as_last;
      b.state.step = next_step;
      b.state.t = next_t;
      b.has_previous = true;
      b.reaction_valid = false;
    });
    // A reset body was stepped "to" its last good state: its previous state is that state too,
    // its history restarts and its energy is the new reference.
    for (const BodyEvent& e : events) {
      if (!e.reset || e.status.step != next_step) continue;
      Body& b = body(e.body);
      b.next = b.state;
      b.restart();
      b.guard.rebase(*b.model, b.state, b.input_load());
    }
    step = next_step;
    t = next_t;
    return true;
  }

  void clear_one_shots() {
    each_body([](Body& b) {
      if (b.loads.one_shot.cols() == 0) return;
      b.loads.one_shot.resize(3, 0);
      b.dynamics->refresh();
    });
  }

  void set_time(double time, std::int64_t steps) {
    t = t_base = time;
    step = step_base = steps;
  }
};

// --- construction -----------------------------------------------------------------------------

World::World(WorldSettings settings, std::optional<Eigen::Vector3d> gravity)
    : impl_(std::make_unique<Impl>()) {
  if (auto bad = check_settings(settings)) throw DefinitionError("world settings", *bad);
  impl_->settings = settings;
  impl_->gravity = gravity;
}

World::World(Model model, State initial, WorldSettings settings)
    : World(std::make_shared<const Model>(std::move(model)), std::move(initial), settings) {}

World::World(std::shared_ptr<const Model> model, State initial, WorldSettings settings)
    : impl_(std::make_unique<Impl>()) {
  assert(initial.x.cols() == model->size() && initial.v.cols() == model->size());
  assert(settings.dt > 0.0 && settings.threads >= 1);
  impl_->settings = settings;
  impl_->gravity = model->gravity;
  impl_->set_time(initial.t, initial.step);
  // The model's colliders keep their t = 0 placement: shape translated by velocity · t.
  for (const Collider& c : model->colliders) impl_->insert(c, 0.0);
  SurfaceMap none;
  impl_->insert(std::make_unique<Body>(std::move(model), std::move(initial), std::move(none),
                                       settings.guard, settings.threads));
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

BodyId World::add_body(const BodyDef& def) {
  if (auto bad = check_body(def)) throw DefinitionError("body definition", *bad);
  auto model = std::make_shared<Model>(to_model(def));
  model->gravity = impl_->gravity;
  State s = initial_state(def);
  s.t = impl_->t;
  s.step = impl_->step;
  auto body = std::make_unique<Body>(model, std::move(s),
                                     SurfaceMap(def.triangles, def.embedding, def.size()),
                                     impl_->settings.guard, impl_->settings.threads);
  body->owned = model;
  body->loads.aerodynamics = def.aerodynamics;
  body->collision = def.collision;
  if (body->collides()) {
    body->edges = collide::SurfaceEdges::of(def.triangles);
    body->collided.assign(static_cast<std::size_t>(def.size()), 0);
    if (def.collision.self) check_self_thickness(*body);
  }
  return impl_->insert(std::move(body));
}

void World::remove_body(BodyId id) {
  impl_->body(id);  // checks the handle
  if (impl_->grab && impl_->grab->body == id) impl_->grab.reset();
  impl_->bodies[id.index].body.reset();
  impl_->free_bodies.push_back(id.index);
}

bool World::contains(BodyId id) const {
  return id.generation != 0 && id.world == impl_->id && id.index < impl_->bodies.size() &&
         impl_->bodies[id.index].generation == id.generation && impl_->bodies[id.index].body;
}

std::vector<BodyId> World::bodies() const {
  std::vector<BodyId> ids;
  for (std::size_t s = 0; s < impl_->bodies.size(); ++s)
    if (impl_->bodies[s].body) ids.push_back(impl_->id_of(s));
  return ids;
}

ColliderId World::add_collider(const ColliderDef& def) {
  if (auto bad = check_collider(def)) throw DefinitionError("collider definition", *bad);
  impl_->each_body([](Body& b) { b.rebase_guard = true; });
  return impl_->insert(def, impl_->t);
}

void World::remove_collider(ColliderId id) {
  const std::size_t k = impl_->collider(id);
  impl_->colliders.erase(impl_->colliders.begin() + static_cast<std::ptrdiff_t>(k));
  impl_->collider_of.erase(impl_->collider_of.begin() + static_cast<std::ptrdiff_t>(k));
  impl_->collider_slots[id.index].alive = false;
}

bool World::contains(ColliderId id) const {
  return id.generation != 0 && id.world == impl_->id && id.index < impl_->collider_slots.size() &&
         impl_->collider_slots[id.index].generation == id.generation &&
         impl_->collider_slots[id.index].alive;
}

// --- stepping ---------------------------------------------------------------------------------

const StepStatus& World::step() {
  impl_->events.clear();
  impl_->rebase_guards();
  impl_->step_once();
  impl_->clear_one_shots();
  return impl_->status;
}

const FrameReport& World::step(double frame_dt) {
  Impl& w = *impl_;
  w.events.clear();
  w.frame = FrameReport{};
  if (!(frame_dt >= 0.0) || !std::isfinite(frame_dt)) frame_dt = 0.0;  // never a NaN clock
  const double h = w.settings.dt;
  w.accumulator += frame_dt;
  // Substeps that fit (up to kStepSlack of round-off), capped; beyond the cap the time is
  // dropped, so a slow frame never asks for more work the next time (no spiral of death).
  auto n = static_cast<std::int64_t>(std::floor(w.accumulator / h + kStepSlack));
  w.accumulator = std::max(0.0, w.accumulator - static_cast<double>(n) * h);
  if (n > w.settings.max_substeps) {
    w.frame.dropped_time = static_cast<double>(n - w.settings.max_substeps) * h;
    n = w.settings.max_substeps;
  }
  w.rebase_guards();
  for (std::int64_t k = 0; k < n; ++k) {
    if (!w.step_once()) {
      w.frame.refused = true;
      w.accumulator = 0.0;
      break;
    }
    ++w.frame.substeps;
  }
  w.clear_one_shots();
  return w.frame;
}

double World::interpolation_alpha() const {
  return std::clamp(impl_->accumulator / impl_->settings.dt, 0.0, 1.0 - 1e-16);
}
std::span<const BodyEvent> World::events() const { return impl_->events; }
const StepStatus& World::status() const { return impl_->status; }
double World::time() const { return impl_->t; }
std::int64_t World::step_count() const { return impl_->step; }

// --- inputs -----------------------------------------------------------------------------------

namespace {
void check_particle(const Body& b, int particle) {
  if (particle < 0 || particle >= b.model->size())
    throw std::out_of_range("particle " + std::to_string(particle) +
                            " is not in the body (it has " + std::to_string(b.model->size()) +
                            " particles)");
}
void check_triangle(const Body& b, int triangle) {
  if (triangle < 0 || static_cast<std::size_t>(triangle) >= b.surface.triangles.size())
    throw std::out_of_range("triangle " + std::to_string(triangle) +
                            " is not in the body's surface (it has " +
                            std::to_string(b.surface.triangles.size()) + " triangles)");
}
void check_finite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " must be finite");
}
void check_value(double x, bool ok, const char* what) {
  if (!std::isfinite(x) || !ok) throw std::invalid_argument(std::string(what));
}
}  // namespace

void World::apply_force(BodyId id, int particle, const Eigen::Vector3d& force) {
  Body& b = impl_->body(id);
  check_particle(b, particle);
  check_finite(force, "a force");
  if (b.loads.one_shot.cols() == 0) b.loads.one_shot = Eigen::Matrix3Xd::Zero(3, b.model->size());
  b.loads.one_shot.col(particle) += force;
  b.dynamics->refresh();
  b.rebase_guard = true;
}

void World::set_force(BodyId id, int particle, const Eigen::Vector3d& force) {
  Body& b = impl_->body(id);
  check_particle(b, particle);
  check_finite(force, "a force");
  if (b.loads.persistent.cols() == 0)
    b.loads.persistent = Eigen::Matrix3Xd::Zero(3, b.model->size());
  b.loads.persistent.col(particle) = force;
  b.dynamics->refresh();
  b.rebase_guard = true;
}

void World::clear_forces(BodyId id) {
  Body& b = impl_->body(id);
  b.loads.persistent.resize(3, 0);
  b.loads.one_shot.resize(3, 0);
  b.dynamics->refresh();
}

void World::apply_impulse(BodyId id, int triangle, const Eigen::Vector3d& w,
                          const Eigen::Vector3d& impulse) {
  Body& b = impl_->body(id);
  check_triangle(b, triangle);
  check_finite(impulse, "an impulse");
  check_finite(w, "barycentric weights");
  const auto& t = b.surface.triangles[static_cast<std::size_t>(triangle)];
  const Eigen::VectorXd& inv_mass = b.dynamics->inverse_mass();
  for (int c = 0; c < 3; ++c) {
    b.surface.for_each(t[static_cast<std::size_t>(c)], [&](int p, double weight) {
      b.state.v.col(p) += (w[c] * weight * inv_mass[p]) * impulse;
    });
  }
  b.restart();  // the velocity changed behind the multistep schemes' back
  b.has_previous = false;
  b.rebase_guard = true;
}

void World::drive_pin(BodyId id, int particle, const Eigen::Vector3d& position,
                      const Eigen::Vector3d& velocity) {
  Body& b = impl_->body(id);
  check_particle(b, particle);
  check_finite(position, "a pin position");
  check_finite(velocity, "a pin velocity");
  if (!b.model->is_pinned(particle))
    throw std::invalid_argument("particle " + std::to_string(particle) +
                                " is not pinned (list it in BodyDef::pins to drive it)");
  DrivenPin* pin = nullptr;
  for (DrivenPin& p : b.driven)
    if (p.particle == particle) pin = &p;
  if (!pin) pin = &b.driven.emplace_back();
  *pin = DrivenPin{particle, position, velocity, impl_->t};
  b.state.x.col(particle) = position;
  b.state.v.col(particle) = velocity;
  b.buffers.start_valid = false;  // its springs pull differently now
  b.rebase_guard = true;
}

namespace {
// Möller & Trumbore 1997, "Fast, minimum storage ray-triangle intersection": the ray parameter s
// and the barycentric weights (1 − u − w, u, w) of the hit, if any (both sides count).
std::optional<std::pair<double, Eigen::Vector3d>> ray_triangle(const Ray& r,
                                                               const Eigen::Vector3d& a,
                                                               const Eigen::Vector3d& b,
                                                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = r.direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) <= 1e-300) return {};  // parallel or degenerate
  const double inv = 1.0 / det;
  const Eigen::Vector3d q = r.origin - a;
  const double u = q.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return {};
  const Eigen::Vector3d qe = q.cross(e1);
  const double w = r.direction.dot(qe) * inv;
  if (w < 0.0 || u + w > 1.0) return {};
  const double s = e2.dot(qe) * inv;
  if (s < 0.0) return {};
  return std::pair{s, Eigen::Vector3d(1.0 - u - w, u, w)};
}
}  // namespace

std::optional<SurfaceHit> World::raycast(const Ray& ray) const {
  std::optional<SurfaceHit> best;
  if (!ray.origin.allFinite() || !ray.direction.allFinite() || ray.direction.norm() == 0.0)
    return best;
  for (std::size_t slot = 0; slot < impl_->bodies.size(); ++slot) {
    const Body* b = impl_->bodies[slot].body.get();
    if (!b) continue;
    const SurfaceMap& s = b->surface;
    for (std::size_t k = 0; k < s.triangles.size(); ++k) {
      const auto& t = s.triangles[k];
      const Eigen::Vector3d a = s.at(b->state.x, t[0]), bb = s.at(b->state.x, t[1]),
                            c = s.at(b->state.x, t[2]);
      const auto hit = ray_triangle(ray, a, bb, c);
      if (!hit || (best && hit->first * ray.direction.norm() >= best->distance)) continue;
      SurfaceHit h;
      h.body = impl_->id_of(slot);
      h.triangle = static_cast<int>(k);
      h.barycentric = hit->second;
      h.point = ray.origin + hit->first * ray.direction;
      h.distance = hit->first * ray.direction.norm();
      best = h;
    }
  }
  return best;
}

std::optional<SurfaceHit> World::grab(const Ray& ray, double stiffness, double damping) {
  check_value(stiffness, stiffness > 0.0, "the grab stiffness must be > 0 N/m");
  check_value(damping, damping >= 0.0, "the grab damping must be >= 0 N·s/m");
  release();
  std::optional<SurfaceHit> hit = raycast(ray);
  if (!hit) return hit;
  Body& b = impl_->body(hit->body);
  GrabSpring g;
  g.corners = b.surface.triangles[static_cast<std::size_t>(hit->triangle)];
  g.weights = hit->barycentric;
  g.stiffness = stiffness;
  g.damping = damping;
  g.target = hit->point;
  b.loads.grab = g;
  b.refresh();
  impl_->grab = hit;
  return hit;
}

void World::move_grab(const Eigen::Vector3d& target) {
  check_finite(target, "the grab target");
  if (!impl_->grab) return;
  Body& b = impl_->body(impl_->grab->body);
  b.loads.grab->target = target;
  b.restart();
}

void World::release() {
  if (!impl_->grab) return;
  Body& b = impl_->body(impl_->grab->body);
  b.loads.grab.reset();
  b.refresh();
  impl_->grab.reset();
}

std::optional<SurfaceHit> World::grabbed() const { return impl_->grab; }

void World::set_wind(std::optional<Wind> wind) {
  if (wind) {
    check_finite(wind->velocity, "the wind velocity");
    check_value(wind->density, wind->density >= 0.0, "the air density must be >= 0 kg/m³");
  }
  impl_->wind = wind;
  impl_->each_body([&](Body& b) {
    b.loads.wind = b.surface.triangles.empty() ? std::nullopt : wind;
    b.refresh();
  });
}

void World::set_collider_pose(ColliderId id, const Eigen::Vector3d& translation,
                              const Eigen::Matrix3d& rotation, const Eigen::Vector3d& velocity) {
  const std::size_t k = impl_->collider(id);
  check_finite(translation, "a collider translation");
  check_finite(velocity, "a collider velocity");
  if (!rotation.allFinite() ||
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
          1e-9 ||
      rotation.determinant() < 0.0)
    throw std::invalid_argument("a collider rotation must be orthonormal with determinant +1");
  PlacedCollider& c = impl_->colliders[k];
  c.rotation = rotation;
  c.rotated = rotation != Eigen::Matrix3d::Identity();
  c.translation = translation;
  c.velocity = velocity;
  c.t_ref = impl_->t;
  impl_->each_body([](Body& b) {
    b.restart();
    b.rebase_guard = true;
  });
}

// --- runtime changes --------------------------------------------------------------------------

void World::set_integrator(Integrator integrator) {
  impl_->settings.integrator = integrator;
  impl_->restart_all();
}

void World::set_dt(double dt) {
  check_value(dt, dt > 0.0, "the step dt must be > 0 s");
  impl_->settings.dt = dt;
  impl_->t_base = impl_->t;
  impl_->step_base = impl_->step;
  impl_->accumulator = 0.0;
  impl_->restart_all();
}

void World::set_max_substeps(int max_substeps) {
  if (max_substeps < 1) throw std::invalid_argument("max_substeps must be >= 1");
  impl_->settings.max_substeps = max_substeps;
}

void World::set_policy(BlowUpPolicy policy) { impl_->settings.policy = policy; }

void World::set_gravity(std::optional<Eigen::Vector3d> gravity) {
  if (gravity) check_finite(*gravity, "gravity");
  impl_->gravity = gravity;
  impl_->each_body([&](Body& b) {
    b.own_model().gravity = gravity;
    b.refresh();
    b.rebase_guard = true;
  });
}

namespace {
void remember_definition(Body& b) {
  if (!b.stiffness0.empty() || b.model->springs.empty()) return;
  for (const Spring& s : b.model->springs) {
    b.stiffness0.push_back(s.stiffness);
    b.damping0.push_back(s.damping);
  }
}
void check_spring(const Body& b, int spring) {
  if (spring < 0 || static_cast<std::size_t>(spring) >= b.model->springs.size())
    throw std::out_of_range("spring " + std::to_string(spring) + " is not in the body (it has " +
                            std::to_string(b.model->springs.size()) + " springs)");
}
}  // namespace

void World::set_stiffness_scale(BodyId id, double factor) {
  check_value(factor, factor > 0.0, "a stiffness scale must be > 0");
  Body& b = impl_->body(id);
  remember_definition(b);
  Model& m = b.own_model();
  for (std::size_t k = 0; k < m.springs.size(); ++k)
    m.springs[k].stiffness = factor * b.stiffness0[k];
  b.refresh();
  b.rebase_guard = true;
}

void World::set_spring_stiffness(BodyId id, int spring, double stiffness) {
  check_value(stiffness, stiffness > 0.0, "a spring stiffness must be > 0 N/m");
  Body& b = impl_->body(id);
  check_spring(b, spring);
  remember_definition(b);
  b.own_model().springs[static_cast<std::size_t>(spring)].stiffness = stiffness;
  b.refresh();
  b.rebase_guard = true;
}

void World::set_damping_scale(BodyId id, double factor) {
  check_value(factor, factor >= 0.0, "a damping scale must be >= 0");
  Body& b = impl_->body(id);
  remember_definition(b);
  Model& m = b.own_model();
  for (std::size_t k = 0; k < m.springs.size(); ++k) m.springs[k].damping = factor * b.damping0[k];
  b.refresh();
}

void World::set_spring_damping(BodyId id, int spring, double damping) {
  check_value(damping, damping >= 0.0, "a spring damping must be >= 0 N·s/m");
  Body& b = impl_->body(id);
  check_spring(b, spring);
  remember_definition(b);
  b.own_model().springs[static_cast<std::size_t>(spring)].damping = damping;
  b.refresh();
}

void World::set_drag(BodyId id, double drag) {
  check_value(drag, drag >= 0.0, "a viscous drag must be >= 0 N·s/m");
  Body& b = impl_->body(id);
  b.own_model().viscous_drag = drag;
  b.refresh();
}

// --- reading ----------------------------------------------------------------------------------

const WorldSettings& World::settings() const { return impl_->settings; }
std::optional<Eigen::Vector3d> World::gravity() const { return impl_->gravity; }
const State& World::state(BodyId id) const { return impl_->body(id).state; }

void World::set_state(BodyId id, State s) {
  Body& b = impl_->body(id);
  assert(s.x.cols() == b.model->size() && s.v.cols() == b.model->size());
  if (impl_->bodies.size() - impl_->free_bodies.size() == 1) {
    // A study restarting at a time of its choosing. A state on the world's time grid keeps the
    // grid, so its later times (and moving colliders) round exactly as in the world it came from.
    const double on_grid =
        impl_->t_base + static_cast<double>(s.step - impl_->step_base) * impl_->settings.dt;
    if (on_grid == s.t) {
      impl_->t = s.t;
      impl_->step = s.step;
    } else {
      impl_->set_time(s.t, s.step);
    }
    impl_->accumulator = 0.0;
  } else {
    s.t = impl_->t;
    s.step = impl_->step;
  }
  for (int i = 0; i < b.model->size(); ++i)
    if (b.model->is_pinned(i)) s.v.col(i).setZero();
  for (const DrivenPin& p : b.driven) {
    s.x.col(p.particle) = p.position + (s.t - p.t_ref) * p.velocity;
    s.v.col(p.particle) = p.velocity;
  }
  b.state = std::move(s);
  b.has_previous = false;
  b.reaction_valid = false;
  if (!impl_->status.ok()) {
    impl_->status = StepStatus{};
    impl_->restart_all();  // a refused step may have advanced other bodies' histories
  }
  b.restart();
}

const Model& World::model(BodyId id) const { return *impl_->body(id).model; }
Energy World::energy(BodyId id) const {
  const Body& b = impl_->body(id);
  return compute_energy(*b.model, b.state);
}

// The support force is what the applied forces do not explain of the motion over the step:
// R_i = m_i (v_i(t+h) − v_i(t))/h − F_i(x(t), v(t)) on the particles that touched a collider or
// that a collision with a body (or the body itself) moved: there R_i is the contact impulse over
// the step. At rest it is exactly −F_i (course: P + R = 0), whatever the integrator, explicit or
// implicit.
namespace {
// True if the body's last step had a contact with a collider or a collision (its contact
// reaction can be non-zero).
bool touches_something(const Body& b) {
  return b.has_previous && (b.contacts > 0 || b.collided_any);
}
}  // namespace

const Eigen::Matrix3Xd& World::contact_forces(BodyId id) const {
  const Body& b = impl_->body(id);
  if (b.reaction_valid) return b.reaction;
  b.reaction.setZero(3, b.model->size());  // sized on first use: most runs never ask
  if (touches_something(b)) {
    const State& before = b.next;
    b.dynamics->forces(before.x, before.v, b.scratch);
    const double h = b.state.t - before.t;
    for (int i = 0; i < b.model->size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!b.touched[k] && !(b.collided_any && b.collided[k])) continue;
      b.reaction.col(i) =
          b.model->mass[i] * (b.state.v.col(i) - before.v.col(i)) / h - b.scratch.col(i);
    }
  }
  b.reaction_valid = true;
  return b.reaction;
}

int World::contact_count(BodyId id) const { return impl_->body(id).contacts; }

Residual World::residual(BodyId id) const {
  const Body& b = impl_->body(id);
  const Model& model = *b.model;
  // Without contact the reaction is zero: not asked for, so a body that touches nothing never
  // holds its array (a 256² cloth's 1.6 MB).
  const Eigen::Matrix3Xd* reaction = touches_something(b) ? &contact_forces(id) : nullptr;
  b.dynamics->forces(b.state.x, b.state.v, b.scratch);
  const double g = model.gravity && model.gravity->norm() > 0.0 ? model.gravity->norm() : 9.81;
  Residual r;
  for (int i = 0; i < model.size(); ++i) {
    if (model.is_pinned(i)) continue;
    const double net =
        reaction ? (b.scratch.col(i) + reaction->col(i)).norm() : b.scratch.col(i).norm();
    r.force = std::max(r.force, net / (model.mass[i] * g));
    r.speed = std::max(r.speed, b.state.v.col(i).norm() / g);
  }
  return r;
}

double World::omega_max(BodyId id) const { return impl_->omega_of(impl_->body(id)); }

const std::vector<std::array<int, 3>>& World::triangles(BodyId id) const {
  return impl_->body(id).surface.triangles;
}
int World::surface_vertex_count(BodyId id) const { return impl_->body(id).surface.vertices; }

namespace {
// Position of surface vertex s of body b, interpolated between the state before the last step
// (b.next after an accepted step) and the current one.
Eigen::Vector3d surface_point(const Body& b, int s, double alpha, bool blend) {
  const Eigen::Vector3d now = b.surface.at(b.state.x, s);
  if (!blend) return now;
  return (1.0 - alpha) * b.surface.at(b.next.x, s) + alpha * now;
}
void check_buffer(const Body& b, std::span<float> out) {
  if (out.size() < 3 * static_cast<std::size_t>(b.surface.vertices))
    throw std::out_of_range("the output buffer holds " + std::to_string(out.size()) +
                            " floats; the surface needs 3 x " + std::to_string(b.surface.vertices));
}
}  // namespace

void World::surface_positions(BodyId id, std::span<float> out, bool interpolate) const {
  const Body& b = impl_->body(id);
  check_buffer(b, out);
  const bool blend = interpolate && b.has_previous;
  const double alpha = interpolation_alpha();
  for (int s = 0; s < b.surface.vertices; ++s) {
    const Eigen::Vector3d p = surface_point(b, s, alpha, blend);
    for (int k = 0; k < 3; ++k)
      out[3 * static_cast<std::size_t>(s) + static_cast<std::size_t>(k)] = static_cast<float>(p[k]);
  }
}

void World::surface_normals(BodyId id, std::span<float> out, bool interpolate) const {
  const Body& b = impl_->body(id);
  check_buffer(b, out);
  const bool blend = interpolate && b.has_previous;
  const double alpha = interpolation_alpha();
  std::fill(out.begin(), out.begin() + 3 * b.surface.vertices, 0.0f);
  // Area-weighted: the cross product of two edges is twice the area times the unit normal.
  for (const auto& t : b.surface.triangles) {
    const Eigen::Vector3d a = surface_point(b, t[0], alpha, blend);
    const Eigen::Vector3d n =
        (surface_point(b, t[1], alpha, blend) - a).cross(surface_point(b, t[2], alpha, blend) - a);
    for (int c : t)
      for (int k = 0; k < 3; ++k)
        out[3 * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] +=
            static_cast<float>(n[k]);
  }
  for (int s = 0; s < b.surface.vertices; ++s) {
    float* v = &out[3 * static_cast<std::size_t>(s)];
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0f)
      for (int k = 0; k < 3; ++k) v[k] /= len;
  }
}

// --- one-body conveniences ---------------------------------------------------------------------

namespace {
BodyId only(const World& w) {
  const std::vector<BodyId> ids = w.bodies();
  if (ids.size() != 1)
    throw std::logic_error(
        "this World call without a body handle needs exactly one body; the "
        "world has " +
        std::to_string(ids.size()) + " (pass the BodyId)");
  return ids.front();
}
}  // namespace

const State& World::state() const { return impl_->only_body().state; }
void World::set_state(State s) { set_state(only(*this), std::move(s)); }
const Model& World::model() const { return *impl_->only_body().model; }
Energy World::energy() const {
  const Body& b = impl_->only_body();
  return compute_energy(*b.model, b.state);
}
const Eigen::Matrix3Xd& World::contact_forces() const { return contact_forces(only(*this)); }
int World::contact_count() const { return impl_->only_body().contacts; }
Residual World::residual() const { return residual(only(*this)); }
double World::omega_max() const { return impl_->omega_of(impl_->only_body()); }

const SolverStats& World::solver_stats() const { return impl_->solver_stats; }

const CollisionStats& World::collision_stats() const { return impl_->collision_stats; }

std::int64_t World::force_evaluations() const {
  std::int64_t n = 0;
  for (const auto& s : impl_->bodies)
    if (s.body) n += s.body->step_evaluations;
  return n;
}

// --- checkpoints (ressort/checkpoint.hpp) -------------------------------------------------------

Checkpoint World::checkpoint() const {
  const Impl& w = *impl_;
  Checkpoint c;
  c.integrator = w.settings.integrator;
  c.dt = w.settings.dt;
  c.time = w.t;
  c.step = w.step;
  c.time_base = w.t_base;
  c.step_base = w.step_base;
  c.accumulator = w.accumulator;
  c.solver_stats = w.solver_stats;
  if (w.wind) throw std::logic_error("a checkpoint does not hold the wind: take it without");
  for (const Impl::BodySlot& slot : w.bodies) {
    if (!slot.body) continue;
    const Body& b = *slot.body;
    // What a checkpoint does not hold must not be there (ressort/checkpoint.hpp).
    if (b.loads.persistent.cols() > 0 || b.loads.one_shot.cols() > 0 || b.loads.grab ||
        !b.driven.empty())
      throw std::logic_error(
          "a checkpoint does not hold inputs (forces, driven pins, a grab): take it without");
    BodyCheckpoint& out = c.bodies.emplace_back();
    out.state = b.state;
    if (b.has_previous) out.previous = b.next;
    // Valid only under a scheme that carries one (Buffers::prepare, restart()).
    if (b.buffers.history_valid) {
      out.history = b.buffers.history;
      out.history_acceleration = b.buffers.next_a;
    }
    if (b.implicit) out.warm_start = b.implicit->warm_start();
    if (b.fast && w.settings.integrator == Integrator::fast_mass_spring)
      for (const FastMassSpring::SupportReaction& r : b.fast->support_reactions())
        out.support_reactions.push_back(
            {r.particle, r.collider, {r.reaction.x(), r.reaction.y(), r.reaction.z()}});
    out.guard_reference_energy = b.guard.reference_energy();
    out.guard_energy_scale = b.guard.energy_scale();
    out.rebase_guard = b.rebase_guard;
    out.touched.assign(b.touched.begin(), b.touched.end());
    out.collided.assign(b.collided.begin(), b.collided.end());
    out.contacts = b.contacts;
    out.force_evaluations = b.step_evaluations;
  }
  c.collision = w.collision_checkpoint();
  return c;
}

void World::restore(const Checkpoint& c) {
  Impl& w = *impl_;
  std::vector<Body*> bodies;
  w.each_body([&](Body& b) { bodies.push_back(&b); });
  // Everything is checked before anything changes.
  const auto refuse = [](const std::string& why) {
    throw std::invalid_argument("this checkpoint is not of this world: " + why);
  };
  if (c.integrator != w.settings.integrator)
    refuse("it was taken with " + std::string(integrator_name(c.integrator)) +
           ", this world uses " + std::string(integrator_name(w.settings.integrator)));
  if (c.dt != w.settings.dt) refuse("its step h is not this world's");
  if (c.bodies.size() != bodies.size())
    refuse(std::to_string(c.bodies.size()) + " bodies, this world has " +
           std::to_string(bodies.size()));
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyCheckpoint& bc = c.bodies[k];
    const Eigen::Index n = bodies[k]->model->size();
    const auto sized = [n](const Eigen::Matrix3Xd& m) { return m.cols() == n; };
    const bool multistep = carries_history(c.integrator);
    if (!sized(bc.state.x) || !sized(bc.state.v) ||
        (bc.previous && (!sized(bc.previous->x) || !sized(bc.previous->v))) ||
        (bc.history.cols() > 0 &&
         (!multistep || !sized(bc.history) || !sized(bc.history_acceleration))) ||
        bc.touched.size() != static_cast<std::size_t>(n) ||
        bc.collided.size() != (bodies[k]->collides() ? static_cast<std::size_t>(n) : 0))
      refuse("body " + std::to_string(k) + " has " + std::to_string(n) +
             " particles, its arrays are not of that size");
    Eigen::Index free = 0;
    for (int i = 0; i < n; ++i) free += bodies[k]->model->is_pinned(i) ? 0 : 3;
    if (bc.warm_start.size() != 0 && bc.warm_start.size() != free)
      refuse("body " + std::to_string(k) + "'s implicit warm start is not 3 per free particle");
    for (std::size_t r = 0; r < bc.support_reactions.size(); ++r) {
      const SupportReaction& s = bc.support_reactions[r];
      const bool ordered = r == 0 || std::pair(bc.support_reactions[r - 1].particle,
                                               bc.support_reactions[r - 1].collider) <
                                         std::pair(s.particle, s.collider);
      if (c.integrator != Integrator::fast_mass_spring || s.particle < 0 || s.particle >= n ||
          bodies[k]->model->is_pinned(s.particle) || s.collider < 0 ||
          static_cast<std::size_t>(s.collider) >= w.colliders.size() || !ordered)
        refuse("body " + std::to_string(k) + "'s support reaction " + std::to_string(r) +
               " is not of a free particle and a collider of this world (or not in order)");
    }
  }
  // The collision solver's last bodies, which its pairs number the surfaces of: bodies of this
  // world that collide, each once, in the order the solver is given them.
  std::vector<collide::CollisionBody> last;
  for (std::size_t k = 0; k < c.collision.bodies.size(); ++k) {
    const int position = c.collision.bodies[k];
    if (position < 0 || static_cast<std::size_t>(position) >= bodies.size() ||
        (k > 0 && position <= c.collision.bodies[k - 1]) ||
        !bodies[static_cast<std::size_t>(position)]->collides())
      refuse("its collisions are of body " + std::to_string(position) +
             ", which is not a colliding body of this world (or not in order)");
    last.push_back(Impl::participant(*bodies[static_cast<std::size_t>(position)]));
  }
  if (const std::string why = collide::CollisionSolver::mismatch(c.collision, last); !why.empty())
    refuse(why);
  w.t = c.time;
  w.step = c.step;
  w.t_base = c.time_base;
  w.step_base = c.step_base;
  w.accumulator = c.accumulator;
  w.solver_stats = c.solver_stats;
  w.status = StepStatus{};
  w.events.clear();
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    Body& b = *bodies[k];
    const BodyCheckpoint& bc = c.bodies[k];
    b.state = bc.state;
    b.next = bc.previous ? *bc.previous : bc.state;
    b.has_previous = bc.previous.has_value();
    b.reaction_valid = false;
    b.restart();  // no reused first stage: recomputed, it is the same bits (§16)
    if (bc.history.cols() > 0) {
      b.buffers.history = bc.history;
      b.buffers.next_a = bc.history_acceleration;
      b.buffers.history_valid = true;
    }
    if (bc.warm_start.size() > 0) {
      if (!b.implicit) b.implicit = std::make_unique<ImplicitEuler>(*b.dynamics);
      b.implicit->set_warm_start(bc.warm_start);
    }
    if (!bc.support_reactions.empty()) {
      if (!b.fast) b.fast = std::make_unique<FastMassSpring>(*b.dynamics);
      std::vector<FastMassSpring::SupportReaction> reactions;
      for (const SupportReaction& s : bc.support_reactions)
        reactions.push_back(
            {s.particle, s.collider, Eigen::Vector3d(s.reaction[0], s.reaction[1], s.reaction[2])});
      b.fast->set_support_reactions(std::move(reactions));
    }
    b.guard.restore(bc.guard_reference_energy, bc.guard_energy_scale);
    b.rebase_guard = bc.rebase_guard;
    b.touched.assign(bc.touched.begin(), bc.touched.end());
    b.collided.assign(bc.collided.begin(), bc.collided.end());
    // As the world's collide() left it: whether any particle of the body a collision moved.
    b.collided_any = std::find(b.collided.begin(), b.collided.end(), 1) != b.collided.end();
    b.contacts = bc.contacts;
    b.step_evaluations = bc.force_evaluations;
  }
  w.collision_solver.restore(c.collision, last);
  w.collision_stats = c.collision.stats;
}

}  // namespace ressort
