// One soft body per scene body, with the deformable–deformable contact switches of Bullet 3.24
// (compare/README.md §15: which flags, what they need, and what they cannot do).
#include "bullet_bodies_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ressort/collision.hpp"
#include "ressort/compare/bullet_bodies.hpp"
#include "text.hpp"

namespace ressort::compare::detail {

namespace {

bool has_contact(const CollisionSettings& c) { return c.with_bodies || c.self; }

/// The box of a body's initial positions, padded by `pad` (m).
struct Box3 {
  Eigen::Vector3d lo, hi;
  bool overlaps(const Box3& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

Box3 box_of(const Eigen::Matrix3Xd& x, double pad) {
  return {x.rowwise().minCoeff().array() - pad, x.rowwise().maxCoeff().array() + pad};
}

/// Whether every free particle of the range starts at rest (|v| ≤ `still`, m/s).
bool at_rest(const Model& model, const State& initial, int first, int n, double still) {
  for (int i = first; i < first + n; ++i)
    if (!model.is_pinned(i) && initial.v.col(i).norm() > still) return false;
  return true;
}

}  // namespace

void plan_bodies(const scene::Scene& scene, BulletMapping& m) {
  const Model& model = scene.model;
  const bool classic = m.mode == BulletMode::classic;
  const std::size_t nb = scene.bodies.size();

  // Nodes: the bodies one after the other in scene order, as Scene::model holds them, so the
  // soft bodies' nodes read back in order are the scene's numbering.
  std::vector<int> owner(static_cast<std::size_t>(model.size()), -1);
  int next = 0;
  m.bodies.assign(nb, BulletBodyPlan{});
  for (std::size_t b = 0; b < nb; ++b) {
    const scene::SceneBody& body = scene.bodies[b];
    if (body.first_particle != next || next + body.size() > model.size()) {
      throw std::invalid_argument(
          format("body %zu (\"%s\") starts at particle %d, expected %d of %d", b, body.name.c_str(),
                 body.first_particle, next, model.size()));
    }
    for (int i = next; i < next + body.size(); ++i)
      owner[static_cast<std::size_t>(i)] = static_cast<int>(b);
    BulletBodyPlan& p = m.bodies[b];
    p.name = body.name;
    p.first_particle = next;
    p.size = body.size();
    p.margin = m.collision_margin;
    next += body.size();
  }
  if (next != model.size()) {
    throw std::invalid_argument(
        format("the bodies hold %d particles, the scene's network %d", next, model.size()));
  }
  for (std::size_t k = 0; k < model.springs.size(); ++k) {
    const Spring& s = model.springs[k];
    const int b = owner[static_cast<std::size_t>(s.i)];
    if (b != owner[static_cast<std::size_t>(s.j)]) {
      throw std::invalid_argument(
          format("spring %zu joins particles %d and %d of two bodies", k, s.i, s.j));
    }
    m.bodies[static_cast<std::size_t>(b)].springs.push_back(static_cast<int>(k));
  }

  double size = 1.0;
  if (model.size() > 0) {
    size = std::max(
        size, (scene.initial.x.rowwise().maxCoeff() - scene.initial.x.rowwise().minCoeff()).norm());
  }
  const double still = 1e-6 * size;  // m/s: "at rest", as plan_friction's
  std::vector<Box3> boxes;
  std::vector<bool> resting(nb, false);
  for (std::size_t b = 0; b < nb; ++b) {
    const BulletBodyPlan& p = m.bodies[b];
    boxes.push_back(box_of(scene.initial.x.middleCols(p.first_particle, p.size),
                           0.5 * scene.bodies[b].own.collision.thickness));
    resting[b] = at_rest(model, scene.initial, p.first_particle, p.size, still);
  }

  bool any_contact = false;
  for (std::size_t b = 0; b < nb; ++b) {
    const scene::SceneBody& body = scene.bodies[b];
    const CollisionSettings& c = body.own.collision;
    BulletBodyPlan& p = m.bodies[b];
    if (!has_contact(c)) continue;
    any_contact = true;
    p.with_bodies = c.with_bodies;
    p.self = c.self && !classic;
    // Margins: Bullet detects a node–face pair of two bodies within the sum of their margins
    // and of a body with itself within twice its margin (btSoftBody::defaultCollisionHandler:
    // CollideVF_DD, CollideFF_DD), and pushes it back to that distance: half the thickness
    // keeps ½ (h_A + h_B) and h, ressort's distances (engine/README.md §15).
    p.margin = 0.5 * c.thickness;
    if (!classic || c.with_bodies) {
      p.faces = bullet_faces(scene::body_def(scene, b));
      p.faces_from_lattice = body.own.embedding.rows() > 0;
    }
    // Friction regime (one coefficient, as for colliders, compare/README.md §7): μs when the
    // body starts at rest touching another body with contact that is at rest too, else μd.
    bool rests = false;
    for (std::size_t o = 0; o < nb && !rests; ++o) {
      rests = o != b && resting[b] && resting[o] && scene.bodies[o].own.collision.with_bodies &&
              c.with_bodies && boxes[b].overlaps(boxes[o]);
    }
    const Surface& s = c.surface;
    const double mu = rests ? s.static_friction : s.dynamic_friction;
    // Deformable world: a pair's coefficient is kDF_A × kDF_B (CollideVF_DD, CollideFF_DD), so
    // kDF = √μ gives ressort's √(μ_A μ_B) and a body with itself μ. Classic world: the larger
    // of the two kDF (CollideVF_SS), so kDF = μ.
    p.friction = classic ? mu : std::sqrt(mu);
    if (s.static_friction != s.dynamic_friction) {
      m.limitations.push_back(
          format("body \"%s\": μs = %g ≠ μd = %g, but Bullet has one coefficient for sticking and "
                 "sliding; used μ = %g, the %s",
                 p.name.c_str(), s.static_friction, s.dynamic_friction, mu,
                 rests ? "static one (it starts at rest on another body)"
                       : "sliding one (it does not start at rest on another body)"));
    }
    if (s.restitution > 0.0) {
      m.limitations.push_back(format(
          "body \"%s\": restitution e = %g; Bullet's contacts between soft bodies are inelastic "
          "(e = 0)",
          p.name.c_str(), s.restitution));
    }
    if (p.faces_from_lattice) {
      m.limitations.push_back(format(
          "body \"%s\": its drawn surface rides its lattice (embedding), and Bullet's faces must "
          "be on its nodes; it collides through the lattice's boundary (%zu triangles), which "
          "encloses the drawn surface, so its contacts are made up to a cell outside it",
          p.name.c_str(), p.faces.size()));
    }
    if (p.faces.empty() && (!classic || c.with_bodies)) {
      m.limitations.push_back(format(
          "body \"%s\": no faces for Bullet (no triangles%s): only its nodes meet the other "
          "bodies' faces%s",
          p.name.c_str(), body.own.embedding.rows() > 0 ? " on its particles, and no lattice" : "",
          c.self ? ", and it has no self-collision" : ""));
    }
    if (c.self && classic) {
      m.limitations.push_back(
          format("body \"%s\": self-collision: none in the classic world (VF_SS skips a body with "
                 "itself, and cluster self-collision CL_SELF cannot be switched on in Bullet 3.24: "
                 "btSoftBody::defaultCollisionHandler matches CL_SS alone); omitted",
                 p.name.c_str()));
    }
    m.limitations.push_back(format(
        "body \"%s\": collision margin %g m, half its thickness: Bullet keeps it ½ (h_A + h_B) "
        "from other bodies%s as ressort does%s",
        p.name.c_str(), p.margin, p.self ? " and h from itself" : "",
        model.colliders.empty()
            ? ""
            : format(", but holds its nodes %g m from the colliders (ressort: on their surface)",
                     p.margin)
                  .c_str()));
  }
  if (!any_contact) return;

  // Pairs Bullet collides that ressort does not. The deformable world collides every two bodies
  // whose m_cfg.collisions both have VF_DD, with no filter (performDeformableCollisionDetection
  // loops over all pairs); a self-colliding body needs VF_DD too.
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = a + 1; b < nb; ++b) {
      const CollisionSettings& ca = scene.bodies[a].own.collision;
      const CollisionSettings& cb = scene.bodies[b].own.collision;
      const bool bullet_pair =
          classic ? ca.with_bodies && cb.with_bodies : has_contact(ca) && has_contact(cb);
      const bool ressort_pair = ca.with_bodies && cb.with_bodies && filters_pass(ca, cb);
      if (bullet_pair && !ressort_pair) {
        m.limitations.push_back(format(
            "bodies \"%s\" and \"%s\" do not collide in ressort (%s), but Bullet collides every "
            "two bodies that have %s, with no filter",
            m.bodies[a].name.c_str(), m.bodies[b].name.c_str(),
            ca.with_bodies && cb.with_bodies ? "their collision filters" : "with_bodies is off",
            classic ? "VF_SS" : "VF_DD (needed for self-collision too)"));
      }
    }

