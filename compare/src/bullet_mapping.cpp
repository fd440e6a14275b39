#include "ressort/compare/bullet_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <variant>

#include "bullet_bodies_plan.hpp"
#include "text.hpp"

namespace ressort::compare {

namespace {

/// Distance from p to the segment [a, b], m.
double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// The (k, c) groups of the springs, most common first (ties: first seen first).
std::vector<std::pair<std::pair<double, double>, int>> spring_groups(const Model& model) {
  std::vector<std::pair<std::pair<double, double>, int>> groups;
  for (const Spring& s : model.springs) {
    const std::pair<double, double> key{s.stiffness, s.damping};
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
    if (it == groups.end()) {
      groups.push_back({key, 1});
    } else {
      ++it->second;
    }
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return groups;
}

/// Mean mass of the free particles, kg (all particles if every one is pinned).
double mean_free_mass(const Model& model, bool* uniform) {
  double sum = 0.0, lo = INFINITY, hi = 0.0;
  int n = 0;
  for (int i = 0; i < model.size(); ++i) {
    if (model.is_pinned(i)) continue;
    sum += model.mass[i];
    lo = std::min(lo, model.mass[i]);
    hi = std::max(hi, model.mass[i]);
    ++n;
  }
  if (n == 0) return model.size() > 0 ? model.mass.mean() : 1.0;
  *uniform = hi <= lo * (1.0 + 1e-12);
  return sum / n;
}

void plan_springs(const Model& model, BulletMapping& m) {
  m.links.resize(model.springs.size());
  if (model.springs.empty()) return;
  if (m.mode == BulletMode::classic) {
    // One material per link: every k is kept (as kLST); the classic world has no link damping.
    bool damped = false;
    for (std::size_t k = 0; k < model.springs.size(); ++k) {
      m.links[k] = {model.springs[k].stiffness, 0.0, false};
      damped = damped || model.springs[k].damping > 0.0;
    }
    if (damped) {
      m.limitations.push_back(
          "axial spring damping c: the classic world's links have no damping; omitted (only the "
          "global velocity damping kDP exists, used here for viscous drag alone)");
    }
    return;
  }
  const auto groups = spring_groups(model);
  const auto [main_k, main_c] = groups.front().first;
  m.stiffness = main_k;
  m.damping = main_c;
  m.bending_stiffness = main_k;
  std::optional<std::pair<double, double>> bending;
  for (std::size_t g = 1; g < groups.size(); ++g) {
    if (groups[g].first.second == main_c) {
      bending = groups[g].first;
      m.bending_stiffness = bending->first;
      break;
    }
  }
  std::map<std::pair<double, double>, int> changed;
  for (std::size_t k = 0; k < model.springs.size(); ++k) {
    const Spring& s = model.springs[k];
    const std::pair<double, double> key{s.stiffness, s.damping};
    if (bending && key == *bending) {
      m.links[k] = {s.stiffness, s.damping, true};
    } else {
      m.links[k] = {main_k, main_c, false};
      if (key != std::make_pair(main_k, main_c)) ++changed[key];
    }
  }
  for (const auto& [key, count] : changed) {
    const std::string extra =
        bending ? detail::format(", here %g N/m", bending->first) : std::string();
    m.limitations.push_back(detail::format(
        "per-spring stiffness: %d springs with k = %g N/m, c = %g N·s/m were given the world's "
        "k = %g N/m, c = %g N·s/m (Bullet's deformable world shares one k and c per world, plus "
        "one bending k%s)",
        count, key.first, key.second, main_k, main_c, extra.c_str()));
  }
  if (m.mode == BulletMode::deformable_explicit && main_c > 0.0) {
    m.notes.push_back(
        "Bullet's explicit mode solves the spring damping implicitly (btDeformableBodySolver: a "
        "CG solve of (M − h D) Δv = h D v*), while ressort's explicit integrators evaluate it "
        "explicitly: with c > 0 the two differ by O(h) even where the elastic part matches");
  }
}

void plan_friction(const Model& model, const State& initial, BulletMapping& m) {
  double size = 1.0;
  if (model.size() > 0) {
    size = std::max(size, (initial.x.rowwise().maxCoeff() - initial.x.rowwise().minCoeff()).norm());
  }
  const double touch = 1e-6 * size;  // m: "resting on" tolerance
  double diagonal = 1.0;
  if (model.size() > 0) {
    const double d = (initial.x.rowwise().maxCoeff() - initial.x.rowwise().minCoeff()).norm();
    if (d > 0.0) diagonal = d;
  }
  m.collision_margin = std::min(1e-3, 1e-2 * diagonal);
  if (!model.colliders.empty()) {
    m.limitations.push_back(detail::format(
        "contact distance: Bullet holds nodes at its collision margin, %.3g m, from a collider's "
        "surface (contacts are detected within it); ressort holds them on the surface",
        m.collision_margin));
  }
  for (std::size_t c = 0; c < model.colliders.size(); ++c) {
    const Collider& col = model.colliders[c];
    const Surface& s = col.surface;
    bool resting = false;
    for (int i = 0; i < model.size() && !resting; ++i) {
      resting = !model.is_pinned(i) && collider_distance(col, initial.x.col(i)) <= touch &&
                initial.v.col(i).norm() <= touch;
    }
    const double mu = resting ? s.static_friction : s.dynamic_friction;
    m.friction.push_back(mu);
    if (s.static_friction != s.dynamic_friction) {
      m.limitations.push_back(detail::format(
          "collider %zu: μs = %g ≠ μd = %g, but Bullet has one coefficient for sticking and "
          "sliding; used μ = %g, the %s (%s)",
          c, s.static_friction, s.dynamic_friction, mu, resting ? "static one" : "sliding one",
          resting ? "a particle rests on it at t = 0: whether it starts to slide decides"
                  : "nothing rests on it at t = 0: bodies arrive moving and slide"));
    }
    if (s.restitution > 0.0) {
      m.limitations.push_back(detail::format(
          "collider %zu: restitution e = %g; Bullet's soft-body contacts are inelastic (e = 0)", c,
          s.restitution));
    }
    if (col.velocity.norm() > 0.0) {
      m.limitations.push_back(detail::format(
          "collider %zu: moves at %g m/s; kept static in Bullet (no kinematic colliders in this "
          "adapter)",
          c, col.velocity.norm()));
    }
  }
  if (!model.colliders.empty() && m.mode == BulletMode::classic) {
    m.limitations.push_back(
        "classic world friction: kDF is a stick-or-scale rule on position corrections, not "
        "Coulomb friction (compare/README.md §5); qualitative");
  }
}

void plan_forces(const Model& model, double h, BulletMapping& m) {
  if (model.gravitation) {
    m.limitations.push_back(detail::format(
        "Newtonian gravitation (G = %g N·m²/kg²): Bullet has no pairwise gravity; omitted",
        model.gravitation->constant));
  }
  if (!model.constant_forces.empty()) {
    if (m.mode == BulletMode::classic) {
      m.constant_loads = true;  // btSoftBody::addForce(f, node) before every step
    } else {
      m.limitations.push_back(detail::format(
          "%zu constant load(s): the deformable world has no per-node external force (its solver "
          "ignores btSoftBody::addForce); omitted",
          model.constant_forces.size()));
    }
  }
  if (model.viscous_drag > 0.0) {
    bool uniform = true;
    const double mass = mean_free_mass(model, &uniform);
    m.drag = model.viscous_drag * h / mass;
    const std::string masses =
        uniform ? std::string() : detail::format(" (masses differ: the mean %g kg is used)", mass);
    if (m.mode == BulletMode::deformable_implicit) {
      m.drag = 0.0;
      m.limitations.push_back(detail::format(
          "viscous drag ν = %g N·s/m: none in the implicit deformable world, whose Newton step "
          "restarts from m_vn and so discards m_cfg.drag (btDeformableBodySolver::"
          "setupDeformableSolve); omitted",
          model.viscous_drag));
    } else {
      const char* name = m.mode == BulletMode::classic ? "kDP" : "m_cfg.drag";
      m.limitations.push_back(detail::format(
          "viscous drag ν = %g N·s/m: no exact equivalent; %s = ν h / m̄ = %g scales the "
          "velocity by (1 − %s) each step, which matches −ν v to first order in h%s",
          model.viscous_drag, name, m.drag, name, masses.c_str()));
    }
  }
}

}  // namespace

double collider_distance(const Collider& c, const Eigen::Vector3d& p) {
  return std::visit(
      [&](const auto& shape) -> double {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, Plane>) {
          return shape.normal.dot(p) - shape.offset;
        } else if constexpr (std::is_same_v<T, Sphere>) {
          return (p - shape.center).norm() - shape.radius;
        } else if constexpr (std::is_same_v<T, Box>) {
          const Eigen::Vector3d local = shape.rotation.transpose() * (p - shape.center);
          const Eigen::Vector3d q = local.cwiseAbs() - shape.half_extents;
          return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
        } else {
          return segment_distance(shape.a, shape.b, p) - shape.radius;
        }
      },
      c.shape);
}

BulletMapping plan_bullet_mapping(const Model& model, const State& initial, double h,
                                  BulletMode mode) {
  BulletMapping m;
  m.mode = mode;
  plan_springs(model, m);
  plan_friction(model, initial, m);
  plan_forces(model, h, m);
  if (mode == BulletMode::classic && !model.springs.empty()) {
    m.limitations.push_back(
        "stiffness: the classic world's links are position corrections with a dimensionless "
        "kLST, not forces in N/m; k is mapped to kLST and calibrated (see the calibration line), "
        "so this run is qualitative");
  }
  // One soft body with every node and link, no faces and no contact but with the colliders.
  BulletBodyPlan all;
  all.name = "network";
  all.size = model.size();
  all.springs.resize(model.springs.size());
  for (std::size_t k = 0; k < model.springs.size(); ++k) all.springs[k] = static_cast<int>(k);
  all.margin = m.collision_margin;
  m.bodies.push_back(std::move(all));
  return m;
}

BulletMapping plan_bullet_mapping(const scene::Scene& scene, double h, BulletMode mode) {
  BulletMapping m = plan_bullet_mapping(scene.model, scene.initial, h, mode);
  if (scene.bodies.empty()) return m;
  if (scene.bodies.size() == 1) {
    const CollisionSettings& c = scene.bodies.front().own.collision;
    if (!c.with_bodies && !c.self) {
      m.bodies.front().name = scene.bodies.front().name;
      return m;  // the network's plan: bit for bit the network's run
    }
  }
  detail::plan_bodies(scene, m);
  return m;
}

}  // namespace ressort::compare
