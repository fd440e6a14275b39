#include "collide/collision_solver.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "collide/geometry.hpp"
#include "ressort/checkpoint.hpp"

namespace ressort::collide {

SurfaceEdges SurfaceEdges::of(const std::vector<std::array<int, 3>>& triangles) {
  SurfaceEdges e;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      e.edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(e.edges.begin(), e.edges.end());
  e.edges.erase(std::unique(e.edges.begin(), e.edges.end()), e.edges.end());
  return e;
}

namespace {
bool shares_vertex(const std::array<int, 3>& a, int na, const std::array<int, 3>& b, int nb) {
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (a[static_cast<std::size_t>(i)] == b[static_cast<std::size_t>(j)]) return true;
  return false;
}
Aabb merge(const Aabb& a, const Aabb& b) { return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)}; }
}  // namespace

CollisionReport CollisionSolver::solve(std::span<const CollisionBody> bodies, double h,
                                       bool again) {
  CollisionReport report;
  for (const CollisionBody& b : bodies)
    if (!b.start->x.allFinite() || !b.end->x.allFinite() || !b.end->v.allFinite()) return report;
  gather(bodies, h);
  if (triangles_.empty() && edges_.empty()) return report;

  // Start distances are found by the first pass that tests a pair, for this step.
  if (!again) ++solves_;
  for (PairCache& c : vt_cache_) c.start = kUnknown;
  for (PairCache& c : ee_cache_) c.start = kUnknown;
  boxes(h);
  contacts_.clear();
  entries_.clear();
  sweep(Pass::proximity, h);
  report.contact_sweeps = solve_contacts(again);
  for (const Contact& c : contacts_)
    if (c.normal_impulse > 0.0 || c.recovery_impulse > 0.0) ++report.proximity;
  int met = 0;
  for (int pass = 0; pass < kCcdPasses; ++pass) {
    boxes(h);
    ++report.ccd_passes;
    met = sweep(Pass::ccd, h);
    report.ccd += met;
    if (met == 0) break;
  }
  // The fail-safe: zones of particles moving as one until no pair meets.
  if (met > 0) {
    for (std::size_t p = 0; p < zone_.size(); ++p) zone_[p] = static_cast<int>(p);
    constexpr int kMaxRounds = 64;
    for (int round = 0; round < kMaxRounds; ++round) {
      boxes(h);
      meeting_.clear();
      if (sweep(Pass::detect, h) == 0) break;
      ++report.zone_rounds;
      merge_zones();
    }
    for (std::size_t p = 0; p < zone_.size(); ++p)
      if (report.zone_rounds > 0 &&
          zone_count_[static_cast<std::size_t>(find(static_cast<int>(p)))] > 1)
        ++report.zone_particles;
  }

  // Back into the bodies: only the particles whose path a contact changed, so that the others
  // keep the integrator's result bit for bit.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const CollisionBody& body = bodies_[b];
    for (int j = 0; j < body.model->size(); ++j) {
      const Eigen::Index g = particle_offset_[b] + j;
      if (u_.col(g) == u0_.col(g)) continue;
      body.end->x.col(j) = body.start->x.col(j) + h * u_.col(g);
      body.end->v.col(j) += u_.col(g) - w_.col(g) - u0_.col(g);
      (*body.touched)[static_cast<std::size_t>(j)] = 1;
    }
  }
  return report;
}

void CollisionSolver::save(CollisionCheckpoint& out) const {
  out.solves = solves_;
  out.candidates_valid = candidates_valid_;
  out.loose_boxes.clear();
  out.vertex_triangle.clear();
  out.edge_edge.clear();
  if (!candidates_valid_) return;  // the next solve finds them again: nothing of them is read
  out.loose_boxes.reserve(loose_vertex_boxes_.size());
  for (const Aabb& b : loose_vertex_boxes_)
    out.loose_boxes.push_back({b.lo.x(), b.lo.y(), b.lo.z(), b.hi.x(), b.hi.y(), b.hi.z()});
  const auto pairs = [](const std::vector<std::array<int, 2>>& pairs,
                        const std::vector<PairCache>& cache, std::vector<CollisionPair>& into) {
    into.reserve(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const PairCache& c = cache[k];
      into.push_back({pairs[k],
                      c.solve,
                      c.normal,
                      {c.friction.x(), c.friction.y(), c.friction.z()},
                      c.recovery});
    }
  };
  pairs(vt_pairs_, vt_cache_, out.vertex_triangle);
  pairs(ee_pairs_, ee_cache_, out.edge_edge);
}

