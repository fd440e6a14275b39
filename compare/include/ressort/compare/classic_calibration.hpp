#pragma once
/// \file
/// Bullet's classic soft body has no stiffness in N/m: each link is a position correction by a
/// fraction kLST ∈ [0, 1] of its violation per solver iteration (btSoftBody::PSolve_Links). The
/// mapping used here comes from XPBD (Macklin, Müller & Chentanez 2016, eq. 18 with one
/// iteration): a link of compliance 1/k between ends of inverse masses w = 1/m_i + 1/m_j,
/// projected once per step h, is a PBD projection with
///     kLST = k h² w / (1 + k h² w).
/// For one link with a pinned end that is exact (its static stretch is m g / k). In a network,
/// one Gauss–Seidel sweep per step makes the structure softer than k, by an amount that depends
/// on resolution and h, so the mapping is calibrated per scene by a factor s on k
/// (kLST = s k h² w / (1 + s k h² w)) that makes the classic world's static sag match ressort's.

#include <string>

#include "ressort/compare/bullet_network.hpp"
#include "ressort/model.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/state.hpp"

namespace ressort::compare {

/// kLST of a link of stiffness k (N/m) whose free ends have inverse masses summing to w (1/kg),
/// stepped with h (s), with calibration factor `scale` on k. In [0, 1).
double classic_link_stiffness(double k, double w, double h, double scale = 1.0);

/// The outcome of calibrating the classic world on one scene.
struct ClassicCalibration {
  double scale = 1.0;             ///< s, dimensionless (1: uncalibrated mapping)
  bool calibrated = false;        ///< true if a static sag was matched (or bracketed)
  bool saturated = false;         ///< true if even s → max (kLST → 1) sags more than ressort
  double target_sag = 0.0;        ///< ressort's static drop of the centre of mass along g, m
  double achieved_sag = 0.0;      ///< the classic world's with `scale`, m
  double uncalibrated_sag = 0.0;  ///< the classic world's with s = 1, m
  std::string description;        ///< one line for the report
};

/// Calibrates s on the static sag: the drop of the centre of mass along g from `initial` to
/// equilibrium, ressort's (implicit Euler run to rest) against the classic world's (run to rest
/// with extra velocity damping, which does not move a position-based fixed point), by
/// regula falsi on log s (to 0.1%). Only scenes with gravity, springs and at least one pinned
/// particle have a static sag; others keep s = 1 and say so.
ClassicCalibration calibrate_classic(const Model& model, const State& initial, double h,
                                     const BulletOptions& options = {});

/// The same for a scene: ressort's sag in the scene's world (scene::make_world: its bodies and
/// their contacts), the classic world's on scene.model and scene.initial; for a scene of one body
/// without collisions, the overload above on those, bit for bit.
ClassicCalibration calibrate_classic(const scene::Scene& scene, double h,
                                     const BulletOptions& options = {});

}  // namespace ressort::compare
