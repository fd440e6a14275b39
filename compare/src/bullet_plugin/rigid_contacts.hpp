#pragma once
// Node–rigid contacts found by Bullet (btSoftBody::m_rcontacts), resolved on Ressort's nodes and
// on the rigid bodies, both ways (compare/README.md §16.3).

#include <BulletSoftBody/btSoftBody.h>

#include <Eigen/Core>

namespace ressort::bullet::detail {

/// Resolves `body`'s m_rcontacts for a step of h s: non-penetration and Coulomb friction by
/// sequential impulses (`iterations` Gauss–Seidel sweeps, accumulated impulses clamped, static
/// and kinematic rows first), on the nodes' velocities v (m/s, 3×nodes; `inverse_mass` 1/kg per
/// node, 0 for pins) and, opposite, on every dynamic btRigidBody (btRigidBody::applyImpulse at
/// the contact point). A node that a static object presses is held by it for the dynamic rows
/// (shock propagation), and their penetration is removed by moving the dynamic body alone (a
/// position pass of `iterations` sweeps; its world and interpolation transforms change),
/// compare/README.md §16.3. A node in contact with a static or kinematic object moves by h
/// times its velocity change. `impulse` (N·s, 3×nodes, zeroed here) receives the impulse each
/// node took. Returns the number of contacts resolved.
int resolve_rigid_contacts(btSoftBody& body, const Eigen::VectorXd& inverse_mass, double h,
                           int iterations, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v,
                           Eigen::Matrix3Xd& impulse);

}  // namespace ressort::bullet::detail