std::string CollisionSolver::mismatch(const CollisionCheckpoint& saved,
                                      std::span<const CollisionBody> bodies) {
  if (saved.solves < 0) return "its collision solve count is negative";
  if (!saved.candidates_valid) {
    if (!saved.loose_boxes.empty() || !saved.vertex_triangle.empty() || !saved.edge_edge.empty())
      return "it has collision pairs without current candidates";
    return {};
  }
  std::size_t vertices = 0, triangles = 0, edges = 0;
  for (const CollisionBody& b : bodies) {
    vertices += static_cast<std::size_t>(b.surface->vertices);
    triangles += b.surface->triangles.size();
    edges += b.edges->edges.size();
  }
  if (saved.loose_boxes.size() != vertices)
    return std::to_string(saved.loose_boxes.size()) + " loose collision boxes, its colliding " +
           "bodies have " + std::to_string(vertices) + " surface vertices";
  const auto within = [](int k, std::size_t n) {
    return k >= 0 && static_cast<std::size_t>(k) < n;
  };
  const auto dated = [&](const CollisionPair& p) {
    return p.solve >= -1 && p.solve <= saved.solves;
  };
  for (const CollisionPair& p : saved.vertex_triangle)
    if (!within(p.primitives[0], vertices) || !within(p.primitives[1], triangles) || !dated(p))
      return "a vertex-triangle collision pair is not of its colliding bodies' surfaces";
  for (const CollisionPair& p : saved.edge_edge)
    if (!within(p.primitives[0], edges) || !within(p.primitives[1], edges) ||
        p.primitives[0] >= p.primitives[1] || !dated(p))
      return "an edge-edge collision pair is not of its colliding bodies' surfaces";
  return {};
}

void CollisionSolver::restore(const CollisionCheckpoint& saved,
                              std::span<const CollisionBody> bodies) {
  bodies_.assign(bodies.begin(), bodies.end());
  solves_ = saved.solves;
  candidates_valid_ = saved.candidates_valid;
  loose_vertex_boxes_.clear();
  for (const std::array<double, 6>& b : saved.loose_boxes)
    loose_vertex_boxes_.push_back(
        {Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5])});
  const auto pairs = [](const std::vector<CollisionPair>& from, std::vector<std::array<int, 2>>& to,
                        std::vector<PairCache>& cache) {
    to.clear();
    cache.clear();
    for (const CollisionPair& p : from) {
      to.push_back(p.primitives);
      cache.push_back({kUnknown, p.solve, p.normal,
                       Eigen::Vector3d(p.friction[0], p.friction[1], p.friction[2]), p.recovery});
    }
  };
  pairs(saved.vertex_triangle, vt_pairs_, vt_cache_);
  pairs(saved.edge_edge, ee_pairs_, ee_cache_);
}

