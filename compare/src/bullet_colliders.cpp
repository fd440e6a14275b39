#include "bullet_colliders.hpp"

#include <Eigen/Geometry>
#include <variant>

#include "bullet_plugin/vectors.hpp"

namespace ressort::compare::detail {

namespace {

using bullet::detail::bt;

/// The rotation taking the local +y axis to the unit vector `axis`.
btQuaternion y_to(const Eigen::Vector3d& axis) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), axis.normalized());
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

btQuaternion from_matrix(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace

StaticColliders::StaticColliders(btDiscreteDynamicsWorld& world,
                                 const std::vector<Collider>& colliders,
                                 const std::vector<double>& friction, const Eigen::Vector3d& centre,
                                 double size)
    : world_(world) {
  for (std::size_t c = 0; c < colliders.size(); ++c) {
    btTransform pose;
    pose.setIdentity();
    std::unique_ptr<btCollisionShape> shape;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Plane>) {
            // A box 1 m thick under the plane, 100× the scene wide (≥ 100 m), centred under
            // the scene's centre projected on the plane.
            const double half_width = std::max(100.0, 100.0 * size), half_thickness = 1.0;
            shape = std::make_unique<btBoxShape>(btVector3(half_width, half_thickness, half_width));
            const Eigen::Vector3d foot = centre - (s.normal.dot(centre) - s.offset) * s.normal;
            pose.setOrigin(bt(foot - half_thickness * s.normal));
            pose.setRotation(y_to(s.normal));
          } else if constexpr (std::is_same_v<T, Sphere>) {
            shape = std::make_unique<btSphereShape>(s.radius);
            pose.setOrigin(bt(s.center));
          } else if constexpr (std::is_same_v<T, Box>) {
            shape = std::make_unique<btBoxShape>(bt(s.half_extents));
            pose.setOrigin(bt(s.center));
            pose.setRotation(from_matrix(s.rotation));
          } else {  // Capsule: btCapsuleShape lies along its local y axis
            const Eigen::Vector3d axis = s.b - s.a;
            shape = std::make_unique<btCapsuleShape>(s.radius, axis.norm());
            pose.setOrigin(bt(0.5 * (s.a + s.b)));
            if (axis.norm() > 0.0) pose.setRotation(y_to(axis));
          }
        },
        colliders[c].shape);
    auto motion = std::make_unique<btDefaultMotionState>(pose);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, motion.get(), shape.get());
    auto body = std::make_unique<btRigidBody>(info);
    body->setFriction(friction[c]);
    body->setRestitution(0.0);
    world_.addRigidBody(body.get());
    shapes_.push_back(std::move(shape));
    motion_states_.push_back(std::move(motion));
    bodies_.push_back(std::move(body));
  }
}

StaticColliders::~StaticColliders() {
  for (auto& body : bodies_) world_.removeRigidBody(body.get());
}

}  // namespace ressort::compare::detail
