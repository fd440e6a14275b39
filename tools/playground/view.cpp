#include "view.hpp"

#include <algorithm>
#include <variant>

namespace ressort::playground {

Eigen::AlignedBox3d view_bounds(const Simulation& sim) {
  Eigen::AlignedBox3d box = sim.initial_bounds();
  // Bounded colliders are part of the picture (what a cloth drapes over); planes are not.
  for (const Collider& collider : sim.scene().model.colliders) {
    if (const auto* sphere = std::get_if<Sphere>(&collider.shape)) {
      box.extend(sphere->center - Eigen::Vector3d::Constant(sphere->radius));
      box.extend(sphere->center + Eigen::Vector3d::Constant(sphere->radius));
    } else if (const auto* b = std::get_if<Box>(&collider.shape)) {
      const Eigen::Vector3d reach = b->rotation.cwiseAbs() * b->half_extents;
      box.extend(b->center - reach);
      box.extend(b->center + reach);
    } else if (const auto* capsule = std::get_if<Capsule>(&collider.shape)) {
      for (const Eigen::Vector3d& end : {capsule->a, capsule->b}) {
        box.extend(end - Eigen::Vector3d::Constant(capsule->radius));
        box.extend(end + Eigen::Vector3d::Constant(capsule->radius));
      }
    }
  }
  if (box.isEmpty()) return box;
  const double margin = std::max(0.2 * box.diagonal().maxCoeff(), 0.1);
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

}  // namespace ressort::playground