void CollisionSolver::gather(std::span<const CollisionBody> bodies, double h) {
  // The candidate pairs carry over from the last step only for the same bodies and surfaces.
  bool same = bodies.size() == bodies_.size();
  for (std::size_t b = 0; same && b < bodies.size(); ++b)
    same = bodies[b].surface == bodies_[b].surface && bodies[b].settings == bodies_[b].settings &&
           bodies[b].model->size() == bodies_[b].model->size();
  if (!same) candidates_valid_ = false;
  bodies_.assign(bodies.begin(), bodies.end());
  const std::size_t n = bodies_.size();
  vertex_offset_.assign(n + 1, 0);
  particle_offset_.assign(n + 1, 0);
  for (std::size_t b = 0; b < n; ++b) {
    vertex_offset_[b + 1] = vertex_offset_[b] + bodies_[b].surface->vertices;
    particle_offset_[b + 1] = particle_offset_[b] + bodies_[b].model->size();
  }
  const int vertices = vertex_offset_[n], particles = particle_offset_[n];
  x0_.resize(3, vertices);
  u_.resize(3, particles);
  v0_.resize(3, particles);
  inv_mass_.resize(particles);
  vertex_body_.resize(static_cast<std::size_t>(vertices));
  particle_body_.resize(static_cast<std::size_t>(particles));
  zone_.resize(static_cast<std::size_t>(particles));
  triangles_.clear();
  edges_.clear();
  surfaces_.resize(n * n);
  for (std::size_t b = 0; b < n; ++b) {
    const CollisionBody& body = bodies_[b];
    const int vo = vertex_offset_[b], po = particle_offset_[b];
    for (int s = 0; s < body.surface->vertices; ++s) {
      x0_.col(vo + s) = body.surface->at(body.start->x, s);
      vertex_body_[static_cast<std::size_t>(vo + s)] = static_cast<int>(b);
    }
    for (int j = 0; j < body.model->size(); ++j) {
      u_.col(po + j) = (body.end->x.col(j) - body.start->x.col(j)) / h;
      v0_.col(po + j) = body.start->v.col(j);
      inv_mass_[po + j] = body.model->is_pinned(j) ? 0.0 : 1.0 / body.model->mass[j];
      particle_body_[static_cast<std::size_t>(po + j)] = static_cast<int>(b);
    }
    for (const auto& t : body.surface->triangles)
      triangles_.push_back({{vo + t[0], vo + t[1], vo + t[2]}, static_cast<int>(b)});
    for (const auto& e : body.edges->edges)
      edges_.push_back({{vo + e[0], vo + e[1], -1}, static_cast<int>(b)});
    for (std::size_t c = 0; c < n; ++c)
      surfaces_[b * n + c] = combine(body.settings->surface, bodies_[c].settings->surface);
  }
  u0_ = u_;
  w_.setZero(3, particles);
}

Eigen::Vector3d CollisionSolver::vertex_velocity(int v, const Eigen::Matrix3Xd& u) const {
  const int b = vertex_body_[static_cast<std::size_t>(v)];
  const int po = particle_offset_[static_cast<std::size_t>(b)];
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  bodies_[static_cast<std::size_t>(b)].surface->for_each(
      v - vertex_offset_[static_cast<std::size_t>(b)],
      [&](int p, double w) { r += w * u.col(po + p); });
  return r;
}

void CollisionSolver::boxes(double h) {
  const Eigen::Index vertices = x0_.cols();
  vertex_boxes_.resize(static_cast<std::size_t>(vertices));
  displacement_.resize(static_cast<std::size_t>(vertices));
  bool escaped = !candidates_valid_;
  for (Eigen::Index v = 0; v < vertices; ++v) {
    const std::size_t k = static_cast<std::size_t>(v);
    // Half the body's thickness: two boxes then overlap whenever their primitives come within
    // the pair's thickness ½ (h_A + h_B) of each other during the step.
    const double pad = 0.5 * bodies_[static_cast<std::size_t>(vertex_body_[k])].settings->thickness;
    const Eigen::Vector3d step = h * vertex_velocity(static_cast<int>(v), u_);
    const Eigen::Vector3d a = x0_.col(v), b = a + step;
    displacement_[k] = step.norm();
    vertex_boxes_[k] = {a.cwiseMin(b).array() - pad, a.cwiseMax(b).array() + pad};
    if (!escaped)
      escaped = (vertex_boxes_[k].lo.array() < loose_vertex_boxes_[k].lo.array()).any() ||
                (vertex_boxes_[k].hi.array() > loose_vertex_boxes_[k].hi.array()).any();
  }
  primitive_boxes(vertex_boxes_, triangle_boxes_, edge_boxes_);
  if (escaped) candidates();
}

void CollisionSolver::primitive_boxes(const std::vector<Aabb>& vertex, std::vector<Aabb>& triangle,
                                      std::vector<Aabb>& edge) const {
  triangle.resize(triangles_.size());
  edge.resize(edges_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& v = triangles_[t].v;
    triangle[t] =
        merge(merge(vertex[static_cast<std::size_t>(v[0])], vertex[static_cast<std::size_t>(v[1])]),
              vertex[static_cast<std::size_t>(v[2])]);
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const auto& v = edges_[e].v;
    edge[e] = merge(vertex[static_cast<std::size_t>(v[0])], vertex[static_cast<std::size_t>(v[1])]);
  }
}

