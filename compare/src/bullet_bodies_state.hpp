#pragma once
// Private to ressort::compare: a soft body's node states read back into its columns of the
// scene's numbering (compare/README.md §15), for both worlds.

#include <BulletSoftBody/btSoftBody.h>

#include <Eigen/Core>

namespace ressort::compare::detail {

/// Node positions m_x (m) and velocities m_v (m/s) of `body` into the columns first … first +
/// n − 1 of the 3×N matrices x and v (n its nodes, first its node 0 in the scene's numbering).
inline void read_body_nodes(const btSoftBody& body, int first, Eigen::Matrix3Xd& x,
                            Eigen::Matrix3Xd& v) {
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    const btSoftBody::Node& node = body.m_nodes[i];
    x.col(first + i) = Eigen::Vector3d(node.m_x.x(), node.m_x.y(), node.m_x.z());
    v.col(first + i) = Eigen::Vector3d(node.m_v.x(), node.m_v.y(), node.m_v.z());
  }
}

}  // namespace ressort::compare::detail
