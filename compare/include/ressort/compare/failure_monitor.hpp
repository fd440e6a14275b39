#pragma once
/// \file
/// Detects a run that has failed, ressort's and Bullet's alike (ressort's own guard is off in
/// comparison runs, so both engines are judged by the same rules). Bullet rarely explodes
/// visibly: it clamps velocities
/// (to m_maxDisplacement / h per component, and in explicit mode to the bounding-box diagonal
/// / h), zeroes NaN velocity changes and puts slow bodies to sleep (compare/README.md §6). A
/// clamped blow-up stays finite, so every step is checked here by ressort's own guard (BlowUpGuard,
/// guard.hpp, engine/README.md §9), plus the growth of the bounding box that a clamped explosion
/// shows.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "ressort/guard.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort::compare {

/// How a run ended: ok, the first failure a FailureMonitor saw (both engines alike), or stopped
/// early on request (stop.hpp).
enum class RunStatus {
  ok,             ///< every step passed
  non_finite,     ///< a position or velocity became NaN or infinite
  out_of_bounds,  ///< a coordinate exceeded GuardSettings::max_coordinate
  bbox_growth,    ///< the bounding-box diagonal grew past 10 × max(D(0), 1 m)
  energy_rise,    ///< the total energy rose past the bound of ressort's guard
  interrupted,    ///< stopped after a frame by a StopRequest: not a failure, only cut short
};

/// The code written in outputs: "ok", "non-finite", "out-of-bounds", "bbox-growth",
/// "energy-rise" or "interrupted".
const char* run_status_name(RunStatus status);

/// The status whose run_status_name() is `name`, if any.
std::optional<RunStatus> run_status_from_name(std::string_view name);

/// Per-step checks of a run, in this order:
/// - "non-finite": a position or velocity is NaN or infinite (BlowUpGuard);
/// - "out-of-bounds": |x| > guard.max_coordinate, 1e10 m by default (BlowUpGuard);
/// - "bbox-growth": the bounding-box diagonal exceeds 10 × max(D(0), 1 m);
/// - "energy-rise": E − E(0) > (energy_factor − 1) · E_scale, ressort's guard's energy check
///   (BlowUpGuard, GuardSettings::energy_factor).
/// The guard runs whatever GuardSettings::enabled says: a comparison always checks.
class FailureMonitor {
 public:
  /// Checks for `model` from `initial`, with the scene's guard settings: E(0) and E_scale are
  /// `model`'s at `initial`.
  FailureMonitor(const Model& model, const State& initial, const GuardSettings& guard = {});

  /// Checks the state after a step; its energy is `network`'s, the network the state was
  /// stepped as (the scene's model for ressort, Bullet's links for Bullet,
  /// BulletNetwork::link_model()). Returns false at the first failure and keeps failing
  /// afterwards.
  bool check(const Model& network, const State& state);

  /// True once a check failed.
  bool failed() const { return status_ != RunStatus::ok; }
  /// ok while ok, else the first failure.
  RunStatus status() const { return status_; }
  /// One line: the step, the time and what was seen.
  const std::string& message() const { return message_; }

 private:
  BlowUpGuard guard_;
  double initial_diagonal_ = 0.0;
  RunStatus status_ = RunStatus::ok;
  std::string message_;
};

}  // namespace ressort::compare
