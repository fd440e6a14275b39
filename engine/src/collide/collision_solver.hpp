#pragma once
// Contact between the surfaces of bodies and of a body with itself, as a projection of the step
// every integrator predicted, after the supports (engine/README.md, "Collisions between bodies").
// Bridson, Fedkiw & Anderson 2002 ("Robust treatment of collisions, contact and friction for
// cloth animation") with Provot's rigid impact zones (1997; Harmon et al. 2008) as the fail-safe:
//
//  1. proximity: every vertex–triangle and edge–edge pair within twice the pair's thickness at the
//     start of the step and predicted to end closer than the thickness is a contact whose normal
//     impulse stops it at the thickness (or, already closer, stops its approach and brings it a
//     fraction ζ of the way back, in its positions only), with Coulomb friction (the supports'
//     rule: stick while the friction impulse needed is ≤ μs times the normal one, else slide
//     against μd times it). Contacts share particles (a lattice particle carries many surface
//     vertices), so their impulses are solved together: projected Gauss–Seidel on each
//     contact's accumulated impulse (λ_n ≥ 0; Catto 2005, "sequential impulses"), which can
//     take back what an earlier contact over-applied — one pass of incremental impulses cannot,
//     and leaves resting contact switching on and off between steps (engine/README.md §15);
//  2. continuous detection: the path of the step, x(t) + τ h u (τ in [0, 1]), is tested for
//     every pair (the coplanarity cubic, then the distance at its roots); a pair that meets gets
//     the impulse that ends it a tenth of the thickness apart; repeated up to kCcdPasses times;
//  3. impact zones: pairs still meeting merge their particles into zones that move as one,
//     with the zone's mass-weighted mean velocity — a translation, so nothing inside a zone can
//     cross, and linear momentum is kept — until no pair meets. What it guarantees: a start free
//     of crossings ends the step free of crossings.
//
// Every impulse P acts on the particles that carry the contact's points: a contact point is
// Σ_j α_j x_j (the triangle's barycentric weights through the surface embedding; α sums to +1 on
// one side and −1 on the other), Δv_j = α_j P / m_j, so Σ_j m_j Δv_j = P Σ_j α_j = 0: momentum is
// conserved; the relative velocity changes by K P with K = Σ_j α_j² / m_j.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "collide/box_grid.hpp"
#include "ressort/collision.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"
#include "surface_map.hpp"

namespace ressort {
struct CollisionCheckpoint;  // ressort/checkpoint.hpp
}  // namespace ressort

namespace ressort::collide {

/// The unique edges of a surface's triangles, built once per body.
struct SurfaceEdges {
  std::vector<std::array<int, 2>> edges;
  static SurfaceEdges of(const std::vector<std::array<int, 3>>& triangles);
};

/// One body as the solver sees it for a step.
struct CollisionBody {
  const Model* model;
  const SurfaceMap* surface;
  const SurfaceEdges* edges;
  const CollisionSettings* settings;
  const State* start;          // the accepted state at t
  State* end;                  // the predicted state at t + h, corrected in place
  std::vector<char>* touched;  // set (never cleared) for each particle a collision moved
};

/// What one solve did (one step's counts).
using CollisionReport = CollisionStats;

class CollisionSolver {
 public:
  /// Corrects the bodies' predicted states over the step h. Bodies whose start or predicted
  /// state is not finite are left to the guard. `again`: a second projection of the same step
  /// (implicit Euler's, after its constrained solve), which the first one's impulses, already
  /// in the state, do not warm-start; what it adds is kept with them for the next step.
  CollisionReport solve(std::span<const CollisionBody> bodies, double h, bool again = false);

  // --- Checkpoints (World::checkpoint(), ressort/checkpoint.hpp) ---
  // What survives from one solve() to the next and changes later results: the candidate pairs
  // (their order is the Gauss–Seidel order), their caches' impulses (the warm start), the solve
  // count those are dated by, whether the candidates are current and the loose vertex boxes that
  // decide it, and which bodies they are of. The rest, the caches' start distances included, is
  // rebuilt by every solve.

