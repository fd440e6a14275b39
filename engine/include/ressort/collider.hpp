#pragma once
/// \file
/// Static (or uniformly moving) supports a network can rest on, slide on and bounce off: planes
/// (floors, walls, inclines), spheres, oriented boxes and capsules, each with Coulomb friction
/// (separate static and dynamic coefficients) and restitution (course: "réaction du support",
/// "frottement statique et dynamique").

#include <Eigen/Core>
#include <variant>

namespace ressort {

/// Half-space boundary {x : n·x = offset}; the free side is n·x > offset.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< unit outward normal n
  double offset = 0.0;                                ///< n·x on the plane, m
};

/// A solid ball.
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m
  double radius = 1.0;                               ///< m (> 0)
};

/// A solid oriented box: world point = rotation · local + center, |local_k| ≤ half_extents_k.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();               ///< m
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.5);  ///< m (> 0)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();         ///< orthonormal, local → world
};

/// A solid capsule: the points within `radius` of the segment [a, b].
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();   ///< segment end, m
  Eigen::Vector3d b = Eigen::Vector3d::UnitY();  ///< segment end, m
  double radius = 0.5;                           ///< m (> 0)
};

/// Contact behaviour of a collider's surface.
struct Surface {
  double static_friction = 0.0;  ///< μs (≥ μd): a resting particle stays while |T| ≤ μs |N|
  double dynamic_friction = 0.0;  ///< μd (≥ 0): a sliding particle feels μd |N| against its motion
  double restitution = 0.0;       ///< e in [0, 1]: normal speed after impact = e · speed before
};

/// One collider: a shape, its surface, and an optional constant velocity (a kinematic support;
/// its shape at time t is the t = 0 shape translated by velocity · t).
struct Collider {
  std::variant<Plane, Sphere, Box, Capsule> shape;     ///< geometry at t = 0
  Surface surface;                                     ///< friction and restitution
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s
};

/// Where a point is relative to a collider's surface.
struct SurfaceDistance {
  double distance;         ///< signed distance to the surface, m (negative: inside the solid)
  Eigen::Vector3d normal;  ///< outward unit normal at the nearest surface point
};

/// The signed distance from x to `c`'s surface at t = 0 (its shape as defined, before it moves):
/// x − distance · normal is the nearest surface point. Scenes use it to find bodies that start
/// inside a collider (engine/README.md §8, "Starting inside a collider").
SurfaceDistance surface_distance(const Collider& c, const Eigen::Vector3d& x);

/// The plane through `point` with unit normal `normal`.
inline Plane plane_through(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  return Plane{n, n.dot(point)};
}

/// An incline through the origin rising towards −x at `angle` (rad) about the z axis: normal
/// (sin α, cos α, 0); downhill is (cos α, −sin α, 0). angle = 0 is the floor y = 0.
Plane incline(double angle);

}  // namespace ressort
