#include "ressort/world.hpp"

#include <cassert>
#include <cmath>

#include "contacts/contact_solver.hpp"
#include "dynamics.hpp"
#include "integrators/implicit_euler.hpp"
#include "integrators/integrators.hpp"
#include "ressort/stability.hpp"

namespace ressort {

struct World::Impl {
  Impl(const Model& model, int n)
      : dynamics(model),
        buffers(n),
        next{},
        touched(static_cast<std::size_t>(n), 0),
        reaction(Eigen::Matrix3Xd::Zero(3, n)),
        scratch(3, n) {}
  Dynamics dynamics;
  Buffers buffers;
  std::unique_ptr<ImplicitEuler> implicit;  // built on the first implicit step only
  State next;                               // the step writes here; swapped in when accepted
  double initial_energy = 0.0;              // E(0), J
  double energy_scale = 0.0;                // E_scale of GuardSettings::energy_factor, J
  mutable double omega_max = -1.0;          // rad/s, −1 until computed
  Eigen::Matrix3Xd initial_x;               // where ω_max is linearized
  double t_base = 0.0;                      // t = t_base + (step − step_base) h: no drift
  std::int64_t step_base = 0;
  // Contacts of the last step. After an accepted step `next` holds the state before it, from
  // which the support forces are computed on demand.
  std::vector<char> touched;  // particle had a contact in the last step
  int contacts = 0;           // particle–collider contacts in the last step
  bool has_previous = false;  // `next` holds the state before the last step
  mutable bool reaction_valid = false;
  mutable Eigen::Matrix3Xd reaction;  // support forces of the last step, N
  mutable Eigen::Matrix3Xd scratch;   // forces, N
};

World::World(Model model, State initial, WorldSettings settings)
    : World(std::make_shared<const Model>(std::move(model)), std::move(initial), settings) {}

World::World(std::shared_ptr<const Model> model, State initial, WorldSettings settings)
    : model_(std::move(model)), settings_(settings), state_(std::move(initial)) {
  const int n = model_->size();
  assert(state_.x.cols() == n && state_.v.cols() == n);
  assert(settings_.dt > 0.0);
  impl_ = std::make_unique<Impl>(*model_, n);
  for (int i = 0; i < n; ++i)
    if (model_->is_pinned(i)) state_.v.col(i).setZero();
  impl_->next = state_;
  impl_->initial_x = state_.x;
  impl_->t_base = state_.t;
  impl_->step_base = state_.step;

  // Energy reference of the guard: |E(0)|, or the scene's own energy scale when larger, so that
  // a scene whose energy starts at zero or below (a particle at the origin, a bound orbit) is
  // still guarded. The scale uses a 1 m reference length for bodies smaller than that.
  const Energy e = compute_energy(*model_, state_);
  impl_->initial_energy = e.total();
  double size = 1.0;
  if (n > 0)
    size = std::max(size, (state_.x.rowwise().maxCoeff() - state_.x.rowwise().minCoeff()).norm());
  double load = 0.0;
  if (model_->gravity) load += model_->mass.sum() * model_->gravity->norm();
  for (const ConstantForce& c : model_->constant_forces) load += c.force.norm();
  impl_->energy_scale =
      std::max(std::abs(e.total()), e.kinetic + e.elastic + std::abs(e.gravitation) + load * size);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::set_state(State state) {
  state_ = std::move(state);
  for (int i = 0; i < model_->size(); ++i)
    if (model_->is_pinned(i)) state_.v.col(i).setZero();
  impl_->buffers.history_valid = false;
  impl_->t_base = state_.t;
  impl_->step_base = state_.step;
  impl_->has_previous = false;
  impl_->reaction_valid = false;
  status_ = StepStatus{};
}

void World::set_integrator(Integrator integrator) {
  settings_.integrator = integrator;
  impl_->buffers.history_valid = false;
}

void World::set_dt(double dt) {
  assert(dt > 0.0);
  settings_.dt = dt;
  impl_->buffers.history_valid = false;
  impl_->t_base = state_.t;
  impl_->step_base = state_.step;
}

double World::omega_max() const {
  if (impl_->omega_max < 0.0) {
    impl_->omega_max = estimate_omega_max(*model_, impl_->initial_x).power_iteration;
  }
  return impl_->omega_max;
}

// The support force is what the applied forces do not explain of the motion over the step:
// R_i = m_i (v_i(t+h) − v_i(t))/h − F_i(x(t), v(t)) on the particles that touched a collider. At
// rest it is exactly −F_i (course: P + R = 0), whatever the integrator, explicit or implicit.
const Eigen::Matrix3Xd& World::contact_forces() const {
  if (impl_->reaction_valid) return impl_->reaction;
  impl_->reaction.setZero();
  if (impl_->has_previous && impl_->contacts > 0) {
    const State& before = impl_->next;
    impl_->dynamics.forces(before.x, before.v, impl_->scratch);
    const double h = state_.t - before.t;
    for (int i = 0; i < model_->size(); ++i) {
      if (!impl_->touched[static_cast<std::size_t>(i)]) continue;
      impl_->reaction.col(i) =
          model_->mass[i] * (state_.v.col(i) - before.v.col(i)) / h - impl_->scratch.col(i);
    }
  }
  impl_->reaction_valid = true;
  return impl_->reaction;
}

int World::contact_count() const { return impl_->contacts; }

Residual World::residual() const {
  const Eigen::Matrix3Xd& reaction = contact_forces();
  impl_->dynamics.forces(state_.x, state_.v, impl_->scratch);
  const double g =
      model_->gravity && model_->gravity->norm() > 0.0 ? model_->gravity->norm() : 9.81;
  Residual r;
  for (int i = 0; i < model_->size(); ++i) {
    if (model_->is_pinned(i)) continue;
    const double net = (impl_->scratch.col(i) + reaction.col(i)).norm();
    r.force = std::max(r.force, net / (model_->mass[i] * g));
    r.speed = std::max(r.speed, state_.v.col(i).norm() / g);
  }
  return r;
}

const StepStatus& World::step() {
  if (!status_.ok()) return status_;
  const double h = settings_.dt;
  const Dynamics& dyn = impl_->dynamics;
  Buffers& buf = impl_->buffers;
  State& next = impl_->next;
  const std::int64_t evaluations_before = dyn.evaluations();

  // The integrator, chosen once per step (never per spring).
  switch (settings_.integrator) {
    case Integrator::explicit_euler:
      explicit_euler_step(dyn, buf, state_, next, h);
      break;
    case Integrator::semi_implicit_euler:
      semi_implicit_euler_step(dyn, buf, state_, next, h);
      break;
    case Integrator::stormer_verlet:
      stormer_verlet_step(dyn, buf, state_, next, h);
      break;
    case Integrator::leapfrog:
      leapfrog_step(dyn, buf, state_, next, h);
      break;
    case Integrator::taylor2:
      taylor2_step(dyn, buf, state_, next, h);
      break;
    case Integrator::midpoint:
      midpoint_step(dyn, buf, state_, next, h);
      break;
    case Integrator::heun:
      heun_step(dyn, buf, state_, next, h);
      break;
    case Integrator::rk4:
      rk4_step(dyn, buf, state_, next, h);
      break;
    case Integrator::implicit_euler:
      if (!impl_->implicit) impl_->implicit = std::make_unique<ImplicitEuler>(dyn);
      impl_->implicit->step(state_, next, h, settings_.solver, solver_stats_);
      break;
  }
  next.step = state_.step + 1;
  next.t = impl_->t_base + static_cast<double>(next.step - impl_->step_base) * h;

  // Supports: a projection of the predicted state (contacts/contact_solver.hpp). It changes the
  // state behind the back of Störmer–Verlet and leapfrog, which then restart from [x, v].
  if (!model_->colliders.empty()) {
    const bool implicit = settings_.integrator == Integrator::implicit_euler;
    impl_->contacts = contacts::resolve_contacts(*model_, state_, next, h, impl_->touched);
    if (impl_->contacts > 0) buf.history_valid = false;
    if (impl_->contacts > 0 && implicit) {
      impl_->implicit->resolve_with_fixed(impl_->touched, state_, next, h, settings_.solver,
                                          solver_stats_);
    }
  }

  force_evaluations_ += dyn.evaluations() - evaluations_before;

  // Blow-up guard (ARCHITECTURE.md §6): the refused state never becomes state().
  const GuardSettings& guard = settings_.guard;
  if (guard.enabled) {
    StepOutcome outcome = StepOutcome::ok;
    int particle = -1;
    double energy = 0.0;
    for (Eigen::Index i = 0; i < next.x.cols() && outcome == StepOutcome::ok; ++i) {
      if (!next.x.col(i).allFinite() || !next.v.col(i).allFinite()) {
        outcome = StepOutcome::non_finite;
      } else if (next.x.col(i).cwiseAbs().maxCoeff() > guard.max_coordinate) {
        outcome = StepOutcome::out_of_bounds;
      }
      if (outcome != StepOutcome::ok) particle = static_cast<int>(i);
    }
    if (outcome == StepOutcome::ok && guard.energy_factor > 0.0) {
      energy = compute_energy(*model_, next).total();
      if (energy - impl_->initial_energy > (guard.energy_factor - 1.0) * impl_->energy_scale) {
        outcome = StepOutcome::energy_growth;
      }
    }
    if (outcome != StepOutcome::ok) {
      status_.outcome = outcome;
      status_.step = next.step;
      status_.t = next.t;
      status_.integrator = settings_.integrator;
      status_.dt = h;
      status_.particle = particle;
      status_.energy = energy;
      status_.initial_energy = impl_->initial_energy;
      status_.omega_max = omega_max();
      status_.stable_dt = stable_step(settings_.integrator, status_.omega_max);
      return status_;
    }
  }
  std::swap(state_, next);
  impl_->has_previous = true;
  impl_->reaction_valid = false;
  return status_;
}

}  // namespace ressort
