#include "ressort/definition.hpp"

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

namespace ressort {

std::string DefinitionIssue::message() const {
  std::string m = path.empty() ? problem : path + ": " + problem;
  if (!value.empty()) m += ", got " + value;
  if (!fix.empty()) m += " (" + fix + ")";
  return m;
}

DefinitionError::DefinitionError(const std::string& what, DefinitionIssue issue)
    : std::invalid_argument(what + ": " + issue.message()), issue_(std::move(issue)) {}

namespace {

// Numbers as a user wrote them: the shortest form that reads back to the same double.
std::string render(double x) {
  char buffer[64];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
    if (std::strtod(buffer, nullptr) == x || std::isnan(x)) break;
  }
  return buffer;
}
std::string render(const Eigen::Vector3d& v) {
  std::string out = "[";  // appended, not summed: GCC 12 warns falsely on "[" + std::string
  for (int k = 0; k < 3; ++k) out.append(k ? ", " : "").append(render(v[k]));
  return out.append("]");
}
std::string at(std::string_view prefix, std::size_t k) {
  return std::string(prefix) + "/" + std::to_string(k);
}

// The rules, one function each, so a rule is written once (README.md, "Scene format" lists them).
using Issue = std::optional<DefinitionIssue>;
Issue positive(const std::string& path, double x, std::string_view fix) {
  if (std::isfinite(x) && x > 0.0) return {};
  return DefinitionIssue{path, std::isfinite(x) ? "must be > 0" : "must be a finite number",
                         render(x), std::string(fix)};
}
Issue non_negative(const std::string& path, double x, std::string_view fix) {
  if (std::isfinite(x) && x >= 0.0) return {};
  return DefinitionIssue{path, std::isfinite(x) ? "must be >= 0" : "must be a finite number",
                         render(x), std::string(fix)};
}
Issue finite(const std::string& path, const Eigen::Vector3d& v, std::string_view fix) {
  if (v.allFinite()) return {};
  return DefinitionIssue{path, "must be finite", render(v), std::string(fix)};
}
// An index into n things called `what` ("particle", "surface vertex").
Issue index(const std::string& path, long i, long n, std::string_view what) {
  if (i >= 0 && i < n) return {};
  return DefinitionIssue{path, std::string(what) + " index out of range", std::to_string(i),
                         "there are " + std::to_string(n) + " " + std::string(what) +
                             "(s), numbered 0 to " + std::to_string(n - 1)};
}
Issue unit_vector(const std::string& path, const Eigen::Vector3d& n, std::string_view fix) {
  if (auto bad = finite(path, n, fix)) return bad;
  if (std::abs(n.norm() - 1.0) <= 1e-9) return {};
  return DefinitionIssue{path, "must be a unit vector", render(n), std::string(fix)};
}

// Friction and restitution of a collider (prefix "") or of a body's collision surface.
Issue check_surface(const std::string& prefix, const Surface& s) {
  if (auto bad = non_negative(prefix + "/static_friction", s.static_friction,
                              "static friction coefficient μs, >= 0, default 0"))
    return bad;
  if (auto bad = non_negative(prefix + "/dynamic_friction", s.dynamic_friction,
                              "dynamic friction coefficient μd, >= 0, default 0"))
    return bad;
  // Course: sliding friction never exceeds the static limit.
  if (s.dynamic_friction > s.static_friction)
    return DefinitionIssue{prefix + "/dynamic_friction",
                           "must be <= static_friction (" + render(s.static_friction) + ")",
                           render(s.dynamic_friction),
                           "μd <= μs: lower dynamic_friction or raise static_friction"};
  if (auto bad = non_negative(prefix + "/restitution", s.restitution,
                              "restitution e in [0, 1], default 0"))
    return bad;
  if (s.restitution > 1.0)
    return DefinitionIssue{prefix + "/restitution", "must be <= 1 (a bounce cannot add energy)",
                           render(s.restitution), "restitution e in [0, 1], default 0"};
  return {};
}

}  // namespace

