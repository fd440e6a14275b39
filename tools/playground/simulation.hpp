#pragma once
/// \file
/// The scene being played: its World, the values the panel changes, and what the panel shows
/// (energy history, the guard's events, the stability warning). Only the engine's and the scene
/// loader's public API is used, as a game would.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ressort/integrator.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/world.hpp"

namespace ressort::playground {

class InputRecorder;

/// What the panel can change. Every field is applied to the live world through the World API's
/// runtime setters (engine/README.md §12); none of them needs a rebuild. Reset rebuilds the world
/// from the scene and applies these again.
struct Params {
  Integrator integrator = Integrator::semi_implicit_euler;
  double dt = 1e-3;              ///< internal step h, s
  int max_substeps = 8;          ///< internal steps per frame at most
  double stiffness_scale = 1.0;  ///< × every spring's k of the scene (dimensionless)
  double damping_scale = 1.0;    ///< × every spring's c of the scene (dimensionless)
  double drag = 0.0;             ///< viscous drag ν of every body, N·s/m
  bool gravity_on = true;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, -9.81, 0.0);  ///< m/s²
  bool wind_on = false;
  Eigen::Vector3d wind = Eigen::Vector3d(3.0, 0.0, 2.0);  ///< air velocity, m/s
  double wind_density = 1.2;                              ///< ρ, kg/m³
  bool reset_on_blow_up = true;  ///< BlowUpPolicy::reset_body (a game) instead of refuse

  bool operator==(const Params&) const = default;
};

/// One line for the panel's event list.
struct EventLine {
  std::int64_t frame = 0;
  std::string text;
};

/// Loads a scene, or a bare mesh as a cloth hanging in a scene of its own, and plays it.
class Simulation {
 public:
  /// Throws scene::SceneError (or a mesh error) for a bad file: the caller prints what() and
  /// exits 2. A mesh (not .json) becomes a cloth of 1 kg with default springs under gravity
  /// above a floor; `sets` apply to either.
  Simulation(const std::filesystem::path& file, const std::vector<std::string>& sets);

  const scene::Scene& scene() const { return scene_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  const Params& params() const { return params_; }

  /// Applies what differs from the current parameters through the World API.
  void set_params(const Params& params);
  /// Rebuilds the world from the scene (initial state), with the current parameters.
  void reset();
  /// One frame of `frame_dt` s (step(frame_dt)), unless paused; collects events and energy.
  void frame(double frame_dt);
  /// Exactly one internal step h (the panel's "step" while paused).
  void single_step();

  /// The mouse grab (World::grab, move_grab, release), through here so a recording has them.
  std::optional<SurfaceHit> grab(const Ray& ray, double stiffness, double damping);
  void move_grab(const Eigen::Vector3d& target);
  void release();

  /// Every input from now on is also written to `recorder` (null: none); not owned.
  void record_to(InputRecorder* recorder) { recorder_ = recorder; }
  /// Frames and single steps played since the start (resets included).
  std::int64_t played() const { return played_; }

  bool paused = false;

  std::int64_t frames() const { return frames_; }
  /// Total energy of every body after each frame, J (the last few hundred frames).
  const std::vector<float>& energy_history() const { return energy_; }
  /// The guard's refusals and resets, newest last (bounded).
  const std::deque<EventLine>& events() const { return events_; }
  /// Fraction of the last ~second of frame time that max_substeps dropped (0–1): the world runs
  /// slower than real time when it is above 0.
  double dropped_fraction() const { return dropped_fraction_; }
  /// The predicted stability warning for the current parameters, or empty.
  const std::string& stability_warning() const { return warning_; }
  /// The world's status line when it refuses to step (BlowUpPolicy::refuse), or empty.
  std::string refusal() const;
  /// Bounds of the scene's initial positions, m (to frame the camera).
  Eigen::AlignedBox3d initial_bounds() const;

 private:
  void apply_all();
  void record_after_step();
  void update_warning();

  scene::Scene scene_;
  World world_;
  Params params_;
  std::int64_t frames_ = 0;
  std::vector<float> energy_;
  std::deque<EventLine> events_;
  std::string warning_;
  double dropped_fraction_ = 0.0;
  InputRecorder* recorder_ = nullptr;
  std::int64_t played_ = 0;
};

}  // namespace ressort::playground