// The candidate pairs: primitives whose loose boxes (the swept boxes grown by another half
// thickness) overlap. Every pass of every step tests the current boxes of these pairs, and the
// candidates are found again only when a box leaves its loose box (or the bodies change): a pair
// whose current boxes overlap always has overlapping loose boxes, so none is missed.
void CollisionSolver::candidates() {
  candidates_valid_ = true;
  loose_vertex_boxes_.resize(vertex_boxes_.size());
  for (std::size_t v = 0; v < vertex_boxes_.size(); ++v) {
    const double pad = 0.5 * bodies_[static_cast<std::size_t>(vertex_body_[v])].settings->thickness;
    loose_vertex_boxes_[v] = {vertex_boxes_[v].lo.array() - pad, vertex_boxes_[v].hi.array() + pad};
  }
  primitive_boxes(loose_vertex_boxes_, loose_triangle_boxes_, loose_edge_boxes_);
  // Cells the size of a typical element, but never so small that the largest spans more than
  // eight per axis (a fast element would otherwise enter thousands of cells).
  double sum = 0.0, largest = 0.0;
  const std::vector<Aabb>& sizing = triangles_.empty() ? loose_edge_boxes_ : loose_triangle_boxes_;
  for (const Aabb& b : sizing) {
    const double extent = (b.hi - b.lo).maxCoeff();
    sum += extent;
    largest = std::max(largest, extent);
  }
  const double mean = sizing.empty() ? 0.0 : sum / static_cast<double>(sizing.size());
  double cell = std::max(mean, largest / 8.0);
  if (!(cell > 0.0)) cell = 1.0;

  vt_pairs_.clear();
  ee_pairs_.clear();
  if (!triangles_.empty()) {
    triangle_grid_.build(loose_triangle_boxes_, cell);
    for (std::size_t v = 0; v < loose_vertex_boxes_.size(); ++v) {
      const int bv = vertex_body_[v];
      triangle_grid_.query(loose_vertex_boxes_[v], loose_triangle_boxes_, [&](std::uint32_t t) {
        const Primitive& tri = triangles_[t];
        if (!pair_allowed(bv, tri.body)) return;
        if (bv == tri.body && shares_vertex({static_cast<int>(v), 0, 0}, 1, tri.v, 3)) return;
        vt_pairs_.push_back({static_cast<int>(v), static_cast<int>(t)});
      });
    }
  }
  edge_grid_.build(loose_edge_boxes_, cell);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Primitive& a = edges_[e];
    edge_grid_.query(loose_edge_boxes_[e], loose_edge_boxes_, [&](std::uint32_t f) {
      if (f <= e) return;  // each pair once
      const Primitive& b = edges_[f];
      if (!pair_allowed(a.body, b.body)) return;
      if (a.body == b.body && shares_vertex(a.v, 2, b.v, 2)) return;
      ee_pairs_.push_back({static_cast<int>(e), static_cast<int>(f)});
    });
  }
  vt_cache_.assign(vt_pairs_.size(), PairCache{});
  ee_cache_.assign(ee_pairs_.size(), PairCache{});
}

bool CollisionSolver::pair_allowed(int a, int b) const {
  const CollisionSettings& sa = *bodies_[static_cast<std::size_t>(a)].settings;
  if (a == b) return sa.self;
  const CollisionSettings& sb = *bodies_[static_cast<std::size_t>(b)].settings;
  return sa.with_bodies && sb.with_bodies && filters_pass(sa, sb);
}

double CollisionSolver::pair_thickness(int a, int b) const {
  return 0.5 * (bodies_[static_cast<std::size_t>(a)].settings->thickness +
                bodies_[static_cast<std::size_t>(b)].settings->thickness);
}

const Surface& CollisionSolver::pair_surface(int a, int b) const {
  return surfaces_[static_cast<std::size_t>(a) * bodies_.size() + static_cast<std::size_t>(b)];
}

