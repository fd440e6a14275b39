#include "ressort/body_def.hpp"

#include <utility>

namespace ressort {

namespace {

// Both overloads of each: Def is const BodyDef& (members copied) or BodyDef (members moved,
// through std::forward<Def>(def).member).
template <class Def>
Model make_model(Def&& def) {
  const int n = def.size();
  Model model;
  if (def.masses.size() > 0)
    model.mass = std::forward<Def>(def).masses;
  else
    model.mass = Eigen::VectorXd::Constant(n, def.total_mass / static_cast<double>(n));
  if (!def.pins.empty()) {
    model.pinned.assign(static_cast<std::size_t>(n), false);
    for (int p : def.pins) model.pinned[static_cast<std::size_t>(p)] = true;
  }
  model.springs = std::forward<Def>(def).springs;
  model.viscous_drag = def.viscous_drag;
  model.gravitation = def.gravitation;
  model.constant_forces = std::forward<Def>(def).constant_forces;
  return model;
}

template <class Def>
State make_initial_state(Def&& def) {
  State s;
  const int n = def.size();
  if (def.velocities.size() > 0)
    s.v = std::forward<Def>(def).velocities;
  else
    s.v = Eigen::Matrix3Xd::Zero(3, n);
  s.x = std::forward<Def>(def).positions;
  return s;
}

}  // namespace

Model to_model(const BodyDef& def) { return make_model(def); }
Model to_model(BodyDef&& def) { return make_model(std::move(def)); }
State initial_state(const BodyDef& def) { return make_initial_state(def); }
State initial_state(BodyDef&& def) { return make_initial_state(std::move(def)); }

}  // namespace ressort
