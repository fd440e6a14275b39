#pragma once
/// \file
/// Detects a run that has failed, ressort's and Bullet's alike (ressort's own guard is off in
/// comparison runs, so both engines are judged by the same rules). Bullet rarely explodes
/// visibly: it clamps velocities
/// (to m_maxDisplacement / h per component, and in explicit mode to the bounding-box diagonal
/// / h), zeroes NaN velocity changes and puts slow bodies to sleep (BULLET.md). A clamped
/// blow-up stays finite, so every step is checked here the way ressort's guard checks its own
/// (ARCHITECTURE.md §6), plus the growth of the bounding box that a clamped explosion shows.

#include <cstdint>
#include <string>

#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort::compare {

/// Per-step checks of a run, in this order:
/// - "non-finite": a position or velocity is NaN or infinite;
/// - "out-of-bounds": |x| > guard.max_coordinate (1e10 m by default);
/// - "bbox-growth": the bounding-box diagonal exceeds 10 × max(D(0), 1 m);
/// - "energy-rise": E − E(0) > (energy_factor − 1) · E_scale, the rule and scale of ressort's
///   guard (GuardSettings::energy_factor, README "Blow-up guard").
class FailureMonitor {
 public:
  /// Checks for `model` from `initial`, with the scene's guard settings.
  FailureMonitor(const Model& model, const State& initial, const GuardSettings& guard = {});

  /// Checks the state after a step and its total energy (J). Returns false at the first failure
  /// and keeps failing afterwards.
  bool check(const State& state, double energy);

  /// True once a check failed.
  bool failed() const { return !status_.empty(); }
  /// "" while ok, else the code of the first failure ("non-finite", "energy-rise", ...).
  const std::string& status() const { return status_; }
  /// One line: the step, the time and what was seen.
  const std::string& message() const { return message_; }

 private:
  GuardSettings guard_;
  double initial_energy_ = 0.0;
  double energy_scale_ = 0.0;
  double initial_diagonal_ = 0.0;
  std::string status_;
  std::string message_;
};

/// The energy scale E_scale of ressort's guard for `model` at `initial`, J: the larger of
/// |E(0)| and Σ ½ m |v0|² + elastic(0) + |gravitation(0)| + (M |g| + Σ |F_load|) · max(1 m, D).
double guard_energy_scale(const Model& model, const State& initial);

}  // namespace ressort::compare