int CollisionSolver::sweep(Pass pass, double h) {
  int found = 0;
  for (std::size_t k = 0; k < vt_pairs_.size(); ++k) {
    const auto [v, t] = vt_pairs_[k];
    if (!vertex_boxes_[static_cast<std::size_t>(v)].overlaps(
            triangle_boxes_[static_cast<std::size_t>(t)]))
      continue;
    const Primitive& tri = triangles_[static_cast<std::size_t>(t)];
    if (pair(pass, {v, tri.v[0], tri.v[1], tri.v[2]}, vertex_body_[static_cast<std::size_t>(v)],
             tri.body, /*vertex_face=*/true, h, vt_cache_[k]))
      ++found;
  }
  for (std::size_t k = 0; k < ee_pairs_.size(); ++k) {
    const auto [e, f] = ee_pairs_[k];
    if (!edge_boxes_[static_cast<std::size_t>(e)].overlaps(
            edge_boxes_[static_cast<std::size_t>(f)]))
      continue;
    const Primitive& a = edges_[static_cast<std::size_t>(e)];
    const Primitive& b = edges_[static_cast<std::size_t>(f)];
    if (pair(pass, {a.v[0], a.v[1], b.v[0], b.v[1]}, a.body, b.body, /*vertex_face=*/false, h,
             ee_cache_[k]))
      ++found;
  }
  return found;
}

CollisionSolver::Stencil CollisionSolver::stencil(const std::array<int, 4>& points,
                                                  const std::array<double, 4>& beta) const {
  Stencil s;
  for (std::size_t k = 0; k < 4; ++k) {
    const int b = vertex_body_[static_cast<std::size_t>(points[k])];
    const int po = particle_offset_[static_cast<std::size_t>(b)];
    bodies_[static_cast<std::size_t>(b)].surface->for_each(
        points[k] - vertex_offset_[static_cast<std::size_t>(b)],
        [&](int p, double w) { s.add(po + p, beta[k] * w); });
  }
  return s;
}

Eigen::Vector3d CollisionSolver::relative(const Stencil& s,
                                          const Eigen::Matrix3Xd& velocity) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int k = 0; k < s.size; ++k)
    r += s.alpha[static_cast<std::size_t>(k)] *
         velocity.col(s.particle[static_cast<std::size_t>(k)]);
  return r;
}

double CollisionSolver::mass_weight(const Stencil& s) const {
  double K = 0.0;
  for (int k = 0; k < s.size; ++k) {
    const double a = s.alpha[static_cast<std::size_t>(k)];
    K += a * a * inv_mass_[s.particle[static_cast<std::size_t>(k)]];
  }
  return K;
}

// Impulse P on the contact's points: Δu_j = α_j P / m_j (Σ α_j = 0: momentum is kept).
void CollisionSolver::apply(const Stencil& s, const Eigen::Vector3d& P, Eigen::Matrix3Xd& into) {
  for (int k = 0; k < s.size; ++k) {
    const int p = s.particle[static_cast<std::size_t>(k)];
    into.col(p) += (s.alpha[static_cast<std::size_t>(k)] * inv_mass_[p]) * P;
  }
}

Eigen::Vector3d CollisionSolver::relative(const Contact& c,
                                          const Eigen::Matrix3Xd& velocity) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int k = c.first; k < c.first + c.size; ++k) {
    const Entry& e = entries_[static_cast<std::size_t>(k)];
    r += e.alpha * velocity.col(e.particle);
  }
  return r;
}

void CollisionSolver::apply(const Contact& c, const Eigen::Vector3d& P,
                            Eigen::Matrix3Xd& into) const {
  for (int k = c.first; k < c.first + c.size; ++k) {
    const Entry& e = entries_[static_cast<std::size_t>(k)];
    into.col(e.particle) += e.weight * P;
  }
}

