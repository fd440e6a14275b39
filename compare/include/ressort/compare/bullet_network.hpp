#pragma once
/// \file
/// The same particle/spring network in Bullet 3.24's float64 build: same particles, masses,
/// pins, springs (rest lengths, k, c), gravity and colliders, as planned by
/// plan_bullet_mapping(); a scene of several bodies as one soft body per body, with their
/// contacts (compare/README.md §15). Bullet stays behind this interface: no Bullet header is
/// included.

#include <cstdint>
#include <memory>
#include <vector>

#include "ressort/compare/bullet_mapping.hpp"
#include "ressort/compare/bullet_mode.hpp"
#include "ressort/energy.hpp"
#include "ressort/model.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/state.hpp"

namespace ressort::compare {

/// Settings of the adapter that are Bullet's, not the scene's.
struct BulletOptions {
  /// Collision margin of the soft body, m; 0 = the mapping's (BulletMapping::collision_margin).
  double collision_margin = 0.0;
  /// Cell size of the sparse signed-distance field Bullet evaluates colliders on, m.
  double sdf_voxel_size = 0.005;
  /// Classic world: s in kLST = s k h² w / (1 + s k h² w) (classic_calibration.hpp), 1 = the
  /// uncalibrated XPBD mapping.
  double classic_stiffness_scale = 1.0;
  /// Classic world: extra global damping kDP added to the drag mapping (calibration runs use it
  /// to settle), dimensionless per step.
  double classic_extra_damping = 0.0;
};

/// One network in one Bullet world, stepped with a fixed h by stepSimulation(h, 0).
class BulletNetwork {
 public:
  /// Builds the network of `model` at `initial` (x, v: 3×N) in `mode`, for steps of h (s), as
  /// one soft body without contact between its parts.
  BulletNetwork(const Model& model, const State& initial, double h, BulletMode mode,
                const BulletOptions& options = {});
  /// Builds `scene` (scene.model at scene.initial) in `mode`, for steps of h (s): one soft body
  /// per scene body, nodes in the scene's numbering, with the contacts between bodies and
  /// within a body that their collision settings ask for, as plan_bullet_mapping(scene, …)
  /// plans. A scene of one body without contact is built exactly as its network, bit for bit.
  BulletNetwork(const scene::Scene& scene, double h, BulletMode mode,
                const BulletOptions& options = {});
  ~BulletNetwork();
  BulletNetwork(const BulletNetwork&) = delete;
  BulletNetwork& operator=(const BulletNetwork&) = delete;

  /// One step of h: stepSimulation(h, 0), exactly one internal step (compare/README.md §3.14:
  /// the default accumulator skips or drops steps). Then reads the nodes back into state().
  void step();
  /// Steps without reading the nodes back (timing runs); state() is stale until sync().
  void step_unobserved();
  /// Reads the nodes back into state().
  void sync();

  /// Positions m_x (m) and velocities m_v (m/s) of the nodes, t and step count.
  const State& state() const { return state_; }
  /// Energy of the nodes, J, computed like ressort's compute_energy() from the node states and
  /// Bullet's own links (rest length m_rl and the k Bullet applies): kinetic Σ ½ m |v|², gravity
  /// −Σ m g·x, elastic Σ ½ k (ℓ − L0)².
  Energy energy() const;
  /// Bullet's links read back as springs (i, j, m_rl, k, c): the network Bullet really steps.
  const std::vector<Spring>& links() const { return link_model_.springs; }
  /// The network energy() is computed for: the scene's masses and gravity, links() as springs.
  const Model& link_model() const { return link_model_; }
  /// Re-reads the links' rest lengths m_rl from Bullet (to check they were not reset).
  std::vector<double> bullet_rest_lengths() const;

  /// Node–face contacts between bodies and within a body that Bullet found in the last step
  /// (the deformable world's m_faceNodeContacts, the classic world's m_scontacts, summed over
  /// the soft bodies): 0 when nothing touches, or when contact is off.
  std::int64_t body_contacts() const;

  /// The plan this network was built from.
  const BulletMapping& mapping() const { return mapping_; }
  /// The mode.
  BulletMode mode() const { return mapping_.mode; }
  /// The step h, s.
  double dt() const { return h_; }

 private:
  void build(const Model& model, const State& initial, const BulletOptions& options);

  BulletMapping mapping_;
  Model link_model_;  // masses and gravity of the scene, Bullet's links as springs (energy)
  double h_;
  State state_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ressort::compare
