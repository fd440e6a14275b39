#pragma once
// Conversions between Bullet's btVector3 (float64 build: btScalar is double, so exact) and Eigen.

#include <LinearMath/btVector3.h>

#include <Eigen/Core>

namespace ressort::bullet::detail {

inline btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

}  // namespace ressort::bullet::detail
