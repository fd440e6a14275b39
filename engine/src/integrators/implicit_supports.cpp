// Implicit Euler with the supports inside the step: a constrained solve whose stick or slip is
// decided on its own reactions (engine/README.md §8.3).
//
// The projection (contacts/contact_solver.hpp) decides stick or slip from the unconstrained
// solve's prediction ṽ. With implicit Euler that prediction is a whole body falling through its
// support, its springs spreading the load over the step: the ratio |ṽ_t| / Δ_n of a contact is
// not the ratio of its tangential to normal reaction, and a jelly slid 1° below arctan μs. Here
// the step is solved again with the contacts held — the normal velocity at its bounce value
// (zero at rest) and, for a sticking contact, the tangential velocity at zero — as Baraff &
// Witkin's constrained solve (1998, §5.3). The constraint impulses λ = A Δv − b of that solve are
// the supports' reactions over the step (λ = h R), and the course's Coulomb conditions are
// checked on them, as an active-set method does for the complementarity problem of contact
// (Baraff 1994, "Fast contact force computation for nonpenetrating rigid bodies"):
//   every contact starts the step stuck (v' = u + v_n' n);
//   λ_n < 0 (the support would pull)      → released, for the rest of the step;
//   stuck with |λ_t| > μs λ_n              → it slides for the rest of the step, against the
//                                            tangential impulse that would have stopped it,
//                                            ŝ = −λ_t / |λ_t|: only v_n is held and the friction
//                                            impulse −μd λ_n ŝ is applied (λ_n of the last solve);
// and the step is solved again while the set changes or a sliding contact's λ_n moves by more
// than kFrictionTolerance, at most kMaxSolves times. The stuck set only shrinks, so the loop
// cannot cycle; it is the projection's rule (stick iff the impulse that stops the particle is
// inside the cone μs Δ_n, else slide against it with μd) with the constrained solve's impulses
// in place of the unconstrained prediction's. At rest the constrained solve gives λ = −h F on
// the contacts exactly, so a jelly on an incline holds or slides at the single block's
// threshold arctan μs, as with the explicit schemes. A released contact is not taken back
// within the step: if the solve leaves it inside the collider, the next step's projection
// puts it back.
//
// A particle touching several colliders (a corner) or moved by a collision with a body is held
// at the velocity the projection gave it, as before.

#include <Eigen/Geometry>
#include <cmath>

#include "integrators/implicit_euler.hpp"

namespace ressort {

namespace {
enum Mode : int { kFree = 0, kStick = 1, kSlide = 2, kHeld = 3 };
// Solves per step at most (the unconstrained one not counted): each one is a full linear solve.
// At rest the first one holds (measured on cloth_on_floor.json: 1.24 per step on average).
constexpr int kMaxSolves = 10;
// A sliding contact's friction impulse μd λ_n ŝ is taken from the previous solve (it makes the
// system unsymmetric otherwise); solved again while λ_n moves by more than this fraction of it.
constexpr double kFrictionTolerance = 1e-3;

// An orthonormal frame whose first column is n.
Eigen::Matrix3d normal_frame(const Eigen::Vector3d& n) {
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  Eigen::Matrix3d f;
  f << n, t1, n.cross(t1);
  return f;
}
}  // namespace

int ImplicitEuler::solve_with_supports(const std::vector<char>* held, const State& in, State& out,
                                       double h, std::vector<char>& touched,
                                       const SolverSettings& settings, SolverStats& stats) {
  const Model& model = dyn_.model();
  holds_.resize(static_cast<std::size_t>(model.size()));
  for (Hold& hold : holds_) hold = Hold{};
  // Particles held as the projection or a collision left them: moved by a collision, or in
  // contact with several colliders.
  as_is_.assign(static_cast<std::size_t>(model.size()), 0);
  if (held != nullptr) as_is_ = *held;
  for (const contacts::SupportContact& c : contacts_)
    if (c.several) as_is_[static_cast<std::size_t>(c.particle)] = 1;
  auto is_held = [&](int p) { return as_is_[static_cast<std::size_t>(p)] != 0; };
  for (int p : free_) {
    if (!is_held(p)) continue;
    holds_[static_cast<std::size_t>(p)] =
        Hold{3, Eigen::Matrix3d::Identity(), out.v.col(p) - in.v.col(p), Eigen::Vector3d::Zero()};
  }
  // The starting set: every contact sticks.
  modes_.resize(contacts_.size());
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    ContactMode& m = modes_[k];
    m.mode = is_held(contacts_[k].particle) ? kHeld : kStick;
    m.slip.setZero();
    m.normal = 0.0;
  }