std::optional<DefinitionIssue> check_body(const BodyDef& body) {
  const long n = body.positions.cols();
  if (n == 0)
    return DefinitionIssue{"/particles", "must not be empty", "", "give at least one particle"};
  for (long i = 0; i < n; ++i) {
    if (auto bad = finite(at("/particles", i) + "/position", body.positions.col(i),
                          "position [x, y, z] in m"))
      return bad;
  }
  if (body.velocities.size() != 0) {
    if (body.velocities.cols() != n)
      return DefinitionIssue{"/particles", "velocities and positions differ in count",
                             std::to_string(body.velocities.cols()),
                             "give one velocity per particle, or none"};
    for (long i = 0; i < n; ++i) {
      if (auto bad = finite(at("/particles", i) + "/velocity", body.velocities.col(i),
                            "velocity [vx, vy, vz] in m/s"))
        return bad;
    }
  }
  if (body.masses.size() != 0) {
    if (body.masses.size() != n)
      return DefinitionIssue{"/particles", "masses and positions differ in count",
                             std::to_string(body.masses.size()),
                             "give one mass per particle, or a total mass"};
    for (long i = 0; i < n; ++i) {
      if (auto bad = positive(at("/particles", i) + "/mass", body.masses[i], "mass in kg, > 0"))
        return bad;
    }
  } else if (auto bad = positive("/total_mass", body.total_mass, "total mass in kg, > 0")) {
    return bad;
  }

  std::vector<char> pinned(static_cast<std::size_t>(n), 0);
  for (std::size_t k = 0; k < body.pins.size(); ++k) {
    const std::string path = at("/pins", k);
    if (auto bad = index(path, body.pins[k], n, "particle")) return bad;
    char& p = pinned[static_cast<std::size_t>(body.pins[k])];
    if (p)
      return DefinitionIssue{path, "particle is already pinned", std::to_string(body.pins[k]),
                             "list each pinned particle once"};
    p = 1;
  }

  for (std::size_t k = 0; k < body.springs.size(); ++k) {
    const Spring& s = body.springs[k];
    const std::string path = at("/springs", k);
    constexpr std::string_view ends = "the indices [i, j] of the two particles it joins";
    if (auto bad = index(path + "/particles/0", s.i, n, "particle")) return bad;
    if (auto bad = index(path + "/particles/1", s.j, n, "particle")) return bad;
    // The ends as the scene format writes them, compact JSON.
    std::string pair = "[";  // appended: GCC 12 warns falsely on "[" + std::string
    pair.append(std::to_string(s.i)).append(",").append(std::to_string(s.j)).append("]");
    if (s.i == s.j)
      return DefinitionIssue{path + "/particles", "a spring must join two different particles",
                             pair, std::string(ends)};
    // The spring force acts along d/|d|, which does not exist for coincident ends.
    if ((body.positions.col(s.j) - body.positions.col(s.i)).norm() == 0.0)
      return DefinitionIssue{path + "/particles", "the two particles start at the same position",
                             pair, "move one of them"};
    if (auto bad =
            positive(path + "/stiffness", s.stiffness, "spring stiffness k in N/m, > 0, e.g. 100"))
      return bad;
    if (auto bad = non_negative(path + "/rest_length", s.rest_length,
                                "rest length L0 in m, >= 0; omit it to use the initial distance"))
      return bad;
    if (auto bad =
            non_negative(path + "/damping", s.damping, "axial damping c in N·s/m, >= 0, default 0"))
      return bad;
  }

  if (auto bad = non_negative("/forces/viscous_drag/coefficient", body.viscous_drag,
                              "drag coefficient ν in N·s/m, >= 0: force -ν v on each particle"))
    return bad;
  if (body.gravitation) {
    if (auto bad = positive("/forces/gravitation/constant", body.gravitation->constant,
                            "gravitational constant G in N·m²/kg², > 0, default 6.674e-11"))
      return bad;
    if (auto bad = non_negative("/forces/gravitation/softening", body.gravitation->softening,
                                "Plummer softening length in m, >= 0, default 0"))
      return bad;
  }
  for (std::size_t k = 0; k < body.constant_forces.size(); ++k) {
    const std::string path = at("/forces/constant", k);
    const ConstantForce& c = body.constant_forces[k];
    if (auto bad = index(path + "/particle", c.particle, n, "particle")) return bad;
    if (auto bad = finite(path + "/force", c.force, "force [fx, fy, fz] in N")) return bad;
  }

  // The surface: an optional embedding, then triangles over its vertices.
  const long surface = body.surface_size();
  if (body.embedding.rows() > 0) {
    if (body.embedding.cols() != n)
      return DefinitionIssue{"/embedding", "has a column count other than the particle count",
                             std::to_string(body.embedding.cols()),
                             "one column per particle, one row per surface vertex"};
    for (long s = 0; s < surface; ++s) {
      double sum = 0.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(body.embedding, s); it;
           ++it) {
        if (!std::isfinite(it.value()))
          return DefinitionIssue{at("/embedding", s), "has a non-finite weight", render(it.value()),
                                 "weights of the particles carrying this vertex"};
        sum += it.value();
      }
      if (std::abs(sum - 1.0) > 1e-9)
        return DefinitionIssue{at("/embedding", s), "weights must sum to 1", render(sum),
                               "normalize the row"};
    }
  }
  for (std::size_t k = 0; k < body.triangles.size(); ++k) {
    const auto& t = body.triangles[k];
    for (std::size_t c = 0; c < 3; ++c) {
      if (auto bad =
              index(at("/triangles", k) + "/" + std::to_string(c), t[c], surface, "surface vertex"))
        return bad;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return DefinitionIssue{at("/triangles", k), "repeats a vertex", "",
                             "a triangle has three different corners"};
  }
  if (auto bad = non_negative("/aerodynamics/drag", body.aerodynamics.drag,
                              "drag coefficient C_d, >= 0, e.g. 1"))
    return bad;
  if (auto bad = non_negative("/aerodynamics/lift", body.aerodynamics.lift,
                              "lift coefficient C_l, >= 0, e.g. 0.5"))
    return bad;
  if (auto bad = positive("/collision/thickness", body.collision.thickness,
                          "distance kept between surfaces in m, > 0, e.g. 0.005"))
    return bad;
  if (auto bad = check_surface("/collision", body.collision.surface)) return bad;
  return {};
}