  // Colliders: Bullet's coefficient is the soft body's kDF × the rigid body's friction
  // (CollideSDF_RD), one friction per rigid body, so it is μ / κ with κ the kDF every body
  // shares: exact when the bodies with contact have one μ, and the bodies without contact are
  // given κ (their kDF touches nothing else).
  std::vector<double> kdf;
  for (std::size_t b = 0; b < nb; ++b)
    if (has_contact(scene.bodies[b].own.collision) && m.bodies[b].friction > 0.0)
      kdf.push_back(m.bodies[b].friction);
  double kappa = 1.0;
  if (!kdf.empty()) {
    const bool one = std::all_of(kdf.begin(), kdf.end(), [&](double k) { return k == kdf[0]; });
    double log_sum = 0.0;
    for (double k : kdf) log_sum += std::log(k);
    kappa = one ? kdf[0] : std::exp(log_sum / static_cast<double>(kdf.size()));
  }
  for (std::size_t b = 0; b < nb; ++b)
    if (!has_contact(scene.bodies[b].own.collision)) m.bodies[b].friction = kappa;
  for (std::size_t c = 0; c < m.friction.size(); ++c) {
    const double mu = m.friction[c];
    m.friction[c] = mu / kappa;
    if (mu == 0.0) continue;
    for (std::size_t b = 0; b < nb; ++b) {
      if (!has_contact(scene.bodies[b].own.collision)) continue;
      const double effective = m.bodies[b].friction * m.friction[c];
      if (std::abs(effective - mu) <= 1e-12 * mu) continue;
      m.limitations.push_back(format(
          "collider %zu: μ = %g, but with body \"%s\" Bullet's coefficient is kDF × the "
          "collider's friction = %g × %g = %g (one friction per rigid body, and kDF also sets "
          "the friction between bodies)",
          c, mu, m.bodies[b].name.c_str(), m.bodies[b].friction, m.friction[c], effective));
    }
  }
  if (classic) {
    m.limitations.push_back(
        "contacts between bodies in the classic world: node–face position corrections "
        "(CollideVF_SS) with friction max(kDF_A, kDF_B) as a stick-or-scale rule, found within "
        "the sum of the margins plus twice the node's last displacement; qualitative");
  } else {
    m.notes.push_back(
        "friction between bodies: Bullet's coefficient for a node–face contact is kDF_A × "
        "kDF_B, so each body's kDF is √μ of its surface: a pair gets √(μ_A μ_B), ressort's rule, "
        "a body with itself μ");
    m.limitations.push_back(
        "contacts between bodies: Bullet 3.24 finds node–face pairs within the margins at the "
        "start of each step and answers them with impulses after the solve "
        "(btSoftBody::applyRepulsionForce); there are no edge–edge contacts, and its continuous "
        "detection (performGeometricCollisions) registers crossings that no impulse answers, so "
        "a node that moves more than the margins in one step can pass through a face");
    m.notes.push_back(
        "Bullet shuffles the contacts between bodies with a generator global to the process "
        "(btSoftBody.h's `seed`, never reset): a run with such contacts depends on the runs "
        "before it in the same process");
  }
}

}  // namespace ressort::compare::detail
