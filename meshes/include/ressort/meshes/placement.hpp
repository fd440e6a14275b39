#pragma once
/// \file
/// Where a mesh file's coordinates land in the scene: up-axis conversion, units, scale, rotation
/// and translation, applied in that order.

#include <Eigen/Geometry>
#include <optional>
#include <string_view>

namespace ressort::meshes {

/// The axis that points up in the file. Ressort scenes are y-up; a z-up file (Blender's own
/// axes, CAD, the bullet3 cloth) is turned so its +z becomes +y.
enum class UpAxis {
  y,  ///< already y-up: no change
  z,  ///< z-up: rotate −90° about x, (x, y, z) → (x, z, −y)
  x,  ///< x-up: rotate +90° about z, (x, y, z) → (−y, x, z)
};

/// How the file's coordinates map to scene coordinates (m). A file point p becomes
/// translation + R · (units · scale · U p), where U is the up-axis rotation and R the rotation.
struct Placement {
  UpAxis up_axis = UpAxis::y;  ///< the file's up axis
  double units = 1.0;          ///< metres per file unit (0.01 for a file in cm), m
  double scale = 1.0;          ///< extra uniform scale factor, dimensionless (> 0)
  /// Rotation as angles about the scene's x, then y, then z axes (R = Rz Ry Rx), degrees.
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< m
};

/// The affine map of `placement`: scene point (m) = map · file point.
Eigen::Affine3d placement_transform(const Placement& placement);

/// Metres per unit for a unit name: "m", "cm", "mm", "km", "in", "ft"; nothing if unknown.
std::optional<double> unit_length(std::string_view name);

/// The up axis called "x", "y" or "z"; nothing otherwise.
std::optional<UpAxis> up_axis_from_name(std::string_view name);

}  // namespace ressort::meshes
