#pragma once
/// \file
/// Where the camera starts: the scene's initial bounds, grown so that a hanging or falling body
/// stays in view.

#include "camera.hpp"
#include "simulation.hpp"

namespace ressort::playground {

/// The box the camera frames at start and on F: the initial positions' and the bounded
/// colliders' (spheres, boxes, capsules) bounds, grown by 20% of their size on every side (at
/// least 10 cm), so a hanging or falling body stays in view.
Eigen::AlignedBox3d view_bounds(const Simulation& sim);

}  // namespace ressort::playground