  /// The bodies of the last solve (empty before the first): the next solve keeps the candidate
  /// pairs only for the same surfaces and settings (by address) and particle counts.
  std::span<const CollisionBody> last_bodies() const { return bodies_; }
  /// The carried state into `out`: solves, candidates_valid and, with it, the loose boxes and
  /// pairs (not `bodies` nor `stats`, which are the world's).
  void save(CollisionCheckpoint& out) const;
  /// Why `saved` cannot be put back with `bodies` standing for the last solve's, or "": its
  /// boxes and primitives must be those of their surfaces, its impulses dated at most `solves`.
  static std::string mismatch(const CollisionCheckpoint& saved,
                              std::span<const CollisionBody> bodies);
  /// Puts back what save() took (checked by mismatch()), `bodies` standing for the last solve's:
  /// the next solves are then those of the solver it came from, bit for bit.
  void restore(const CollisionCheckpoint& saved, std::span<const CollisionBody> bodies);

  static constexpr double kProximityFraction = 0.1;  // ζ, of the gap to the thickness per step
  static constexpr double kCcdSeparation = 0.1;      // of the thickness, after a CCD impulse
  static constexpr double kCcdTolerance = 0.01;      // of the thickness: "they meet"
  static constexpr int kCcdPasses = 8;
  // Projected Gauss–Seidel sweeps, at most: Box2D's default velocity iterations (Catto 2005);
  // with the warm start, resting contacts need few (engine/README.md §15, "Cost").
  static constexpr int kContactIterations = 8;
  static constexpr double kContactTolerance = 1e-9;  // m/s: a sweep changing less has converged

 private:
  struct Primitive {
    std::array<int, 3> v;  // global surface vertices (edges use two)
    int body;
  };
  // A contact's particles and coefficients α_j (at most 4 points × their embedding weights).
  struct Stencil {
    std::array<int, 32> particle;
    std::array<double, 32> alpha;
    int size = 0;
    void add(int p, double a) {
      for (int k = 0; k < size; ++k)
        if (particle[static_cast<std::size_t>(k)] == p) {
          alpha[static_cast<std::size_t>(k)] += a;
          return;
        }
      if (size < 32) {
        particle[static_cast<std::size_t>(size)] = p;
        alpha[static_cast<std::size_t>(size++)] = a;
      }
    }
  };
  enum class Pass { proximity, ccd, detect };

