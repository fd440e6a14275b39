#pragma once
/// \file
/// The stability study of one scene (compare/README.md §12): each integrator's largest stable step,
/// measured by bisection on the growth of a small perturbation, next to the limits predicted
/// from ω_max alone and with the damping (engine/README.md §6, §6.1). `ressort stability` prints
/// and writes it; the work-precision sweep (sweep.hpp) is its neighbour.

#include <optional>
#include <string>

#include "ressort/integrator.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/stability.hpp"

namespace ressort::compare {

/// What the study found for one scheme.
enum class StabilityFinding {
  limit,                      ///< a largest stable step, measured by bisection to 1%
  damped_limit,               ///< measured, but only the scene's damping makes the scheme stable
  unconditional,              ///< implicit Euler: stable at 100× the leapfrog limit
  unstable_at_large_h,        ///< implicit Euler: unstable at 100× the leapfrog limit
  unstable_at_every_h,        ///< no step to find: undamped springs gain energy every step
  unstable_at_every_h_tried,  ///< unstable down to 4⁻⁶ of the guess
  no_limit_found,             ///< stable up to 4⁶ × the guess
};

/// The finding in a few words, for the plot where a number is missing: "" for `limit`, else
/// "stable only with damping", "no limit", "unstable at large h", "unstable at every h",
/// "unstable at every h tried" or "no limit found".
const char* stability_label(StabilityFinding finding);

/// One row of stability.csv.
struct StabilityRow {
  Integrator integrator = Integrator::semi_implicit_euler;  ///< the scheme
  /// s, with the damping (damped_stable_step); none for a scheme without a limit
  std::optional<double> predicted;
  std::optional<double> undamped;  ///< s, from ω_max alone (stable_step); none without a limit
  std::optional<double> measured;  ///< s; the largest step found stable
  std::optional<double> unstable;  ///< s; the smallest step found unstable (≤ 1.01 × measured)
  StabilityFinding finding = StabilityFinding::limit;  ///< what was found
  std::string note;  ///< one line about the finding (may be empty)
};

/// A study of one scene: ω_max and the reference motion are computed once, then each scheme is
/// measured by measure(). Every trial starts from the scene's initial state perturbed by a
/// deterministic 1e-6 of its size, and lasts `periods` periods of the fastest mode (at most
/// 2e5 steps).
class StabilityStudy {
 public:
  /// Computes ω_max (power iteration) and the reference pair (rk4 at 1/8 of its limit). Throws
  /// std::invalid_argument when the network has no stiffness (ω_max = 0): every step is stable.
  /// `scene` must outlive the study.
  explicit StabilityStudy(const scene::Scene& scene, int periods = 100);

  /// ω_max of the scene's initial state, rad/s.
  const OmegaMax& omega() const { return omega_; }
  /// The scheme's largest stable step, measured, and the ones predicted with and without damping.
  StabilityRow measure(Integrator integrator) const;

 private:
  const scene::Scene* scene_;
  int periods_;
  OmegaMax omega_;
  double reference_ = 0.0;  ///< largest perturbation of the reference pair, m
};

}  // namespace ressort::compare
