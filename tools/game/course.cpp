#include "course.hpp"

namespace ressort::game {
namespace {

Platform platform(double x, double top, double half_x, double half_z = 0.45) {
  Platform p;
  constexpr double half_y = 0.1;
  p.box.half_extents = Eigen::Vector3d(half_x, half_y, half_z);
  p.box.center = Eigen::Vector3d(x, top - half_y, 0.0);
  return p;
}

}  // namespace

Course default_course() {
  Course course;
  // Gaps of about 1 m and steps of 0.2–0.4 m: each is one fling of 3–5 m/s for a jelly 0.3 m
  // across (range v² sin 2θ / g: 5 m/s at 45° carries 2.5 m on the flat).
  course.platforms.push_back(platform(0.0, 0.1, 0.5));
  Platform rising = platform(1.7, 0.35, 0.45);
  rising.amplitude = Eigen::Vector3d(0.0, 0.15, 0.0);
  rising.period = 5.0;
  course.platforms.push_back(rising);
  course.platforms.push_back(platform(3.55, 0.2, 0.55));  // behind the curtain (x = 2.6)
  Platform sliding = platform(5.0, 0.45, 0.35);
  sliding.amplitude = Eigen::Vector3d(0.3, 0.0, 0.0);
  sliding.period = 4.0;
  sliding.phase = 1.0;
  course.platforms.push_back(sliding);
  Platform target = platform(6.5, 0.1, 0.55);
  target.target = true;
  course.platforms.push_back(target);
  return course;
}

}  // namespace ressort::game
