#pragma once
/// \file
/// The blow-up guard: the one component that decides whether a step's result is a blow-up and
/// what step size to advise (engine/README.md, "Blow-up guard"). The world runs it after every
/// step; the Bullet comparison runs it on both engines' states, so both are judged alike.

#include <optional>
#include <string>

#include "ressort/integrator.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort {

/// Settings of the blow-up guard run after every step.
struct GuardSettings {
  bool enabled = true;           ///< false: no checks at all (benchmarks of the bare step)
  double max_coordinate = 1e10;  ///< |x| beyond this, m, is a blow-up (MuJoCo's convention)
  /// Blow-up when E(t) − E_ref > (energy_factor − 1) · E_scale, where E_ref is the energy at the
  /// start (or at the last input that did work, see World) and E_scale the larger of |E_ref| and
  /// the scene's energy scale Σ ½ m |v|² + elastic + |gravitation| + (Σ m |g| + Σ |F_load|) · D
  /// (D: bounding-box diagonal, at least 1 m) — so a scene whose energy is zero or negative is
  /// still guarded. ≤ 0: off. +∞: only an energy that is no longer finite (it overflowed) is
  /// refused, as it is at every factor.
  double energy_factor = 10.0;
};

/// Why a step was refused, or `ok`.
enum class StepOutcome {
  ok,             ///< the state is finite, bounded and its energy has not grown past the bound
  non_finite,     ///< a position or velocity became NaN or infinite
  out_of_bounds,  ///< a coordinate exceeded GuardSettings::max_coordinate
  energy_growth,  ///< total energy exceeded its reference by the allowed factor
};

/// "ok", "non-finite", "out-of-bounds" or "energy-growth".
const char* outcome_name(StepOutcome outcome);

/// The verdict on one state.
struct GuardVerdict {
  StepOutcome outcome = StepOutcome::ok;  ///< ok or why the state is a blow-up
  int particle = -1;                      ///< first non-finite or out-of-bounds particle, or −1
  double energy = 0.0;  ///< total energy of the state, J (computed only for the energy check)
  /// True if the state passed.
  bool ok() const { return outcome == StepOutcome::ok; }
};

/// The energy scale E_scale of GuardSettings::energy_factor for `model` at `state`, J.
/// `extra_load` (N) adds loads outside the model (a world's input forces) to Σ |F_load|.
double guard_energy_scale(const Model& model, const State& state, double extra_load = 0.0);

/// Checks states of one network against GuardSettings. Cheap to copy.
class BlowUpGuard {
 public:
  BlowUpGuard() = default;
  /// A guard whose energy reference is `reference`'s energy under `model`.
  BlowUpGuard(const Model& model, const State& reference, const GuardSettings& settings,
              double extra_load = 0.0);

  /// Verdict on `state` (the result of a step): non-finite, then out of bounds, then energy, in
  /// one pass over the particles, split over up to `threads` threads (the same verdict and
  /// energy on every count). `elastic`: the springs' energy at state.x, J, when the step's force
  /// pass already computed it (World does); otherwise a pass over the springs adds it.
  GuardVerdict check(const Model& model, const State& state,
                     std::optional<double> elastic = std::nullopt, int threads = 1) const;
  /// Makes `state` the new energy reference (after an input that did work on the network).
  void rebase(const Model& model, const State& state, double extra_load = 0.0);
  /// Sets E_ref and E_scale (J) as a checkpoint recorded them (World::restore).
  void restore(double reference_energy, double energy_scale) {
    reference_energy_ = reference_energy;
    energy_scale_ = energy_scale;
  }

  const GuardSettings& settings() const { return settings_; }    ///< the settings
  double reference_energy() const { return reference_energy_; }  ///< E_ref, J
  double energy_scale() const { return energy_scale_; }          ///< E_scale, J

 private:
  GuardSettings settings_;
  double reference_energy_ = 0.0;
  double energy_scale_ = 0.0;
};

/// The stability advice the guard gives after a refused step, one clause: the largest stable
/// step `stable_dt` for `integrator` (s; damped_stable_step in stability.hpp; +∞: none; nothing:
/// unstable at every h) compared with the step used, dt (s), with ω_max (rad/s) for scale. It
/// never advises a step at or above the one that just failed: when dt was inside the predicted
/// range, the prediction (a linearization at the initial state) did not hold, and the advice is
/// half of dt.
std::string stability_advice(Integrator integrator, double omega_max,
                             std::optional<double> stable_dt, double dt);

/// The same advice with the undamped prediction stable_step(integrator, omega_max).
std::string stability_advice(Integrator integrator, double omega_max, double dt);

}  // namespace ressort