std::optional<DefinitionIssue> check_collider(const ColliderDef& c) {
  Issue shape = std::visit(
      [](const auto& s) -> Issue {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Plane>) {
          if (auto bad = unit_vector("/plane/normal", s.normal, "unit outward normal [nx, ny, nz]"))
            return bad;
          if (!std::isfinite(s.offset))
            return DefinitionIssue{"/plane/point", "must be finite", render(s.offset),
                                   "a point of the plane in m"};
        } else if constexpr (std::is_same_v<S, Sphere>) {
          if (auto bad = finite("/sphere/center", s.center, "centre [x, y, z] in m")) return bad;
          if (auto bad = positive("/sphere/radius", s.radius, "radius in m, > 0")) return bad;
        } else if constexpr (std::is_same_v<S, Box>) {
          if (auto bad = finite("/box/center", s.center, "centre [x, y, z] in m")) return bad;
          for (int k = 0; k < 3; ++k) {
            if (auto bad = positive("/box/half_extents/" + std::to_string(k), s.half_extents[k],
                                    "half extents in m, each > 0"))
              return bad;
          }
          const Eigen::Matrix3d e =
              s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity();
          if (!s.rotation.allFinite() || e.cwiseAbs().maxCoeff() > 1e-9 ||
              s.rotation.determinant() < 0)
            return DefinitionIssue{"/box/rotation", "must be a rotation (orthonormal, det +1)", "",
                                   "an axis and an angle"};
        } else {
          if (auto bad = finite("/capsule/a", s.a, "segment end a in m")) return bad;
          if (auto bad = finite("/capsule/b", s.b, "segment end b in m")) return bad;
          if (auto bad = positive("/capsule/radius", s.radius, "radius in m, > 0")) return bad;
        }
        return {};
      },
      c.shape);
  if (shape) return shape;
  if (auto bad = check_surface("", c.surface)) return bad;
  if (auto bad = finite("/velocity", c.velocity, "collider velocity [vx, vy, vz] in m/s"))
    return bad;
  return {};
}

std::optional<DefinitionIssue> check_settings(const WorldSettings& s) {
  if (auto bad = positive("/dt", s.dt, "time step h in s, > 0, e.g. 1e-3")) return bad;
  if (s.max_substeps < 1)
    return DefinitionIssue{"/max_substeps", "must be >= 1", std::to_string(s.max_substeps),
                           "internal steps per frame at most, e.g. 8"};
  if (s.threads < 1)
    return DefinitionIssue{"/threads", "must be >= 1", std::to_string(s.threads),
                           "threads of a body's force pass, e.g. 2"};
  if (auto bad = positive("/solver/tolerance", s.solver.tolerance,
                          "CG relative residual tolerance, > 0, e.g. 1e-10"))
    return bad;
  if (s.solver.max_iterations < 1)
    return DefinitionIssue{"/solver/max_iterations", "must be >= 1",
                           std::to_string(s.solver.max_iterations),
                           "CG iteration cap per step, e.g. 1000"};
  if (s.solver.local_global_iterations < 1)
    return DefinitionIssue{"/solver/local_global_iterations", "must be >= 1",
                           std::to_string(s.solver.local_global_iterations),
                           "fast-mass-spring iterations per step, e.g. 10"};
  if (auto bad = positive("/guard/max_coordinate", s.guard.max_coordinate,
                          "largest |coordinate| in m, > 0, e.g. 1e10"))
    return bad;
  const double f = s.guard.energy_factor;
  // Between 0 and 1 every step would count as a blow-up, even one that loses energy.
  if (std::isnan(f) || (f > 0 && f < 1))
    return DefinitionIssue{"/guard/energy_factor",
                           "must be >= 1, or <= 0 to turn the energy check off", render(f),
                           "allowed energy growth factor, e.g. 10; <= 0 turns the check off"};
  return {};
}

}  // namespace ressort
