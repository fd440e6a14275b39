#include "collide/geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ressort::collide {

namespace {
// A unit vector orthogonal to v (v ≠ 0).
Eigen::Vector3d orthogonal(const Eigen::Vector3d& v) {
  const Eigen::Vector3d axis =
      std::abs(v.x()) < std::abs(v.y()) ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(axis).normalized();
}
// Unit direction of d, or `fallback` when d is too short to have one.
Eigen::Vector3d direction(const Eigen::Vector3d& d, double length,
                          const Eigen::Vector3d& fallback) {
  return length > 0.0 ? Eigen::Vector3d(d / length) : fallback;
}
}  // namespace

// Ericson §5.1.5: the Voronoi regions of the vertices, then of the edges, then the face.
PointTriangle point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const Eigen::Vector3d face = ab.cross(ac);
  const double face_norm = face.norm();
  const Eigen::Vector3d n_face =
      face_norm > 0.0 ? Eigen::Vector3d(face / face_norm) : orthogonal(ab.norm() > 0 ? ab : ac);
  auto result = [&](double wa, double wb, double wc) {
    const Eigen::Vector3d q = wa * a + wb * b + wc * c;
    const Eigen::Vector3d d = p - q;
    const double len = d.norm();
    // On the triangle the direction is the face normal, on p's side when p is off the plane.
    const Eigen::Vector3d fallback = n_face.dot(ap) < 0.0 ? Eigen::Vector3d(-n_face) : n_face;
    return PointTriangle{len, {wa, wb, wc}, direction(d, len, fallback)};
  };
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return result(1, 0, 0);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return result(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return result(1 - v, v, 0);
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return result(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return result(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return result(0, 1 - w, w);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0)) return result(1, 0, 0);  // a degenerate triangle: its first corner
  const double v = vb / denom, w = vc / denom;
  return result(1 - v - w, v, w);
}

// Ericson §5.1.9, with the degenerate (point-like) segments handled first.
EdgeEdge edge_edge(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                   const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) {
    s = t = 0.0;
  } else if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // ≥ 0; 0 when parallel
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Eigen::Vector3d diff = (p0 + s * d1) - (q0 + t * d2);
  const double len = diff.norm();
  Eigen::Vector3d fallback = d1.cross(d2);
  const double cross = fallback.norm();
  fallback = cross > 0.0 ? Eigen::Vector3d(fallback / cross)
                         : orthogonal(a > 0.0 ? d1 : (e > 0.0 ? d2 : Eigen::Vector3d::UnitX()));
  return EdgeEdge{len, s, t, direction(diff, len, fallback)};
}

int coplanarity_times(const std::array<Eigen::Vector3d, 4>& x,
                      const std::array<Eigen::Vector3d, 4>& d, std::array<double, 3>& out) {
  // f(τ) = (a + τ da) · ((b + τ db) × (c + τ dc)), expanded in powers of τ.
  const Eigen::Vector3d a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
  const Eigen::Vector3d da = d[1] - d[0], db = d[2] - d[0], dc = d[3] - d[0];
  const double k0 = a.dot(b.cross(c));
  const double k1 = da.dot(b.cross(c)) + a.dot(db.cross(c)) + a.dot(b.cross(dc));
  const double k2 = da.dot(db.cross(c)) + da.dot(b.cross(dc)) + a.dot(db.cross(dc));
  const double k3 = da.dot(db.cross(dc));
  auto f = [&](double t) { return ((k3 * t + k2) * t + k1) * t + k0; };

  // The monotone pieces of [0, 1]: split where f'(τ) = 3 k3 τ² + 2 k2 τ + k1 vanishes.
  std::array<double, 4> cuts{0.0, 1.0, 1.0, 1.0};
  int n_cuts = 1;
  const double qa = 3.0 * k3, qb = 2.0 * k2, qc = k1;
  auto add_cut = [&](double t) {
    if (t > 0.0 && t < 1.0) cuts[static_cast<std::size_t>(n_cuts++)] = t;
  };
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      // The stable form of the quadratic roots (no cancellation).
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      if (q != 0.0) add_cut(qc / q);
      add_cut(q / qa);
    }
  } else if (qb != 0.0) {
    add_cut(-qc / qb);
  }
  if (n_cuts == 3 && cuts[2] < cuts[1]) std::swap(cuts[1], cuts[2]);
  cuts[static_cast<std::size_t>(n_cuts)] = 1.0;

  int found = 0;
  if (f(0.0) == 0.0) out[static_cast<std::size_t>(found++)] = 0.0;
  for (int k = 0; k < n_cuts && found < 3; ++k) {
    double lo = cuts[static_cast<std::size_t>(k)], hi = cuts[static_cast<std::size_t>(k) + 1];
    double f_lo = f(lo);
    const double f_hi = f(hi);
    if (f_lo == 0.0 || (f_lo > 0.0) == (f_hi > 0.0)) {
      if (f_hi == 0.0 && hi > lo && (found == 0 || out[static_cast<std::size_t>(found) - 1] < hi))
        out[static_cast<std::size_t>(found++)] = hi;
      continue;
    }
    // A sign change on a monotone piece: one root, bisected to 1e-12 of the step.
    while (hi - lo > 1e-12) {
      const double mid = 0.5 * (lo + hi);
      const double f_mid = f(mid);
      if ((f_mid > 0.0) == (f_lo > 0.0)) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
    // The end of the bracket past the root: the primitives are tested where they have met.
    out[static_cast<std::size_t>(found++)] = hi;
  }
  return found;
}

}  // namespace ressort::collide
