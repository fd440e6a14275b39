#include "ressort/energy.hpp"

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"

namespace ressort {

Energy compute_energy(const Model& model, const State& state) {
  Energy e;
  // Plain loops: no temporaries, so the guard can call this every step without allocating.
  for (Eigen::Index i = 0; i < state.x.cols(); ++i) {
    e.kinetic += 0.5 * model.mass[i] * state.v.col(i).squaredNorm();
    if (model.gravity) e.gravity -= model.mass[i] * model.gravity->dot(state.x.col(i));
  }
  complete_energy(model, state, e);
  return e;
}

void complete_energy(const Model& model, const State& state, Energy& e,
                     std::optional<double> elastic) {
  if (model.gravitation) {
    e.gravitation = forces::gravitation_energy(*model.gravitation, model.mass, state.x);
  }
  e.elastic = elastic ? *elastic : forces::springs_energy(model.springs, state.x);
  for (const ConstantForce& c : model.constant_forces)
    e.external -= c.force.dot(state.x.col(c.particle));
}

}  // namespace ressort