  void gather(std::span<const CollisionBody> bodies, double h);
  void boxes(double h);
  void primitive_boxes(const std::vector<Aabb>& vertex, std::vector<Aabb>& triangle,
                       std::vector<Aabb>& edge) const;
  void candidates();
  int sweep(Pass pass, double h);  // pairs found (and, but for detect, answered)
  // Where a pair of primitives is closest: the distance, the contact's weights β on its four
  // points (Σ β = 0) and the unit normal from the second primitive to the first.
  struct Closest {
    double distance;
    std::array<double, 4> beta;
    Eigen::Vector3d normal;
  };
  // What a candidate pair keeps: its distance at the start of the step (NaN: not yet known),
  // and the accumulated impulses of its proximity contact in the last step (N·s), which start
  // the next step's solve (warm start: a resting contact needs the same impulses step after
  // step, and starting from them the solve converges there instead of cycling).
  struct PairCache {
    double start = std::numeric_limits<double>::quiet_NaN();
    std::int64_t solve = -1;  // the solve() that wrote the impulses
    double normal = 0.0;
    Eigen::Vector3d friction = Eigen::Vector3d::Zero();
    double recovery = 0.0;
  };
  // One vertex–face (points v, a, b, c) or edge–edge (p0, p1, q0, q1) pair of bodies a and b.
  bool pair(Pass pass, const std::array<int, 4>& points, int body_a, int body_b, bool vertex_face,
            double h, PairCache& cache);
  static Closest closest(const std::array<Eigen::Vector3d, 4>& y, bool vertex_face);
  Stencil stencil(const std::array<int, 4>& points, const std::array<double, 4>& beta) const;
  Eigen::Vector3d relative(const Stencil& s, const Eigen::Matrix3Xd& velocity) const;
  // Applies the contact response for normal n: the relative normal speed brought to vn_target
  // (or the restitution's), with friction (a continuous-detection impulse, alone).
  bool respond(const Stencil& s, const Eigen::Vector3d& n, double vn_target, double vn0,
               const Surface& surface);
  // One particle of a proximity contact: α_j and α_j / m_j (the impulse's share, Δu_j = α_j P /
  // m_j). Held in one flat array (entries_) rather than in a Stencil per contact, which is 32
  // entries long for a jelly's embedded surface: the solve's sweeps stream these.
  struct Entry {
    int particle;
    double alpha, weight;
  };
  // A proximity contact, its particles entries_[first, first + size), and its accumulated
  // impulses (N·s): normal λ_n ≥ 0 and friction λ_t on the velocities, λ_w ≥ 0 on the positions
  // only (the recovery).
  struct Contact {
    int first, size;
    Eigen::Vector3d normal;
    double target;    // relative normal velocity to reach at least, m/s
    double recovery;  // relative normal path speed of the positions' share, m/s
    double K;         // Σ α² / m: relative velocity change per unit impulse, 1/kg
    double inv_K;     // 1 / K, kg (the sweeps multiply by it instead of dividing)
    const Surface* surface;
    PairCache* cache;
    double normal_impulse = 0.0;
    Eigen::Vector3d friction_impulse = Eigen::Vector3d::Zero();
    double recovery_impulse = 0.0;
  };
  Eigen::Vector3d relative(const Contact& c, const Eigen::Matrix3Xd& velocity) const;
  void apply(const Contact& c, const Eigen::Vector3d& P, Eigen::Matrix3Xd& into) const;
  double mass_weight(const Stencil& s) const;
  void apply(const Stencil& s, const Eigen::Vector3d& P, Eigen::Matrix3Xd& into);
  int solve_contacts(bool again);  // the proximity contacts' impulses, into u_ and w_; sweeps
  bool pair_allowed(int body_a, int body_b) const;
  double pair_thickness(int body_a, int body_b) const;
  const Surface& pair_surface(int body_a, int body_b) const;
  Eigen::Vector3d vertex_velocity(int v, const Eigen::Matrix3Xd& u) const;
  void merge_zones();
  int find(int p);
  bool one_zone(const Stencil& s);

  std::vector<CollisionBody> bodies_;
  std::vector<int> vertex_offset_, particle_offset_;
  std::vector<int> vertex_body_, particle_body_;
  std::vector<Primitive> triangles_, edges_;
  Eigen::Matrix3Xd x0_;  // surface vertices at t
  Eigen::Matrix3Xd u_;   // particle path velocities, (x(t+h) − x(t)) / h, as corrected
  Eigen::Matrix3Xd u0_;  // as predicted
  Eigen::Matrix3Xd w_;   // the part of u_ − u0_ that moves positions only (proximity recovery)
  Eigen::Matrix3Xd v0_;  // particle velocities at t (restitution)
  Eigen::VectorXd inv_mass_;
  std::vector<Aabb> vertex_boxes_, triangle_boxes_, edge_boxes_;
  BoxGrid triangle_grid_, edge_grid_;
  std::vector<Aabb> loose_vertex_boxes_, loose_triangle_boxes_, loose_edge_boxes_;
  std::vector<std::array<int, 2>> vt_pairs_, ee_pairs_;  // candidate pairs
  std::vector<PairCache> vt_cache_, ee_cache_;
  std::int64_t solves_ = 0;           // solve() calls so far
  std::vector<double> displacement_;  // |h u| of each surface vertex in this pass, m
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  bool candidates_valid_ = false;
  std::vector<Surface> surfaces_;   // pair surfaces, bodies × bodies
  std::vector<int> zone_;           // union-find parents over particles
  Eigen::Matrix3Xd zone_momentum_;  // per zone root: Σ m u, Σ m, a pinned member, members
  Eigen::Matrix3Xd zone_recovery_;  // per zone root: Σ m w
  Eigen::VectorXd zone_mass_;
  std::vector<int> zone_pin_, zone_count_;
  std::vector<Stencil> meeting_;   // pairs found meeting by the last detect pass
  std::vector<Contact> contacts_;  // this step's proximity contacts
  std::vector<Entry> entries_;     // their particles
  Eigen::Matrix3Xd velocity_;      // u_ − w_ during the contacts' solve
};

}  // namespace ressort::collide
