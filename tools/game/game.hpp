#pragma once
/// \file
/// The jelly game's logic, without any drawing: the course's world, the mouse's fling, the
/// moving platforms and gusts, the score, and the record of every input (game_log.hpp). A test
/// runs it without GL; the window and the headless mode draw it (game_view.hpp). Only the
/// engine's public headers are used, as a game embedding it would (README.md, "Jelly game").

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "course.hpp"
#include "ressort/world.hpp"

namespace ressort::playground {
class InputRecorder;
}

namespace ressort::game {

/// How the run is going.
struct Score {
  int flings = 0;        ///< flings made since the start or the last reset
  int falls = 0;         ///< times the jelly fell off the course and started again
  int blow_ups = 0;      ///< steps the guard refused and reset (BlowUpPolicy::reset_body)
  bool reached = false;  ///< the jelly came to rest on the target
  double time = 0.0;     ///< s of game time until the target was reached (or so far)
  /// 1000, less 100 per fling after the first, 200 per fall and 10 per whole second, at least 0.
  int points() const;
};

/// The internal step and integrator: implicit Euler at h = 1/240 s, four steps a 60 Hz frame,
/// stable at any h (engine/README.md §3.9). The bodies' ω_max (World::omega_max) is 1612 rad/s
/// for the jelly, 1989 for the curtain and 1440 for the flag: h ω_max = 6.0–8.3, where
/// semi-implicit Euler would need h < 2 / ω_max ≈ 1.0 ms (17 steps a frame, and a smaller h
/// still with the springs' damping, §6.1). A refused step resets that body only (reset_body).
WorldSettings game_settings();

class Game {
 public:
  explicit Game(Course course = default_course());

  // --- Inputs (each recorded when record_to has a recorder) ---------------------------------

  /// A mouse press along `ray`: if it hits the jelly, aiming starts from the hit point. Returns
  /// whether it did.
  bool press(const Ray& ray);
  /// The mouse moved while pressed: the pull is from the press point to where `ray` meets the
  /// vertical plane through it (z = const). Nothing when not aiming.
  void drag(const Ray& ray);
  /// The mouse released: the fling, Δv = −gain · pull (at most max_speed) given to the whole
  /// jelly through World::apply_impulse, if it touches a platform; counted in the score.
  void release();
  /// Everything back to the start: a new world, the score cleared (the R key).
  void reset();
  /// One frame of `frame_dt` s: platforms and wind for this time, World::step(frame_dt), then
  /// falls, blow-ups and the target.
  void frame(double frame_dt);

  /// Every input from now on is also written to `recorder` (null: none); not owned.
  void record_to(playground::InputRecorder* recorder) { recorder_ = recorder; }
  /// Frames played since the start (resets included).
  std::int64_t played() const { return played_; }

  // --- What a renderer shows -----------------------------------------------------------------

  const World& world() const { return world_; }
  const Course& course() const { return course_; }
  BodyId jelly() const { return jelly_; }
  BodyId curtain() const { return curtain_; }
  BodyId flag() const { return flag_; }
  /// The colliders as added (platforms in course order, then the curtain rod and the flag pole),
  /// and where each is now: the translation of its shape (m).
  const std::vector<Collider>& colliders() const { return collider_defs_; }
  std::vector<Eigen::Vector3d> collider_offsets() const;
  /// Index into colliders() of the target platform (−1 if the course has none).
  int target_collider() const { return target_index_; }
  /// The pull being aimed: from the press point to the mouse's point (m), if aiming.
  struct Aim {
    Eigen::Vector3d from = Eigen::Vector3d::Zero();
    Eigen::Vector3d to = Eigen::Vector3d::Zero();
  };
  std::optional<Aim> aim() const;
  /// The velocity change a release would give now (m/s), zero when not aiming.
  Eigen::Vector3d launch_velocity() const;
  const Score& score() const { return score_; }
  /// The jelly's centre of mass, m, and its mean velocity, m/s.
  Eigen::Vector3d jelly_centre() const;
  Eigen::Vector3d jelly_velocity() const;
  /// True if the jelly touched a platform in the last step (a fling is allowed).
  bool grounded() const;
  /// The latest guard messages, newest last (a few).
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  void build();
  void respawn_jelly();
  void place_colliders();
  Eigen::Vector3d platform_offset(const Platform& p, double t) const;
  void record(const std::string& line);

  Course course_;
  World world_;
  BodyId jelly_, curtain_, flag_;
  std::vector<Collider> collider_defs_;
  std::vector<ColliderId> collider_ids_;
  int target_index_ = -1;
  std::optional<Aim> aim_;
  Score score_;
  double rest_on_target_ = 0.0;  // s the jelly has rested on the target so far
  std::vector<std::string> messages_;
  playground::InputRecorder* recorder_ = nullptr;
  std::int64_t played_ = 0;
};

}  // namespace ressort::game