  for (int solve = 0; solve < kMaxSolves; ++solve) {
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const contacts::SupportContact& c = contacts_[k];
      const ContactMode& m = modes_[k];
      const Eigen::Vector3d& u = c.collider->velocity;
      Hold& hold = holds_[static_cast<std::size_t>(c.particle)];
      switch (m.mode) {
        case kFree:
          hold = Hold{};
          break;
        case kStick:  // v' = u + v_n' n
          hold =
              Hold{3, Eigen::Matrix3d::Identity(),
                   u + c.normal_speed * c.normal - in.v.col(c.particle), Eigen::Vector3d::Zero()};
          break;
        case kSlide:  // v'·n = u·n + v_n', friction −μd λ_n ŝ
          hold = Hold{
              1, normal_frame(c.normal),
              (u.dot(c.normal) + c.normal_speed - in.v.col(c.particle).dot(c.normal)) * c.normal,
              -c.collider->def.surface.dynamic_friction * m.normal * m.slip};
          break;
        default:
          break;
      }
    }
    solve_constrained(holds_, settings, stats);

    bool changed = false;
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const contacts::SupportContact& c = contacts_[k];
      ContactMode& m = modes_[k];
      if (m.mode == kHeld || m.mode == kFree) continue;
      const Eigen::Vector3d lambda = reaction(c.particle);
      const double lambda_n = lambda.dot(c.normal);
      if (lambda_n < 0.0) {  // the support would pull: released
        m.mode = kFree;
        changed = true;
        continue;
      }
      if (m.mode == kStick) {
        const Eigen::Vector3d lambda_t = lambda - lambda_n * c.normal;
        const double size = lambda_t.norm();
        if (size > c.collider->def.surface.static_friction * lambda_n) {
          m.mode = kSlide;
          m.slip = -lambda_t / size;
          m.normal = lambda_n;
          changed = true;
        }
        continue;
      }
      // Sliding: λ_n for the next solve's friction, averaged with the last one's (the fixed
      // point λ_n ↦ λ_n' alternates about its limit on a jelly).
      const double normal = 0.5 * (m.normal + lambda_n);
      if (std::abs(normal - m.normal) > kFrictionTolerance * normal) changed = true;
      m.normal = normal;
    }
    if (!changed) break;
  }

  // The solution: v' = v + Δv, x' = x + h v'; contacts kept are put back on their surface (as
  // the projection does), held particles keep what the projection or the collision gave them.
  for (int p : free_) {
    if (is_held(p)) continue;
    out.v.col(p) = in.v.col(p) + velocity_change(p);
    out.x.col(p) = in.x.col(p) + h * out.v.col(p);
  }
  int kept = 0;
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    touched[static_cast<std::size_t>(contacts_[k].particle)] = 0;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const contacts::SupportContact& c = contacts_[k];
    const int p = c.particle;
    const int mode = modes_[k].mode;
    if (mode == kFree) continue;
    ++kept;
    touched[static_cast<std::size_t>(p)] = 1;
    if (mode == kHeld) continue;
    Eigen::Vector3d x = out.x.col(p);
    const contacts::Proximity q = contacts::proximity(*c.collider, x, out.t);
    if (c.pressing || q.distance < 0.0) x -= q.distance * q.normal;
    out.x.col(p) = x;
  }
  return kept;
}

}  // namespace ressort