bool CollisionSolver::respond(const Stencil& s, const Eigen::Vector3d& n, double vn_target,
                              double vn0, const Surface& surface) {
  const Eigen::Vector3d v = relative(s, u_);
  const double vn = v.dot(n);
  // Restitution from the approach speed at the start of the step, as on the supports.
  const double target = vn0 < 0.0 ? std::max(vn_target, -surface.restitution * vn0) : vn_target;
  const double dn = target - vn;  // Δv_n, > 0
  if (!(dn > 0.0)) return false;
  const double K = mass_weight(s);
  if (!(K > 0.0)) return false;  // every particle of the contact is pinned
  // Coulomb friction from the normal impulse (the supports' rule).
  const Eigen::Vector3d vt = v - vn * n;
  const double speed_t = vt.norm();
  Eigen::Vector3d dv = dn * n;
  if (speed_t <= surface.static_friction * dn) {
    dv -= vt;
  } else {
    dv -= (surface.dynamic_friction * dn / speed_t) * vt;
  }
  apply(s, dv / K, u_);
  return true;
}

// Projected Gauss–Seidel over the proximity contacts (collision_solver.hpp, 1.). Each sweep
// brings every contact, in turn, to its targets given the others' current impulses, with its
// accumulated impulses kept feasible: λ_n ≥ 0, λ_w ≥ 0, and |λ_t| ≤ μs λ_n while sticking, else
// |λ_t| = μd λ_n against the slip. The recovery's share moves the positions only (it goes into
// w_, and u_ = velocity_ + w_), so that a pair held inside the thickness is pushed back out
// without being thrown apart: kept in the velocity, it would make resting contact chatter at
// ζ (thickness − d) / h (engine/README.md §15). The velocity part is held apart during the solve
// so that each correction reads and writes one matrix.
int CollisionSolver::solve_contacts(bool again) {
  if (contacts_.empty()) return 0;
  velocity_ = u_ - w_;
  // Warm start from the pair's impulses of the last step, made feasible for this step's normal.
  for (Contact& c : contacts_) {
    const PairCache& w = *c.cache;
    if (again || w.solve != solves_ - 1) continue;
    const Eigen::Vector3d& n = c.normal;
    c.normal_impulse = w.normal;
    c.friction_impulse = w.friction - w.friction.dot(n) * n;
    const double limit = c.surface->static_friction * c.normal_impulse;
    if (c.friction_impulse.norm() > limit) c.friction_impulse *= limit / c.friction_impulse.norm();
    c.recovery_impulse = c.recovery > 0.0 ? w.recovery : 0.0;
    apply(c, c.normal_impulse * n + c.friction_impulse, velocity_);
    apply(c, c.recovery_impulse * n, w_);
  }
  int sweeps = 0;
  while (sweeps < kContactIterations) {
    ++sweeps;
    double change = 0.0;  // largest squared relative speed a contact's correction made, m²/s²
    for (Contact& c : contacts_) {
      const Eigen::Vector3d& n = c.normal;
      if (c.recovery > 0.0) {
        const double wn = relative(c, w_).dot(n);
        const double next = std::max(0.0, c.recovery_impulse + (c.recovery - wn) * c.inv_K);
        const double d = next - c.recovery_impulse;
        if (d != 0.0) {
          c.recovery_impulse = next;
          apply(c, d * n, w_);
          change = std::max(change, d * d * c.K * c.K);
        }
      }
      const Eigen::Vector3d v = relative(c, velocity_);
      const double vn = v.dot(n);
      const double normal = std::max(0.0, c.normal_impulse + (c.target - vn) * c.inv_K);
      Eigen::Vector3d friction = c.friction_impulse - (v - vn * n) * c.inv_K;
      const double limit = c.surface->static_friction * normal;
      const double needed = friction.norm();
      if (needed > limit) friction *= c.surface->dynamic_friction * normal / needed;
      const Eigen::Vector3d d = (normal - c.normal_impulse) * n + (friction - c.friction_impulse);
      c.normal_impulse = normal;
      c.friction_impulse = friction;
      apply(c, d, velocity_);
      change = std::max(change, d.squaredNorm() * c.K * c.K);
    }
    if (change < kContactTolerance * kContactTolerance) break;
  }
  u_ = velocity_ + w_;
  // Kept for the next step's warm start (a second projection adds to the first's).
  for (const Contact& c : contacts_) {
    PairCache& w = *c.cache;
    if (w.solve != solves_) w = {w.start, solves_, 0.0, Eigen::Vector3d::Zero(), 0.0};
    w.normal += c.normal_impulse;
    w.friction += c.friction_impulse;
    w.recovery += c.recovery_impulse;
  }
  return sweeps;
}

