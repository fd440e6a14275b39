#include "contacts/contact_solver.hpp"

#include <array>

#include "contacts/proximity.hpp"

namespace ressort::contacts {

namespace {
// The colliders one particle touched in this step, and whether it pressed into each.
struct Touch {
  const PlacedCollider* collider;
  bool pressing;
};
constexpr std::size_t kMaxTouches = 8;
}  // namespace

int project_onto_supports(const Model& model, std::span<const PlacedCollider> colliders,
                          const State& in, Eigen::Matrix3Xd& x_out, Eigen::Matrix3Xd& v_out,
                          double t, double h, std::vector<char>* touched_particles,
                          std::vector<SupportContact>* records, bool resting_only) {
  int contacts = 0;
  for (int i = 0; i < model.size(); ++i) {
    if (model.is_pinned(i)) continue;
    std::array<Touch, kMaxTouches> touched{};
    std::size_t count = 0;
    // Velocities, one collider after the other (a corner sees the floor, then the wall).
    for (const PlacedCollider& c : colliders) {
      // In contact: the predicted position is on or inside the collider, or the particle rested
      // on it at the start of the step and the predicted velocity presses into it (an integrator
      // that moves positions with the old velocity, like explicit Euler, would otherwise see a
      // sliding particle leave the surface every other step).
      Proximity p = proximity(c, x_out.col(i), t);
      const Eigen::Vector3d v_pred = v_out.col(i) - c.velocity;  // ṽ, relative to the collider
      if (resting_only && proximity(c, in.x.col(i), in.t).distance > kTouching) continue;
      if (p.distance > 0.0) {
        const Proximity start = proximity(c, in.x.col(i), in.t);
        if (start.distance > kTouching || v_pred.dot(start.normal) >= 0.0) continue;
        p = start;
      }
      const Eigen::Vector3d& n = p.normal;
      const Surface& s = c.def.surface;
      const double vn_pred = v_pred.dot(n);
      const double vn_before = (in.v.col(i) - c.velocity).dot(n);
      // Normal: bounce from the approach speed before the step; never pull towards the surface.
      const double vn = std::max(s.restitution * std::max(0.0, -vn_before), vn_pred);
      const double impulse = vn - vn_pred;  // Δ_n ≥ 0, per unit mass
      // Friction: stick inside the static cone, otherwise lose μd Δ_n of tangential speed.
      Eigen::Vector3d vt = v_pred - vn_pred * n;
      const double speed_t = vt.norm();
      if (speed_t <= s.static_friction * impulse) {
        vt.setZero();
      } else {
        vt *= 1.0 - s.dynamic_friction * impulse / speed_t;
      }
      v_out.col(i) = c.velocity + vn * n + vt;
      if (count < kMaxTouches) touched[count++] = {&c, vn_pred < 0.0};
      if (records) records->push_back({i, &c, n, vn, impulse, vn_pred<0.0, count> 1});
      ++contacts;
    }
    if (touched_particles) (*touched_particles)[static_cast<std::size_t>(i)] = count > 0;
    if (count == 0) continue;
    if (records && count > 1) {
      for (auto r = records->rbegin(); r != records->rend() && r->particle == i; ++r)
        r->several = true;
    }
    // Position: semi-implicit Euler from the start of the step with the corrected velocity, so a
    // sticking particle does not move at all; then onto the surface of every collider it pressed
    // into (it reached it during the step) and out of any it is still inside.
    Eigen::Vector3d x = in.x.col(i) + h * v_out.col(i);
    for (std::size_t k = 0; k < count; ++k) {
      const Proximity q = proximity(*touched[k].collider, x, t);
      if (touched[k].pressing || q.distance < 0.0) x -= q.distance * q.normal;
    }
    x_out.col(i) = x;
  }
  return contacts;
}

}  // namespace ressort::contacts
