#include "ressort/energy.hpp"

#include "forces/gravitation.hpp"
#include "forces/springs.hpp"
#include "parallel.hpp"
#include "particle_sums.hpp"

namespace ressort {

Energy compute_energy(const Model& model, const State& state) {
  Energy e;
  // Chunk sums added in chunk order, as the guard's threaded pass adds them (particle_sums.hpp):
  // the same bits on every thread count. Plain loops, no temporaries.
  for (Eigen::Index c = 0; c < parallel::chunks(state.x.cols()); ++c) {
    const Eigen::Index begin = c * parallel::kChunk;
    const detail::ParticleSums s = detail::particle_sums(
        model, state, begin, std::min(state.x.cols(), begin + parallel::kChunk));
    e.kinetic += s.kinetic;
    e.gravity += s.gravity;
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