CollisionSolver::Closest CollisionSolver::closest(const std::array<Eigen::Vector3d, 4>& y,
                                                  bool vertex_face) {
  if (vertex_face) {  // vertex y[0] against triangle y[1..3]
    const PointTriangle pt = point_triangle(y[0], y[1], y[2], y[3]);
    return {pt.distance, {1.0, -pt.weights[0], -pt.weights[1], -pt.weights[2]}, pt.normal};
  }
  const EdgeEdge ee = edge_edge(y[0], y[1], y[2], y[3]);  // edge y[0]y[1] against y[2]y[3]
  return {ee.distance, {1.0 - ee.s, ee.s, -(1.0 - ee.t), -ee.t}, ee.normal};
}

bool CollisionSolver::pair(Pass pass, const std::array<int, 4>& points, int body_a, int body_b,
                           bool vertex_face, double h, PairCache& cache) {
  const double thickness = pair_thickness(body_a, body_b);
  const Surface& surface = pair_surface(body_a, body_b);
  std::array<Eigen::Vector3d, 4> x, d;
  for (std::size_t k = 0; k < 4; ++k) x[k] = x0_.col(points[k]);

  if (pass == Pass::proximity) {
    const Closest c = closest(x, vertex_face);
    cache.start = c.distance;
    if (c.distance >= 2.0 * thickness) return false;  // farther: continuous detection's
    const Stencil s = stencil(points, c.beta);
    const double vn = relative(s, u_).dot(c.normal);
    if (c.distance + h * vn >= thickness) return false;  // ends the step far enough apart
    // A pair arriving from beyond the thickness stops at it; one closer than the thickness
    // stops approaching and recovers ζ of the gap per step (not all at once, which would throw
    // it apart), in its positions only. Restitution from the approach speed at the start of the
    // step, as on the supports.
    const double gap = thickness - c.distance;
    const double vn0 = relative(s, v0_).dot(c.normal);
    double target = gap > 0.0 ? 0.0 : gap / h;
    if (vn0 < 0.0) target = std::max(target, -surface.restitution * vn0);
    const double K = mass_weight(s);
    if (!(K > 0.0)) return false;  // every particle of the contact is pinned
    const int first = static_cast<int>(entries_.size());
    for (int k = 0; k < s.size; ++k) {
      const auto j = static_cast<std::size_t>(k);
      entries_.push_back({s.particle[j], s.alpha[j], s.alpha[j] * inv_mass_[s.particle[j]]});
    }
    contacts_.push_back({first, s.size, c.normal, target,
                         gap > 0.0 ? kProximityFraction * gap / h : 0.0, K, 1.0 / K, &surface,
                         &cache});
    return true;
  }

  // Continuous detection. First a bound: every point of a primitive moves by at most the largest
  // displacement of its corners, so primitives that start farther apart than their two largest
  // displacements (and the tolerance) cannot meet in this step.
  if (std::isnan(cache.start)) cache.start = closest(x, vertex_face).distance;
  const double start_distance = cache.start;
  const auto moved = [&](std::size_t from, std::size_t to) {
    double m = 0.0;
    for (std::size_t k = from; k < to; ++k)
      m = std::max(m, displacement_[static_cast<std::size_t>(points[k])]);
    return m;
  };
  const std::size_t split = vertex_face ? 1 : 2;
  if (start_distance - moved(0, split) - moved(split, 4) > kCcdTolerance * thickness) return false;
  // Then the first time in the step at which the pair is within the tolerance, among the
  // coplanarity cubic's roots and the end of the step (a path that ends exactly in contact need
  // not change the cubic's sign).
  for (std::size_t k = 0; k < 4; ++k) d[k] = h * vertex_velocity(points[k], u_);
  std::array<double, 4> times{};
  std::array<double, 3> roots{};
  const int n_roots = coplanarity_times(x, d, roots);
  std::copy(roots.begin(), roots.begin() + n_roots, times.begin());
  times[static_cast<std::size_t>(n_roots)] = 1.0;
  for (int r = 0; r <= n_roots; ++r) {
    const double tau = times[static_cast<std::size_t>(r)];
    std::array<Eigen::Vector3d, 4> y;
    for (std::size_t k = 0; k < 4; ++k) y[k] = x[k] + tau * d[k];
    const Closest c = closest(y, vertex_face);
    if (c.distance > kCcdTolerance * thickness) continue;
    // The normal of the plane they share there (the triangle's, or both edges'), or the
    // closest points' direction when that plane is degenerate.
    Eigen::Vector3d n = vertex_face ? Eigen::Vector3d((y[2] - y[1]).cross(y[3] - y[1]))
                                    : Eigen::Vector3d((y[1] - y[0]).cross(y[3] - y[2]));
    n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : c.normal;
    const Stencil s = stencil(points, c.beta);
    // Oriented towards the side the first primitive started on.
    double start_gap = 0.0;
    for (std::size_t k = 0; k < 4; ++k) start_gap += c.beta[k] * x[k].dot(n);
    if (start_gap < 0.0 || (start_gap == 0.0 && relative(s, u_).dot(n) > 0.0)) {
      n = -n;
      start_gap = -start_gap;
    }
    if (pass == Pass::detect) {
      if (one_zone(s)) return false;  // a zone translates: its own pairs cannot meet
      meeting_.push_back(s);
      return true;
    }
    const double target = (kCcdSeparation * thickness - start_gap) / h;
    respond(s, n, target, relative(s, v0_).dot(n), surface);
    return true;
  }
  return false;
}

