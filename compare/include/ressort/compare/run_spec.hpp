#pragma once
/// \file
/// One run of a comparison: which engine and which scheme, and the names the command line and
/// the outputs use for it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ressort/compare/bullet_mode.hpp"
#include "ressort/integrator.hpp"
#include "ressort/world.hpp"

namespace ressort::compare {

/// The engine of a run.
enum class Engine {
  ressort,  ///< this project's World
  bullet,   ///< Bullet 3.24 (float64) through BulletNetwork
};

/// The name of ressort's implicit Euler linearized at x + h v (Bullet's variant,
/// ImplicitLinearization::predicted_position) in --integrators lists and outputs.
inline constexpr std::string_view kImplicitPredictedName = "implicit-euler-predicted";

/// One run: an engine and its scheme.
struct RunSpec {
  Engine engine = Engine::ressort;                          ///< which engine
  Integrator integrator = Integrator::semi_implicit_euler;  ///< ressort's integrator
  /// ressort's implicit Euler: Baraff–Witkin, or at x + h v (Bullet's variant)
  ImplicitLinearization linearization = ImplicitLinearization::baraff_witkin;
  BulletMode bullet = BulletMode::deformable_implicit;  ///< Bullet's world and scheme

  /// "ressort" or "bullet" (the engine column of the outputs).
  std::string engine_name() const;
  /// The scheme (the integrator column): an integrator name, "implicit-euler-predicted", or a
  /// Bullet mode name.
  std::string scheme_name() const;
  /// "<engine>:<scheme>", unique within a comparison (the run column).
  std::string id() const { return engine_name() + ":" + scheme_name(); }
};

/// Parses a comma-separated --integrators list: integrator names (all_integrators()) and
/// "implicit-euler-predicted". On error returns nothing and sets `error` to one line.
std::optional<std::vector<RunSpec>> parse_integrator_list(std::string_view list,
                                                          std::string& error);

/// Parses a comma-separated --bullet list of mode names ("deformable-implicit",
/// "deformable-explicit", "classic"), or "none" for no Bullet run. On error returns nothing and
/// sets `error` to one line.
std::optional<std::vector<RunSpec>> parse_bullet_list(std::string_view list, std::string& error);

}  // namespace ressort::compare
