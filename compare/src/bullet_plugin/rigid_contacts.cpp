// The soft–rigid contact solve of the plugin (compare/README.md §16.3). From each RContact of
// m_rcontacts it reads the node (m_node), the rigid object (m_cti.m_colObj), the contact plane
// (m_cti.m_normal, pointing out of the rigid object, and m_cti.m_offset: the plane
// n·x + offset = 0 is the rigid surface grown by the soft body's margin) and computes the rest
// itself; Bullet's precomputed impulse terms m_c0–m_c4 belong to its position solver
// (PSolve_RContacts) and are not used.
#include "rigid_contacts.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btTransformUtil.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "body_mapping.hpp"
#include "vectors.hpp"

namespace ressort::bullet::detail {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

Eigen::Matrix3d eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m[r][c];
  return e;
}

// One node–rigid contact during the sweeps.
struct Row {
  int node = 0;
  btRigidBody* dynamic = nullptr;       // takes the opposite impulse; null: static or kinematic
  const btRigidBody* moving = nullptr;  // whose surface velocity the node sees (or null: at rest)
  Eigen::Vector3d normal;               // out of the rigid object, unit
  Eigen::Vector3d arm;                  // contact point − rigid centre of mass, m
  Eigen::Matrix3d mass_inverse;         // relative velocity change per unit impulse, 1/kg
  double normal_mass_inverse = 0.0;     // nᵀ K n, 1/kg
  double bias = 0.0;                    // normal separation speed that removes penetration, m/s
  double push = 0.0;                    // normal move of the node alone that removes penetration, m
  double friction = 0.0;                // μ
  double normal_impulse = 0.0;          // accumulated, N·s (≥ 0)
  Eigen::Vector3d tangent_impulse = Eigen::Vector3d::Zero();  // accumulated, N·s
  double push_impulse = 0.0;  // accumulated pseudo-impulse of the position pass, N·s (≥ 0)
};

// A dynamic body's pseudo-velocities in the position pass (compare/README.md §16.3).
struct Pseudo {
  btRigidBody* body = nullptr;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // rad/s
};

}  // namespace

