#include "ressort/compare/recorded_run.hpp"

#include <chrono>
#include <memory>

#include "ressort/compare/failure_monitor.hpp"
#include "ressort/guard.hpp"
#include "ressort/scene/scene_world.hpp"
#include "ressort/world.hpp"
#include "text.hpp"
#include "timing.hpp"

namespace ressort::compare {

namespace {

using detail::Clock;
using detail::seconds_since;

WorldSettings ressort_settings(const scene::Scene& scene, const RunSpec& spec, double h) {
  WorldSettings s = scene.settings;
  s.integrator = spec.integrator;
  s.dt = h;
  s.solver.linearization = spec.linearization;
  return s;
}

void push_frame(Trajectory& tr, const State& s, double energy) {
  tr.t.push_back(s.t);
  tr.x.push_back(s.x);
  tr.energy.push_back(energy);
}

/// One run of ressort or Bullet behind the same three calls, so both are stepped, timed and
/// checked the same way (virtual dispatch per step, never per spring).
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step() = 0;             ///< one step of h, nothing else
  virtual const State& observe() = 0;  ///< the state after the last step
  virtual double energy() const = 0;   ///< its total energy, J
  /// The network energy() is computed for (the FailureMonitor judges the energy of that one)
  virtual const Model& network() const = 0;
};

/// ressort's World of the scene (scene::make_world: its bodies and their contacts) with its
/// guard off: the FailureMonitor checks both engines alike, outside the timed step. States are
/// observed in the scene's numbering; a world of one body is read in place.
class RessortStepper final : public Stepper {
 public:
  RessortStepper(const scene::Scene& scene, const RunSpec& spec, double h)
      : scene_(&scene),
        world_(scene::make_world(scene, unguarded(ressort_settings(scene, spec, h)))),
        several_(scene::needs_body_world(scene)) {}
  void step() override { world_.step(); }
  const State& observe() override {
    if (!several_) return world_.state();
    observed_ = scene::scene_state(*scene_, world_);
    return observed_;
  }
  double energy() const override { return scene::scene_energy(*scene_, world_).total(); }
  /// The scene's joined model: bodies exchange no potential energy, so its energy of the
  /// joined state is the sum of the bodies'.
  const Model& network() const override { return several_ ? scene_->model : world_.model(); }
  const World& world() const { return world_; }

 private:
  static WorldSettings unguarded(WorldSettings s) {
    s.guard.enabled = false;
    return s;
  }
  const scene::Scene* scene_;
  World world_;
  bool several_;    ///< a world of the scene's bodies, not the one-body study world
  State observed_;  ///< the last observe() of a world of several bodies
};

class BulletStepper final : public Stepper {
 public:
  BulletStepper(const scene::Scene& scene, const RunSpec& spec, double h,
                const BulletOptions& options)
      : net_(scene, h, spec.bullet, options) {}
  void step() override { net_.step_unobserved(); }
  const State& observe() override {
    net_.sync();
    return net_.state();
  }
  double energy() const override { return net_.energy().total(); }
  const Model& network() const override { return net_.link_model(); }

 private:
  BulletNetwork net_;
};

std::unique_ptr<Stepper> make_stepper(const scene::Scene& scene, const RunSpec& spec, double h,
                                      const BulletOptions& options) {
  if (spec.engine == Engine::ressort) return std::make_unique<RessortStepper>(scene, spec, h);
  return std::make_unique<BulletStepper>(scene, spec, h, options);
}

}  // namespace

RunResult record_run(const scene::Scene& scene, const RunSpec& spec, double h,
                     const std::vector<std::int64_t>& steps, const BulletOptions& options,
                     const StopRequest& stop) {
  RunResult r;
  r.spec = spec;
  r.dt = h;
  std::unique_ptr<Stepper> run = make_stepper(scene, spec, h, options);
  FailureMonitor monitor(scene.model, scene.initial, scene.settings.guard);
  const State& start = run->observe();
  push_frame(r.trajectory, start, run->energy());
  std::int64_t done = 0;
  double stepping = 0.0;
  for (std::size_t f = 1; f < steps.size() && r.status == RunStatus::ok; ++f) {
    for (; done < steps[f]; ++done) {
      const Clock::time_point t0 = Clock::now();
      run->step();
      stepping += seconds_since(t0);
      if (!monitor.check(run->network(), run->observe())) {
        r.status = monitor.status();
        r.message = monitor.message();
        ++done;
        break;
      }
    }
    if (r.status != RunStatus::ok) break;
    push_frame(r.trajectory, run->observe(), run->energy());
    if (stop && stop() && f + 1 < steps.size()) {
      r.status = RunStatus::interrupted;
      r.message = detail::format("stopped on request after step %lld of %lld (t = %.6g s)",
                                 static_cast<long long>(done), static_cast<long long>(steps.back()),
                                 static_cast<double>(done) * h);
    }
  }
  r.steps = done;
  if (done > 0) r.wall_s_per_step_repeats.push_back(stepping / static_cast<double>(done));
  if (spec.engine == Engine::ressort) {
    const World& world = static_cast<const RessortStepper&>(*run).world();
    r.force_evaluations = world.force_evaluations();
    if (r.status != RunStatus::ok && r.status != RunStatus::interrupted) {
      // ressort's guard would have named the stable step: say it too, in its words.
      r.message +=
          "; " + stability_advice(spec.integrator, scene::scene_omega_max(scene, world), h);
    }
    if (spec.integrator == Integrator::implicit_euler) {
      const SolverStats& cg = world.solver_stats();
      r.solver = detail::format(
          "CG: %.1f iterations per step, %lld of %lld solves unconverged",
          cg.solves > 0 ? static_cast<double>(cg.total_iterations) / static_cast<double>(cg.solves)
                        : 0.0,
          static_cast<long long>(cg.unconverged), static_cast<long long>(cg.solves));
    }
    if (spec.integrator == Integrator::fast_mass_spring) {
      r.solver = detail::format("%d local/global iterations per step",
                                world.settings().solver.local_global_iterations);
    }
  }
  r.trajectory.failure = r.message;
  return r;
}

double time_run(const scene::Scene& scene, const RunSpec& spec, double h, std::int64_t steps,
                const BulletOptions& options, const StopRequest& stop) {
  std::unique_ptr<Stepper> run = make_stepper(scene, spec, h, options);
  const Clock::time_point start = Clock::now();
  for (std::int64_t n = 0; n < steps; ++n) {
    if (n % kStopPollSteps == 0) poll(stop);
    run->step();
  }
  return seconds_since(start) / static_cast<double>(steps);
}

}  // namespace ressort::compare
