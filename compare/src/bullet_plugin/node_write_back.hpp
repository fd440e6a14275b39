#pragma once
// Ressort's step written back into a btSoftBody so that Bullet's broad phase, its soft–rigid
// contact detection and anything reading m_nodes keep working (compare/README.md §16.1).

#include <BulletSoftBody/btSoftBody.h>

#include <Eigen/Core>

namespace ressort::bullet::detail {

/// What btSoftBody::predictMotion leaves behind, for a step of h s from `previous` to (x, v)
/// (3×nodes, m and m/s): m_sst (sdt, isdt, velmrg, radmrg, updmrg), each node's m_q = previous,
/// m_x, m_v, the bounds and the broad-phase box (updateBounds), the node tree's leaves and the
/// face tree's when it is built (self-collision), and empty m_rcontacts and m_scontacts.
void write_step(btSoftBody& body, double h, const Eigen::Matrix3Xd& previous,
                const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v);

/// Only m_x and m_v (after the contact solve; m_q, bounds and trees stay the step's).
void write_nodes(btSoftBody& body, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v);

}  // namespace ressort::bullet::detail
