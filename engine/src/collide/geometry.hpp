#pragma once
// Narrow-phase geometry of surface contact: closest points between a point and a triangle and
// between two segments (Ericson 2005, "Real-Time Collision Detection", §5.1.5 and §5.1.9), and the
// times at which four linearly moving points are coplanar, the cubic of continuous collision
// detection (Provot 1997, "Collision and self-collision handling in cloth model dedicated to
// design garments"; Bridson, Fedkiw & Anderson 2002, §4). engine/README.md, "Collisions between
// bodies".

#include <Eigen/Core>
#include <array>

namespace ressort::collide {

/// Closest point of triangle (a, b, c) to p: distance, barycentric weights of the closest point
/// (w_a + w_b + w_c = 1) and the unit direction from it to p (the triangle's normal when p lies
/// on the triangle).
struct PointTriangle {
  double distance;
  std::array<double, 3> weights;
  Eigen::Vector3d normal;
};
PointTriangle point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Closest points of segments [p0, p1] and [q0, q1]: p0 + s (p1 − p0) and q0 + t (q1 − q0), their
/// distance and the unit direction from the second to the first (p − q; the normal of both
/// edges when they touch, or any unit vector orthogonal to the first if they are also parallel).
struct EdgeEdge {
  double distance;
  double s, t;
  Eigen::Vector3d normal;
};
EdgeEdge edge_edge(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                   const Eigen::Vector3d& q1);

/// Four points moving linearly over the step, x_k(τ) = x_k + τ d_k for τ in [0, 1]: the times at
/// which they are coplanar, the roots of the cubic det[x1 − x0, x2 − x0, x3 − x0](τ), ascending.
/// Every root where the determinant changes sign is found (the interval is split where the
/// cubic's derivative vanishes, and each monotone piece with a sign change is bisected to 1e-12);
/// τ = 0 is a root when the points start coplanar. Returns how many of `out` are set (≤ 3).
int coplanarity_times(const std::array<Eigen::Vector3d, 4>& x,
                      const std::array<Eigen::Vector3d, 4>& d, std::array<double, 3>& out);

}  // namespace ressort::collide
