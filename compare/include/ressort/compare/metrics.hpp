#pragma once
/// \file
/// Per-frame measures of a run against the reference: position errors relative to the body's
/// size, centre of mass, a tracked particle, energy.

#include <Eigen/Core>
#include <vector>

#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort::compare {

/// What every run of one comparison is measured with.
struct ErrorNorm {
  /// D: diagonal of the bounding box of the initial positions, m (1 m if that is 0, e.g. a
  /// single particle). Errors are divided by it.
  double diagonal = 1.0;
  /// Particles whose error counts: the free ones (a pinned particle has no error to report and
  /// would dilute the RMS); every particle if all are pinned.
  std::vector<int> particles;
  /// The tracked particle (reported in tracked.csv and plotted): the free particle that moves
  /// farthest from its initial position in the reference, lowest index on ties.
  int tracked = 0;
};

/// The norm for `model` starting at `initial`; `reference` (positions per frame, m) chooses the
/// tracked particle.
ErrorNorm make_error_norm(const Model& model, const State& initial,
                          const std::vector<Eigen::Matrix3Xd>& reference);

/// One frame of one run.
struct FrameMetrics {
  double t = 0.0;          ///< time, s
  double rms_error = 0.0;  ///< √(mean_i |x_i − x_ref,i|²) / D over ErrorNorm::particles
  double max_error = 0.0;  ///< max_i |x_i − x_ref,i| / D
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass Σ m_i x_i / Σ m_i, m
  Eigen::Vector3d tracked = Eigen::Vector3d::Zero();  ///< tracked particle's position, m
  double energy = 0.0;                                ///< total energy, J
};

/// Measures positions `x` (3×N, m) against `reference` (3×N, m) at time t (s) with energy E (J).
FrameMetrics measure(const Model& model, const ErrorNorm& norm, const Eigen::Matrix3Xd& x,
                     const Eigen::Matrix3Xd& reference, double t, double energy);

/// √(mean_i |a_i − b_i|²) / D over the norm's particles: the RMS distance of two states.
double rms_distance(const ErrorNorm& norm, const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

}  // namespace ressort::compare
