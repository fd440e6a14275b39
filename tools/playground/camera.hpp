#pragma once
/// \file
/// An orbit camera: yaw and pitch about a target at a distance, perspective projection, and the
/// mouse ray through a pixel (for grabbing).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ressort/world.hpp"

namespace ressort::playground {

class OrbitCamera {
 public:
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< the point orbited, m
  double distance = 3.0;                             ///< from target to eye, m (> 0)
  double yaw = 0.35;                                 ///< about +y, rad (0: looking down −z)
  double pitch = 0.25;                               ///< above the horizontal, rad
  double fov_y = 0.785398;                           ///< vertical field of view, rad (45°)

  /// Places the target at the box's centre and backs off until its bounding sphere fits.
  void frame(const Eigen::AlignedBox3d& box);
  /// Mouse drags in pixels: orbit, pan (moves the target in the view plane), and zoom by wheel
  /// steps (each ×0.9 in distance).
  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, int viewport_height);
  void zoom(double wheel_steps);

  Eigen::Vector3d eye() const;
  /// View-projection (OpenGL clip space, column vectors) for a viewport of aspect w/h.
  Eigen::Matrix4f view_projection(double aspect) const;
  /// The ray from the eye through pixel (x, y) (origin top-left, y down) of a w × h viewport.
  Ray ray_through(double x_px, double y_px, int width, int height) const;
};

}  // namespace ressort::playground
