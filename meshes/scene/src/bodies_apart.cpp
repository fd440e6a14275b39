#include "bodies_apart.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "ressort/collision.hpp"

namespace ressort::scene::detail {

namespace {

/// A surface vertex is inside another body only when farther in than this, m: surfaces that
/// start exactly touching (a jelly set on another) are apart.
constexpr double kBodyInsideTolerance = 1e-9;

/// The surface vertices' positions of body `b` at t = 0, 3×S: Σ_i embedding(s, i) x_i, or the
/// particles.
Eigen::Matrix3Xd surface_positions(const Scene& scene, const SceneBody& b) {
  const auto x = scene.initial.x.middleCols(b.first_particle, b.size());
  if (b.own.embedding.rows() == 0) return x;
  return x * b.own.embedding.transpose();
}

/// True when every edge of the triangles is shared by exactly two of them: a closed surface,
/// which has an inside.
bool closed(const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) return false;
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return std::all_of(uses.begin(), uses.end(), [](const auto& u) { return u.second == 2; });
}

/// The generalized winding number of the closed surface (y, triangles) around p: the solid
/// angles of its triangles seen from p over 4π (Van Oosterom & Strackee 1983 for each; Jacobson
/// et al. 2013): ±1 inside, 0 outside, whichever way the triangles turn.
double winding_number(const Eigen::Matrix3Xd& y, const std::vector<std::array<int, 3>>& triangles,
                      const Eigen::Vector3d& p) {
  double sum = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = y.col(t[0]) - p, b = y.col(t[1]) - p, c = y.col(t[2]) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(det, div);
  }
  return sum / (4.0 * std::numbers::pi);
}

/// The distance from p to triangle (a, b, c): the closest point by its Voronoi region
/// (Ericson 2005, "Real-Time Collision Detection", §5.1.5).
double triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double surface_distance(const Eigen::Matrix3Xd& y, const std::vector<std::array<int, 3>>& triangles,
                        const Eigen::Vector3d& p) {
  double d = INFINITY;
  for (const auto& t : triangles)
    d = std::min(d, triangle_distance(p, y.col(t[0]), y.col(t[1]), y.col(t[2])));
  return d;
}

}  // namespace

void check_bodies_apart(std::string_view file, const JsonNode& bodies, const Scene& scene) {
  const std::size_t n = scene.bodies.size();
  std::vector<Eigen::Matrix3Xd> surfaces;
  std::vector<char> has_inside;
  for (const SceneBody& b : scene.bodies) {
    surfaces.push_back(surface_positions(scene, b));
    has_inside.push_back(b.own.collision.with_bodies && closed(b.triangles()) ? 1 : 0);
  }
  for (std::size_t a = 0; a < n; ++a) {
    const SceneBody& A = scene.bodies[a];
    if (!A.own.collision.with_bodies) continue;
    for (std::size_t b = 0; b < n; ++b) {
      const SceneBody& B = scene.bodies[b];
      if (b == a || !has_inside[b] || !filters_pass(A.own.collision, B.own.collision)) continue;
      const Eigen::Matrix3Xd& y = surfaces[b];
      const Eigen::Vector3d lo = y.rowwise().minCoeff(), hi = y.rowwise().maxCoeff();
      int inside = 0;
      double deepest = 0.0;
      for (Eigen::Index s = 0; s < surfaces[a].cols(); ++s) {
        const Eigen::Vector3d p = surfaces[a].col(s);
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        if (std::abs(winding_number(y, B.triangles(), p)) <= 0.5) continue;
        const double depth = surface_distance(y, B.triangles(), p);
        if (depth <= kBodyInsideTolerance) continue;
        ++inside;
        deepest = std::max(deepest, depth);
      }
      if (inside == 0) continue;
      char depth[32];
      std::snprintf(depth, sizeof depth, "%.3g", deepest);
      fail(file, bodies.element(a).pointer(),
           std::to_string(inside) + " of the " + std::to_string(surfaces[a].cols()) +
               " surface vertices of body '" + scene.bodies[a].name + "' start inside body '" +
               scene.bodies[b].name + "' (" + bodies.element(b).pointer() + "; the deepest " +
               depth + " m below its surface)",
           nullptr,
           "move one of them (its particles' positions, or its mesh's translation) so that the "
           "bodies start apart: their collisions keep surfaces from crossing, so a body that "
           "starts inside another stays caught there");
    }
  }
}

}  // namespace ressort::scene::detail
