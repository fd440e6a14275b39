#pragma once
// One body of a world: its network (shared until a runtime change copies it), its state, the
// integrator's work arrays, its inputs and its guard. Private to the engine (engine/README.md,
// "World API").

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <vector>

#include "collide/collision_solver.hpp"
#include "dynamics.hpp"
#include "integrators/fast_mass_spring.hpp"
#include "integrators/implicit_euler.hpp"
#include "integrators/integrators.hpp"
#include "loads.hpp"
#include "ressort/guard.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "surface_map.hpp"

namespace ressort {

/// A pinned particle driven along x(t) = position + velocity · (t − t_ref).
struct DrivenPin {
  int particle = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, at t_ref
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
  double t_ref = 0.0;                                  // s
};

struct Body {
  Body(std::shared_ptr<const Model> m, State initial, SurfaceMap map, const GuardSettings& checks,
       int thread_count)
      : model(std::move(m)),
        threads(thread_count),
        surface(std::move(map)),
        buffers(model->size()),
        state(std::move(initial)),
        touched(static_cast<std::size_t>(model->size()), 0) {
    loads.surface = &surface;
    dynamics = std::make_unique<Dynamics>(*model, &loads, threads);
    for (int i = 0; i < model->size(); ++i)
      if (model->is_pinned(i)) state.v.col(i).setZero();
    next = state;
    initial_x = state.x;
    guard = BlowUpGuard(*model, state, checks);
  }

  /// The model, copied first if shared, for a runtime change; then refresh().
  Model& own_model() {
    if (!owned) {
      owned = std::make_shared<Model>(*model);
      model = owned;
      dynamics = std::make_unique<Dynamics>(*model, &loads, threads);
      implicit.reset();
      fast.reset();
      buffers.start_valid = false;
    }
    return *owned;
  }
  /// After any change of the model or the inputs: forces re-read, history restarted.
  void refresh() {
    dynamics->refresh();
    restart();
  }
  /// Multistep history and the implicit warm start forgotten: the next step is that of a new
  /// world from this state.
  void restart() {
    buffers.history_valid = false;
    buffers.start_valid = false;
    if (implicit) implicit->reset_warm_start();
    if (fast) fast->restart();
  }
  /// The guard's load term for the inputs, N: Σ |input force|, the grab spring's pull, and the
  /// wind's dynamic pressure on the whole surface, ½ ρ (C_d + C_l) |v_air|² A (so a body at rest
  /// in a world without gravity still has an energy scale when the wind starts).
  double input_load() const {
    double load = 0.0;
    if (loads.persistent.cols() > 0) load += loads.persistent.colwise().norm().sum();
    if (loads.one_shot.cols() > 0) load += loads.one_shot.colwise().norm().sum();
    if (loads.grab) {
      const GrabSpring& g = *loads.grab;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
        p += g.weights[c] * surface.at(state.x, g.corners[static_cast<std::size_t>(c)]);
      load += g.stiffness * (g.target - p).norm();
    }
    if (loads.wind) {
      double area = 0.0;
      for (const auto& t : surface.triangles) {
        const Eigen::Vector3d a = surface.at(state.x, t[0]);
        area += 0.5 * (surface.at(state.x, t[1]) - a).cross(surface.at(state.x, t[2]) - a).norm();
      }
      load += 0.5 * loads.wind->density * (loads.aerodynamics.drag + loads.aerodynamics.lift) *
              loads.wind->velocity.squaredNorm() * area;
    }
    return load;
  }
  /// Inputs that do work on the body every step (the guard's energy reference is rebased at
  /// each frame while any is active).
  bool working_inputs() const {
    return loads.wind || loads.grab || !driven.empty() || loads.persistent.cols() > 0;
  }

  std::shared_ptr<const Model> model;        // as stepped now
  std::shared_ptr<Model> owned;              // == model once the world owns a copy
  int threads;                               // of the spring pass (WorldSettings::threads)
  std::vector<double> stiffness0, damping0;  // the definition's k and c (for the scales)
  SurfaceMap surface;
  Loads loads;
  std::unique_ptr<Dynamics> dynamics;
  Buffers buffers;
  std::unique_ptr<ImplicitEuler> implicit;  // built on the first implicit step only
  std::unique_ptr<FastMassSpring> fast;     // built on the first fast-mass-spring step only
  State state;                              // the last accepted step
  State next;  // the step writes here; swapped in when accepted, then holds the state before it
  BlowUpGuard guard;
  bool rebase_guard = false;  // an input did work since the last rebase
  std::vector<DrivenPin> driven;
  Eigen::Matrix3Xd initial_x;       // where ω_max is linearized
  mutable double omega_max = -1.0;  // rad/s, −1 until computed
  // The damped stable step per integrator (damped_stable_step at initial_x), s, once computed.
  mutable std::map<Integrator, std::optional<double>> stable_dt;
  // Contacts of the last step; support forces computed on demand from `next` (the state before).
  std::vector<char> touched;
  int contacts = 0;
  bool has_previous = false;
  mutable bool reaction_valid = false;
  mutable Eigen::Matrix3Xd reaction;  // N, sized by the first contact_forces()
  mutable Eigen::Matrix3Xd scratch;   // N, sized by the Dynamics::forces that writes it
  std::int64_t step_evaluations = 0;  // F(x, v) evaluations made by steps (not diagnostics)
  // Contact with other bodies and itself (BodyDef::collision); edges built when it is on.
  CollisionSettings collision;
  collide::SurfaceEdges edges;
  std::vector<char> collided;  // particles a collision moved in the last step
  bool collided_any = false;   // any of them (set by the world's collide())
  bool collides() const { return collision.with_bodies || collision.self; }
};

}  // namespace ressort
