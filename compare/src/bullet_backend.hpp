#pragma once
// Private to ressort::compare: the Bullet worlds behind BulletNetwork. Only files in src/ include
// Bullet's headers (as SYSTEM headers, through the imported pkg-config target).

#include <cstdint>
#include <memory>
#include <vector>

#include "ressort/compare/bullet_network.hpp"

namespace ressort::compare::detail {

/// One Bullet world holding the soft bodies of BulletMapping::bodies.
class BulletBackend {
 public:
  virtual ~BulletBackend() = default;
  /// stepSimulation(h, 0), after re-applying what Bullet clears each step (loads).
  virtual void step(double h) = 0;
  /// Node positions m_x (m) and velocities m_v (m/s) into 3×N matrices.
  virtual void read(Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v) const = 0;
  /// Rest length m_rl of every link, m, in the scene's spring order.
  virtual std::vector<double> rest_lengths() const = 0;
  /// Node–face contacts between or within soft bodies that Bullet found in the last step.
  virtual std::int64_t body_contacts() const = 0;
};

/// The deformable world (btDeformableMultiBodyDynamicsWorld), implicit or explicit.
std::unique_ptr<BulletBackend> make_deformable_backend(const Model& model, const State& initial,
                                                       double h, const BulletMapping& mapping,
                                                       const BulletOptions& options);

/// The classic world (btSoftRigidDynamicsWorld).
std::unique_ptr<BulletBackend> make_classic_backend(const Model& model, const State& initial,
                                                    double h, const BulletMapping& mapping,
                                                    const BulletOptions& options);

}  // namespace ressort::compare::detail