int CollisionSolver::find(int p) {
  while (zone_[static_cast<std::size_t>(p)] != p) {
    int& parent = zone_[static_cast<std::size_t>(p)];
    parent = zone_[static_cast<std::size_t>(parent)];  // path halving
    p = parent;
  }
  return p;
}

void CollisionSolver::merge_zones() {
  for (const Stencil& s : meeting_) {
    const int first = find(s.particle[0]);
    for (int k = 1; k < s.size; ++k) {
      const int other = find(s.particle[static_cast<std::size_t>(k)]);
      if (other != first) zone_[static_cast<std::size_t>(other)] = first;
    }
  }
  // Each zone moves with its mass-weighted mean path velocity (a zone holding a pinned particle
  // moves with the pin: its mass is infinite). Singletons are left as they are.
  const Eigen::Index n = u_.cols();
  zone_momentum_.setZero(3, n);
  zone_recovery_.setZero(3, n);
  zone_mass_.setZero(n);
  zone_pin_.assign(static_cast<std::size_t>(n), -1);
  zone_count_.assign(static_cast<std::size_t>(n), 0);
  for (Eigen::Index p = 0; p < n; ++p) {
    const int r = find(static_cast<int>(p));
    ++zone_count_[static_cast<std::size_t>(r)];
    if (inv_mass_[p] == 0.0) {
      if (zone_pin_[static_cast<std::size_t>(r)] < 0)
        zone_pin_[static_cast<std::size_t>(r)] = static_cast<int>(p);
      continue;
    }
    zone_momentum_.col(r) += u_.col(p) / inv_mass_[p];
    zone_recovery_.col(r) += w_.col(p) / inv_mass_[p];
    zone_mass_[r] += 1.0 / inv_mass_[p];
  }
  for (Eigen::Index p = 0; p < n; ++p) {
    const int r = find(static_cast<int>(p));
    if (zone_count_[static_cast<std::size_t>(r)] < 2 || inv_mass_[p] == 0.0) continue;
    const int pinned = zone_pin_[static_cast<std::size_t>(r)];
    u_.col(p) = pinned >= 0 ? Eigen::Vector3d(u_.col(pinned))
                            : Eigen::Vector3d(zone_momentum_.col(r) / zone_mass_[r]);
    // The recovery share too is the zone's mean, so that the velocities keep the momentum.
    w_.col(p) = pinned >= 0 ? Eigen::Vector3d(w_.col(pinned))
                            : Eigen::Vector3d(zone_recovery_.col(r) / zone_mass_[r]);
  }
}

bool CollisionSolver::one_zone(const Stencil& s) {
  const int first = find(s.particle[0]);
  for (int k = 1; k < s.size; ++k)
    if (find(s.particle[static_cast<std::size_t>(k)]) != first) return false;
  return true;
}

}  // namespace ressort::collide