int resolve_rigid_contacts(btSoftBody& body, const Eigen::VectorXd& inverse_mass, double h,
                           int iterations, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v,
                           Eigen::Matrix3Xd& impulse) {
  impulse.setZero(3, x.cols());
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(body.m_rcontacts.size()));
  for (int c = 0; c < body.m_rcontacts.size(); ++c) {
    const btSoftBody::RContact& contact = body.m_rcontacts[c];
    const btCollisionObject* object = contact.m_cti.m_colObj;
    if (object == nullptr || !object->hasContactResponse()) continue;  // triggers
    Row row;
    row.node = node_index(body, contact.m_node);
    const btRigidBody* rigid = btRigidBody::upcast(object);
    const bool is_dynamic =
        rigid != nullptr && !object->isStaticOrKinematicObject() && rigid->getInvMass() > 0;
    row.moving = rigid;
    row.dynamic = is_dynamic ? const_cast<btRigidBody*>(rigid) : nullptr;
    const double im = inverse_mass(row.node);
    const double imb = is_dynamic ? rigid->getInvMass() : 0.0;
    if (im + imb <= 0.0) continue;
    row.normal = eigen(contact.m_cti.m_normal);
    const Eigen::Vector3d point = x.col(row.node);
    row.arm = rigid != nullptr ? Eigen::Vector3d(point - eigen(rigid->getCenterOfMassPosition()))
                               : Eigen::Vector3d::Zero();
    row.mass_inverse = (im + imb) * Eigen::Matrix3d::Identity();
    if (is_dynamic) {
      const Eigen::Matrix3d r = skew(row.arm);
      row.mass_inverse -= r * eigen(rigid->getInvInertiaTensorWorld()) * r;
    }
    row.normal_mass_inverse = row.normal.dot(row.mass_inverse * row.normal);
    // Penetration into the margin band, removed over one step scaled by Bullet's own contact
    // hardness (kCHR for dynamic bodies, kKHR for static and kinematic ones, as
    // PSolve_RContacts), compare/README.md §16.3. Against a dynamic body as a separation speed
    // (bias), momentum both ways: its transform is integrated before the soft bodies'
    // constraints, so without it a resting body sinks by g h² per step (on a node that a static
    // object holds, the position pass below moves the body instead). Against a static or
    // kinematic object as a move of the node alone (push), no velocity: a separation speed there
    // would be kinetic energy given to the cloth at every step it rests on a floor.
    double depth = row.normal.dot(point) + contact.m_cti.m_offset;
    if (is_dynamic) {
      // Bullet found the contact against the body's pose before this step's integration, which
      // moved its surface here by h times the velocity it was integrated with (Bullet keeps
      // that velocity as the interpolation velocity). Without this the depth is one step
      // late, and removing it in one step (kCHR = 1) is a marginally stable feedback that gave
      // a ball rolling on a draped cloth energy (§16.3).
      const Eigen::Vector3d surface =
          eigen(rigid->getInterpolationLinearVelocity()) +
          eigen(rigid->getInterpolationAngularVelocity()).cross(row.arm);
      depth -= h * row.normal.dot(surface);
    }
    const double penetration = std::max(0.0, -depth);
    if (is_dynamic)
      row.bias = body.m_cfg.kCHR * penetration / h;
    else
      row.push = body.m_cfg.kKHR * penetration;
    // Bullet's combination for these contacts (CollideSDF_RS): kDF × the object's friction.
    row.friction = body.m_cfg.kDF * object->getFriction();
    rows.push_back(row);
  }
  if (rows.empty()) return 0;
  const Eigen::Matrix3Xd v_before = v;
  // Static and kinematic rows first in every sweep, so that a dynamic row knows whether a
  // static object holds its node (stable: each group keeps Bullet's order).
  std::stable_partition(rows.begin(), rows.end(),
                        [](const Row& row) { return row.dynamic == nullptr; });
  // For each node, the static or kinematic row pressing it hardest (largest accumulated normal
  // impulse > 0): the support that holds it (index into rows, −1: none).
  std::vector<int> support(static_cast<std::size_t>(x.cols()), -1);
  const auto support_of = [&](const Row& row) -> Row* {
    const int s = support[static_cast<std::size_t>(row.node)];
    return s < 0 ? nullptr : &rows[static_cast<std::size_t>(s)];
  };

  const auto relative_velocity = [&](const Row& row) -> Eigen::Vector3d {
    const Eigen::Vector3d surface = row.moving != nullptr
                                        ? eigen(row.moving->getVelocityInLocalPoint(bt(row.arm)))
                                        : Eigen::Vector3d::Zero();
    return v.col(row.node) - surface;
  };
  for (int sweep = 0; sweep < iterations; ++sweep) {
    for (Row& row : rows) {
      const double im = inverse_mass(row.node);
      // Shock propagation (compare/README.md §16.3): a dynamic body's row on a node that a
      // static object holds sees the node as part of that object, rigid along its normal s and,
      // while the node sticks to it (|J_t| < μ J_n), in every direction. The support's
      // reaction to the row's impulse j (−(s·j) s, and the tangential rest while sticking) is
      // solved with the row and added to the support's accumulated impulses, clamped as they
      // are: the heavy body's load reaches the static object in one row instead of a node's
      // mass worth of momentum per sweep.
      Row* const held = row.dynamic != nullptr ? support_of(row) : nullptr;
      const bool sticking =
          held != nullptr && held->tangent_impulse.norm() < held->friction * held->normal_impulse;
      Eigen::Matrix3d mass_inverse = row.mass_inverse;
      if (sticking)
        mass_inverse -= im * Eigen::Matrix3d::Identity();
      else if (held != nullptr)
        mass_inverse -= im * held->normal * held->normal.transpose();
      const auto apply = [&](const Eigen::Vector3d& j) {
        Eigen::Vector3d on_node = j;
        if (held != nullptr) {
          const Eigen::Vector3d& s = held->normal;
          const double normal = std::max(0.0, held->normal_impulse - s.dot(j));
          on_node += (normal - held->normal_impulse) * s;
          held->normal_impulse = normal;
          if (sticking) {
            Eigen::Vector3d tangent = held->tangent_impulse - (j - s * s.dot(j));
            const double limit = held->friction * held->normal_impulse;
            if (tangent.norm() > limit) tangent *= limit / tangent.norm();
            on_node += tangent - held->tangent_impulse;
            held->tangent_impulse = tangent;
          }
        }
        v.col(row.node) += im * on_node;
        impulse.col(row.node) += on_node;
        if (row.dynamic != nullptr) row.dynamic->applyImpulse(bt(-j), bt(row.arm));
      };
      // Normal: separation speed at least the bias, the accumulated impulse never pulling. A
      // held row's penetration is left to the position pass below.
      const double bias = held != nullptr ? 0.0 : row.bias;
      const double vn = row.normal.dot(relative_velocity(row));
      const double normal_mass_inverse =
          held != nullptr ? row.normal.dot(mass_inverse * row.normal) : row.normal_mass_inverse;
      const double total = std::max(0.0, row.normal_impulse + (bias - vn) / normal_mass_inverse);
      const double dn = total - row.normal_impulse;
      row.normal_impulse = total;
      apply(dn * row.normal);
      // Coulomb friction: the impulse that stops the tangential slip, its accumulated total
      // kept inside the cone |J_t| ≤ μ J_n (sticking inside, sliding at μ J_n on the edge).
      const Eigen::Vector3d vr = relative_velocity(row);
      const Eigen::Vector3d vt = vr - row.normal * row.normal.dot(vr);
      const double slip = vt.norm();
      if (slip > 0.0) {
        const Eigen::Vector3d t = vt / slip;
        Eigen::Vector3d tangent = row.tangent_impulse - (slip / t.dot(mass_inverse * t)) * t;
        const double limit = row.friction * row.normal_impulse;
        if (tangent.norm() > limit) tangent *= limit / tangent.norm();
        apply(tangent - row.tangent_impulse);
        row.tangent_impulse = tangent;
      }
      if (row.dynamic == nullptr) {
        int& s = support[static_cast<std::size_t>(row.node)];
        const int self = static_cast<int>(&row - rows.data());
        if (s == self && row.normal_impulse <= 0.0) s = -1;
        if (row.normal_impulse > 0.0 &&
            (s < 0 || rows[static_cast<std::size_t>(s)].normal_impulse < row.normal_impulse))
          s = self;
      }
    }
  }
  // Position pass for the held rows: their penetration is removed by moving the dynamic body
  // alone, with pseudo-velocities that change no momentum (Bullet's split impulse for rigid
  // contacts, here against a node that cannot give way). As a bias speed, the body would take
  // the whole separation speed as kinetic energy at every bump of a node (§16.3).
  std::vector<Pseudo> pseudo;
  std::vector<std::pair<Row*, std::size_t>> held;  // row, its body in pseudo
  for (Row& row : rows) {
    if (row.dynamic == nullptr || row.bias <= 0.0 || support_of(row) == nullptr) continue;
    std::size_t k = 0;
    while (k < pseudo.size() && pseudo[k].body != row.dynamic) ++k;
    if (k == pseudo.size()) pseudo.push_back({.body = row.dynamic});
    held.emplace_back(&row, k);
  }
  for (int sweep = 0; sweep < iterations && !held.empty(); ++sweep)
    for (auto& [row, k] : held) {
      Pseudo& p = pseudo[k];
      const Eigen::Matrix3d inertia_inverse = eigen(p.body->getInvInertiaTensorWorld());
      const Eigen::Matrix3d r = skew(row->arm);
      const Eigen::Matrix3d body_mass_inverse =
          p.body->getInvMass() * Eigen::Matrix3d::Identity() - r * inertia_inverse * r;
      const Eigen::Vector3d& n = row->normal;
      const double vn = -n.dot(p.v + p.w.cross(row->arm));
      const double total =
          std::max(0.0, row->push_impulse + (row->bias - vn) / n.dot(body_mass_inverse * n));
      const double d = total - row->push_impulse;
      row->push_impulse = total;
      p.v -= p.body->getInvMass() * d * n;
      p.w -= inertia_inverse * row->arm.cross(d * n);
    }
  for (const Pseudo& p : pseudo) {
    btTransform moved;
    btTransformUtil::integrateTransform(p.body->getWorldTransform(), bt(p.v), bt(p.w), h, moved);
    p.body->setWorldTransform(moved);
    p.body->setInterpolationWorldTransform(moved);
    p.body->updateInertiaTensor();
  }
  // Against static and kinematic objects the node also moves by h Δv (x' = x̃ + h Δv, the
  // semi-implicit Euler update of Ressort's own supports, README.md "Supports"), so that a
  // sticking node does not creep by h² times its tangential acceleration at every step. Against
  // a dynamic body the velocities alone change: moving resting nodes by h Δv puts an implicit
  // integrator's equilibrium h² a_contact away, 7% of the trampoline's sag of
  // compare/README.md §16.6 (and the body, integrated before this solve, would not follow).
  std::vector<bool> moved(static_cast<std::size_t>(x.cols()), false);
  for (const Row& row : rows) {
    if (row.dynamic != nullptr) continue;
    x.col(row.node) += row.push * row.normal;
    if (moved[static_cast<std::size_t>(row.node)]) continue;
    moved[static_cast<std::size_t>(row.node)] = true;
    x.col(row.node) += h * (v.col(row.node) - v_before.col(row.node));
  }
  return static_cast<int>(rows.size());
}

}  // namespace ressort::bullet::detail
