#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace ressort::playground {
namespace {

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

}  // namespace

void OrbitCamera::frame(const Eigen::AlignedBox3d& box) {
  if (box.isEmpty()) return;
  target = box.center();
  // 10% margin; a flat or point-like scene still gets 1 m of view.
  const double radius = std::max(0.5 * box.diagonal().norm(), 0.5);
  distance = 1.1 * radius / std::sin(fov_y / 2.0);
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
  constexpr double radians_per_px = 0.008;
  yaw -= dx_px * radians_per_px;
  pitch = std::clamp(pitch + dy_px * radians_per_px, -1.55, 1.55);  // never over the pole
}

void OrbitCamera::pan(double dx_px, double dy_px, int viewport_height) {
  // One pixel moves the target by the size of a pixel at the target's depth.
  const double metres_per_px =
      2.0 * distance * std::tan(fov_y / 2.0) / std::max(viewport_height, 1);
  const Eigen::Vector3d forward = (target - eye()).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  target += (-dx_px * right + dy_px * up) * metres_per_px;
}

void OrbitCamera::zoom(double wheel_steps) {
  distance = std::clamp(distance * std::pow(0.9, wheel_steps), 1e-3, 1e6);
}

Eigen::Vector3d OrbitCamera::eye() const {
  const Eigen::Vector3d offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                               std::cos(pitch) * std::cos(yaw));
  return target + distance * offset;
}

Eigen::Matrix4f OrbitCamera::view_projection(double aspect) const {
  // near/far relative to the distance keep the depth buffer's precision where the scene is.
  const Eigen::Matrix4d vp = perspective(fov_y, aspect, 0.01 * distance, 100.0 * distance) *
                             look_at(eye(), target, Eigen::Vector3d::UnitY());
  return vp.cast<float>();
}

Ray OrbitCamera::ray_through(double x_px, double y_px, int width, int height) const {
  const double aspect = static_cast<double>(width) / std::max(height, 1);
  const Eigen::Matrix4d inverse = view_projection(aspect).cast<double>().inverse();
  const double nx = 2.0 * x_px / width - 1.0;
  const double ny = 1.0 - 2.0 * y_px / height;
  const Eigen::Vector4d a = inverse * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  const Eigen::Vector4d b = inverse * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  Ray ray;
  ray.origin = a.head<3>() / a.w();
  ray.direction = (b.head<3>() / b.w() - ray.origin).normalized();
  return ray;
}

}  // namespace ressort::playground
