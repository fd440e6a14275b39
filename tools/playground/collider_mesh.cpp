#include "collider_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ressort::playground {
namespace {

constexpr int slices = 32;  // around; smooth enough at the sizes a scene shows
constexpr int stacks = 16;  // pole to pole

/// Any two unit vectors completing n to an orthonormal frame.
void basis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(helper).normalized();
  v = n.cross(u);
}

/// A UV sphere of radius r about the origin of the frame (axis, u, v); each vertex in the
/// hemisphere along +axis is moved to `top`, the others to `bottom`: a sphere when they are
/// equal, a capsule otherwise (the equator's quads become the cylinder).
void add_rounded(TriangleMesh& mesh, const Eigen::Vector3d& bottom, const Eigen::Vector3d& top,
                 double r) {
  Eigen::Vector3d axis = top - bottom;
  axis = axis.norm() > 0.0 ? axis.normalized() : Eigen::Vector3d::UnitY();
  Eigen::Vector3d u, v;
  basis(axis, u, v);
  // Stacks are doubled at the equator so the cylinder gets its own row of quads.
  auto vertex = [&](int stack, int slice, Eigen::Vector3d& p, Eigen::Vector3d& n) {
    const bool upper = stack <= stacks / 2;
    const int s = upper ? stack : stack - 1;
    const double theta = std::numbers::pi * s / stacks;  // 0 at the top pole
    const double phi = 2.0 * std::numbers::pi * slice / slices;
    n = std::cos(theta) * axis + std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v);
    p = (upper ? top : bottom) + r * n;
  };
  for (int stack = 0; stack <= stacks; ++stack) {
    for (int slice = 0; slice < slices; ++slice) {
      Eigen::Vector3d p[4], n[4];
      vertex(stack, slice, p[0], n[0]);
      vertex(stack + 1, slice, p[1], n[1]);
      vertex(stack + 1, slice + 1, p[2], n[2]);
      vertex(stack, slice + 1, p[3], n[3]);
      for (int k : {0, 1, 2, 0, 2, 3}) mesh.add(p[k], n[k]);
    }
  }
}

void add_box(TriangleMesh& mesh, const Box& box) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3d corner[4];
      const double da[4] = {-1, 1, 1, -1}, db[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d local;
        local[axis] = sign * box.half_extents[axis];
        // Counter-clockwise seen from outside on either face: flip the order on the − face.
        local[a] = sign * da[k] * box.half_extents[a];
        local[b] = db[k] * box.half_extents[b];
        corner[k] = box.rotation * local + box.center;
      }
      const Eigen::Vector3d normal = box.rotation * (sign * Eigen::Vector3d::Unit(axis));
      for (int k : {0, 1, 2, 0, 2, 3}) mesh.add(corner[k], normal);
    }
  }
}

void add_plane(TriangleMesh& mesh, const Plane& plane, const Eigen::AlignedBox3d& bounds) {
  const Eigen::Vector3d n = plane.normal.normalized();
  const Eigen::Vector3d centre3 =
      bounds.isEmpty() ? Eigen::Vector3d::Zero().eval() : bounds.center().eval();
  const Eigen::Vector3d centre = centre3 - (n.dot(centre3) - plane.offset) * n;
  const double half = 0.5 * std::max(4.0, bounds.isEmpty() ? 0.0 : 4.0 * bounds.diagonal().norm());
  Eigen::Vector3d u, v;
  basis(n, u, v);
  const Eigen::Vector3d c[4] = {centre - half * u - half * v, centre + half * u - half * v,
                                centre + half * u + half * v, centre - half * u + half * v};
  // u × v = n: counter-clockwise seen from the free side.
  for (int k : {0, 1, 2, 0, 2, 3}) mesh.add(c[k], n);
}

}  // namespace

void TriangleMesh::add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  for (int k = 0; k < 3; ++k) {
    positions.push_back(static_cast<float>(p[k]));
    normals.push_back(static_cast<float>(n[k]));
  }
}

TriangleMesh collider_mesh(const Collider& collider, const Eigen::AlignedBox3d& scene_bounds) {
  TriangleMesh mesh;
  if (const auto* plane = std::get_if<Plane>(&collider.shape)) {
    add_plane(mesh, *plane, scene_bounds);
  } else if (const auto* sphere = std::get_if<Sphere>(&collider.shape)) {
    add_rounded(mesh, sphere->center, sphere->center, sphere->radius);
  } else if (const auto* box = std::get_if<Box>(&collider.shape)) {
    add_box(mesh, *box);
  } else if (const auto* capsule = std::get_if<Capsule>(&collider.shape)) {
    add_rounded(mesh, capsule->a, capsule->b, capsule->radius);
  }
  return mesh;
}

}  // namespace ressort::playground
