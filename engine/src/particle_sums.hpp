#pragma once
/// \file
/// The kinetic and gravity terms of the energy over a chunk of particles (parallel.hpp): the one
/// arithmetic compute_energy and the guard's pass share, so that both give the same bits.

#include <Eigen/Core>

#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort::detail {

/// Σ ½ m_i |v_i|² and −Σ m_i g·x_i over particles [begin, end) in index order, J.
struct ParticleSums {
  double kinetic = 0.0;
  double gravity = 0.0;
};

inline ParticleSums particle_sums(const Model& model, const State& state, Eigen::Index begin,
                                  Eigen::Index end) {
  ParticleSums s;
  for (Eigen::Index i = begin; i < end; ++i) {
    s.kinetic += 0.5 * model.mass[i] * state.v.col(i).squaredNorm();
    if (model.gravity) s.gravity -= model.mass[i] * model.gravity->dot(state.x.col(i));
  }
  return s;
}

}  // namespace ressort::detail
