#pragma once
/// \file
/// The reference every run is measured against: the scene's exact solution when it has one,
/// otherwise ressort's rk4 at a step fine enough that halving it changes the result by less
/// than a tenth of the smallest error reported (compare/README.md §8).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ressort/compare/metrics.hpp"
#include "ressort/compare/stop.hpp"
#include "ressort/model.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/state.hpp"
#include "ressort/world.hpp"

namespace ressort::compare {

/// A run sampled at the frames of frame_steps(): positions (3×N, m), times (s), energies (J).
/// Shorter than the schedule when the run stopped early (`failure` says why).
struct Trajectory {
  std::vector<double> t;            ///< s
  std::vector<Eigen::Matrix3Xd> x;  ///< m, one 3×N matrix per frame
  std::vector<double> energy;       ///< total energy, J
  std::string failure;              ///< empty if the run reached its end
};

/// A closed-form solution: the state (x in m, v in m/s) at time t (s).
struct AnalyticSolution {
  std::string description;               ///< one line, e.g. "x1(t) = 1 + 0.1 cos(10 t) m"
  std::function<State(double t)> state;  ///< exact state at t
};

/// The exact solution of the scenes that have one, recognised by structure:
/// - a linear oscillator: one free particle on one spring to a pinned one, starting with its
///   velocity along the spring, nothing else acting (no gravity, drag, loads, colliders), and
///   never reaching the pinned end (or L0 = 0, where the force is linear everywhere): damped
///   or not, under-, critically or over-damped (engine/README.md §5);
/// - uniform acceleration: no springs, gravitation, drag or colliders: x = x0 + v0 t + ½ a t²
///   with a = g + F/m (engine/README.md §7, free fall).
/// Nothing otherwise.
std::optional<AnalyticSolution> analytic_solution(const Model& model, const State& initial,
                                                  double duration);

/// The exact solution sampled at `steps` × h, with ressort's energy of each exact state.
Trajectory sample_analytic(const AnalyticSolution& solution, const Model& model,
                           const std::vector<std::int64_t>& steps, double h);

/// ressort's rk4 with step h / `refine` (refine ≥ 1), sampled at `steps` × h. `settings` gives
/// the guard and solver; the integrator and step are replaced. `stop` is polled after each
/// frame (Stopped is thrown when it answers true).
Trajectory rk4_trajectory(const Model& model, const State& initial, const WorldSettings& settings,
                          double h, std::int64_t refine, const std::vector<std::int64_t>& steps,
                          const StopRequest& stop = {});

/// The same for a scene, in its world (scene::make_world: its bodies and their contacts),
/// sampled in the scene's numbering; for a scene of one body without collisions, the Model
/// overload on scene.model and scene.initial, bit for bit.
Trajectory rk4_trajectory(const scene::Scene& scene, const WorldSettings& settings, double h,
                          std::int64_t refine, const std::vector<std::int64_t>& steps,
                          const StopRequest& stop = {});

/// What a reference is.
enum class ReferenceKind {
  analytic,  ///< the scene's closed-form solution
  rk4,       ///< ressort's rk4 at a fine step
  none,      ///< no reference (the rk4 reference failed): errors are not measured
};

/// The name written in outputs: "analytic", "rk4" or "none".
const char* reference_kind_name(ReferenceKind kind);

/// The reference of a comparison, and how it was obtained.
struct Reference {
  ReferenceKind kind = ReferenceKind::none;  ///< analytic or rk4
  std::string description;  ///< one line for the report: which solution or which step, why
  double dt = 0.0;          ///< rk4 step, s (0 for the analytic solution)
  /// rk4: max over frames of the RMS distance between the steps dt and dt / 2, relative to D.
  double halving_change = 0.0;
  /// rk4: the smallest run error it was checked against (max over frames of rms_error).
  double smallest_error = 0.0;
  bool converged = true;  ///< rk4: halving_change < smallest_error / 10 was reached
  Trajectory trajectory;  ///< the reference itself
};

/// ressort's rk4 refined until halving its step changes it by less than a tenth of the smallest
/// error of the runs against it: starts at h / 2^j with the smallest j ≥ 1 whose step is at most
/// 0.9 of rk4's stable step for the initial ω_max, then halves while the criterion fails, up
/// to `max_refine` (a power of two). `smallest_error(candidate)` returns the smallest run error
/// against a candidate reference. A halving change below 1e-13 of D is round-off and accepted.
/// No refinement is started that would take the total past `budget` seconds of wall time; the
/// description then says the reference did not converge. Its runs poll `stop` after each frame
/// and throw Stopped when it answers true.
Reference rk4_reference(const Model& model, const State& initial, const WorldSettings& settings,
                        double h, const std::vector<std::int64_t>& steps, const ErrorNorm& norm,
                        const std::function<double(const Trajectory&)>& smallest_error,
                        std::int64_t max_refine = 256, double budget = 30.0,
                        const StopRequest& stop = {});

/// The same for a scene, in its world (scene::make_world), ω_max the largest of its bodies'.
Reference rk4_reference(const scene::Scene& scene, const WorldSettings& settings, double h,
                        const std::vector<std::int64_t>& steps, const ErrorNorm& norm,
                        const std::function<double(const Trajectory&)>& smallest_error,
                        std::int64_t max_refine = 256, double budget = 30.0,
                        const StopRequest& stop = {});

}  // namespace ressort::compare
