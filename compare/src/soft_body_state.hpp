#pragma once
// Private to ressort::compare: reading a btSoftBody's node states and link rest lengths, the same
// way for the deformable and the classic world.

#include <BulletSoftBody/btSoftBody.h>

#include <Eigen/Core>
#include <vector>

namespace ressort::compare::detail {

/// Node positions m_x (m) and velocities m_v (m/s) into 3×N matrices.
inline void read_nodes(const btSoftBody& body, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v) {
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    const btSoftBody::Node& node = body.m_nodes[i];
    x.col(i) = Eigen::Vector3d(node.m_x.x(), node.m_x.y(), node.m_x.z());
    v.col(i) = Eigen::Vector3d(node.m_v.x(), node.m_v.y(), node.m_v.z());
  }
}

/// Rest length m_rl of every link, m, in link order.
inline std::vector<double> link_rest_lengths(const btSoftBody& body) {
  std::vector<double> rl;
  rl.reserve(static_cast<std::size_t>(body.m_links.size()));
  for (int k = 0; k < body.m_links.size(); ++k) rl.push_back(body.m_links[k].m_rl);
  return rl;
}

}  // namespace ressort::compare::detail
