#pragma once
/// \file
/// The jelly game's course as data: platforms (boxes, some moving), the curtain, the flag on its
/// pole, the wind's gusts and where the jelly starts. The course runs along +x, y is up, and the
/// camera looks at it from +z (tools/game/README.md).

#include <Eigen/Core>
#include <vector>

#include "ressort/collider.hpp"

namespace ressort::game {

/// A box the jelly lands on. It moves as center + amplitude · sin(2π t / period + phase).
struct Platform {
  Box box;                                              ///< its shape at rest (m)
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  ///< m; zero: it does not move
  double period = 4.0;                                  ///< s (> 0)
  double phase = 0.0;                                   ///< rad
  bool target = false;  ///< the platform the jelly must come to rest on
  bool moves() const { return !amplitude.isZero(); }
};

/// A hanging cloth pinned along its top edge, across the course (in a plane x = const).
struct Curtain {
  Eigen::Vector3d top_left = Eigen::Vector3d(2.6, 1.45, -0.45);  ///< first pinned particle, m
  double width = 0.9;                                            ///< along +z, m
  double height = 1.0;                                           ///< hanging down −y, m
  int columns = 12;                                              ///< particles across
  int rows = 12;                                                 ///< particles down
  double mass = 0.12;                                            ///< kg
  double stiffness = 400.0;  ///< structural and shear k, N/m (bending k / 5)
  double damping = 0.05;     ///< c, N·s/m
};

/// A small cloth pinned along its edge at a pole (a capsule collider), flying in the wind.
struct Flag {
  Eigen::Vector3d pole_foot = Eigen::Vector3d(6.85, 0.1, -0.3);  ///< m
  double pole_height = 1.3;                                      ///< m
  double pole_radius = 0.025;                                    ///< m
  double width = 0.45;                                           ///< along the wind (+x), m
  double height = 0.3;                                           ///< along the pole, m
  int columns = 9;                                               ///< particles along the width
  int rows = 6;                                                  ///< particles along the pole
  double mass = 0.04;                                            ///< kg
  double stiffness = 200.0;                                      ///< N/m
  double damping = 0.02;                                         ///< N·s/m
};

/// The wind, gusting: velocity = mean + gust ⊙ sin(2π t / gust_period ⊙ (1, 0.7, 1.3)).
struct Gusts {
  Eigen::Vector3d mean = Eigen::Vector3d(3.5, 0.0, 0.8);  ///< m/s
  Eigen::Vector3d gust = Eigen::Vector3d(1.5, 0.3, 1.0);  ///< m/s
  double gust_period = 3.0;                               ///< s (> 0)
  double density = 1.2;                                   ///< ρ, kg/m³
};

/// The jelly the player flings.
struct Jelly {
  Eigen::Vector3d start = Eigen::Vector3d(0.0, 0.27, 0.0);  ///< centre at rest on the start, m
  double side = 0.3;                                        ///< cube side, m
  int lattice = 4;                                          ///< particles along a side (≥ 2)
  double mass = 1.0;                                        ///< kg
  double stiffness = 3000.0;                                ///< every spring's k, N/m
  double damping = 1.0;                                     ///< c, N·s/m
};

/// How a fling answers the mouse: Δv = −gain · pull, |Δv| ≤ max_speed.
struct Sling {
  double gain = 9.0;       ///< 1/s: a pull of 0.5 m gives 4.5 m/s
  double max_speed = 7.5;  ///< m/s
};

/// Everything the game builds its world from.
struct Course {
  std::vector<Platform> platforms;
  Curtain curtain;
  Flag flag;
  Gusts gusts;
  Jelly jelly;
  Sling sling;
  Surface platform_surface{1.0, 0.8, 0.1};  ///< μs, μd, e of every platform and the pole
  double fall_height = -1.5;                ///< m: a jelly whose centre drops below it starts again
  double rest_time = 0.5;                   ///< s at rest on the target that count as reaching it
};

/// The shipped course: a start, a platform rising and sinking, the curtain over the gap after
/// it, a platform sliding to and fro, and the target with the flag.
Course default_course();

}  // namespace ressort::game
