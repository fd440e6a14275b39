#include "ressort/meshes/placement.hpp"

#include <cmath>
#include <numbers>

namespace ressort::meshes {

namespace {
// Rotation by `degrees` about a coordinate axis. Quarter turns are exact: cos(π/2) evaluates to
// 6e-17, which would lift a flat cloth turned upright out of its plane by ~1e-16 m and seed an
// out-of-plane buckling that no other engine sees (the Bullet comparison diverges from it).
Eigen::Matrix3d axis_rotation(double degrees, const Eigen::Vector3d& axis) {
  const double quarter_turns = degrees / 90.0;
  if (quarter_turns == std::round(quarter_turns)) {
    const int q = static_cast<int>(std::fmod(std::fmod(quarter_turns, 4.0) + 4.0, 4.0));
    const double c = q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0;
    const double s = q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0;
    Eigen::Matrix3d cross;  // [axis]×
    cross << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    return c * Eigen::Matrix3d::Identity() + s * cross + (1.0 - c) * axis * axis.transpose();
  }
  return Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis).toRotationMatrix();
}
}  // namespace

Eigen::Affine3d placement_transform(const Placement& placement) {
  // Up-axis first, so rotation and translation are written in the scene's y-up frame.
  Eigen::Matrix3d up = Eigen::Matrix3d::Identity();
  switch (placement.up_axis) {
    case UpAxis::y:
      break;
    case UpAxis::z:  // (x, y, z) → (x, z, −y)
      up << 1, 0, 0, 0, 0, 1, 0, -1, 0;
      break;
    case UpAxis::x:  // (x, y, z) → (−y, x, z)
      up << 0, -1, 0, 1, 0, 0, 0, 0, 1;
      break;
  }
  const Eigen::Matrix3d rotation =
      axis_rotation(placement.rotation_deg.z(), Eigen::Vector3d::UnitZ()) *
      axis_rotation(placement.rotation_deg.y(), Eigen::Vector3d::UnitY()) *
      axis_rotation(placement.rotation_deg.x(), Eigen::Vector3d::UnitX());
  Eigen::Affine3d map = Eigen::Affine3d::Identity();
  map.linear() = rotation * (placement.units * placement.scale) * up;
  map.translation() = placement.translation;
  return map;
}

std::optional<double> unit_length(std::string_view name) {
  if (name == "m") return 1.0;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  if (name == "km") return 1000.0;
  if (name == "in") return 0.0254;
  if (name == "ft") return 0.3048;
  return std::nullopt;
}

std::optional<UpAxis> up_axis_from_name(std::string_view name) {
  if (name == "x") return UpAxis::x;
  if (name == "y") return UpAxis::y;
  if (name == "z") return UpAxis::z;
  return std::nullopt;
}

}  // namespace ressort::meshes
