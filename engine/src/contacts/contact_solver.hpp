#pragma once
// Contact with static colliders as a velocity-level projection after each integration step
// (Bridson, Fedkiw & Anderson 2002, "Robust treatment of collisions, contact and friction for
// cloth animation", §7.2 friction; Moreau's sweeping process). Why after the step: the reaction
// of a support is whatever keeps the particle out of it (course: P + R = 0 at rest), so it is
// computed from what the integrator predicted, which works the same with every integrator,
// explicit, multistage or implicit.
//
// For a particle whose predicted position x̃ is on or inside a collider (normal n, collider
// velocity u, relative velocities taken against u):
//   normal:   v_n' = e · max(0, −v_n(t))   (bounce from the approach speed before the step; a
//             resting particle has none, so it does not jitter), impulse per mass
//             Δ_n = v_n' − ṽ_n ≥ 0 — the normal reaction is R = m Δ_n / h;
//   friction: stick, v_t' = 0, while |ṽ_t| ≤ μs Δ_n (the tangential reaction cancels the applied
//             tangential force up to μs |N|: zero creep); otherwise slide, the tangential speed
//             loses μd Δ_n (dynamic friction μd |N| against the motion);
//   position: x' = x(t) + h v_t', put back on the surface — the contact particle advances by
//             semi-implicit Euler, so a sticking particle does not move at all.
//
// The same projection, over the fraction of the step a stage covers, is what the stages of the
// multistage and multistep schemes see (StageSupports, engine/README.md §8.3).

#include <Eigen/Core>
#include <span>
#include <vector>

#include "contacts/proximity.hpp"
#include "ressort/model.hpp"
#include "ressort/state.hpp"

namespace ressort::contacts {

/// A particle this close to a surface (m) counts as resting on it: contact resolution leaves
/// particles on the surface up to round-off (~1e-16 of the coordinates).
inline constexpr double kTouching = 1e-9;

/// A particle's contact with one collider as the projection found it; implicit Euler's
/// constrained solve (integrators/implicit_supports.hpp) starts from these.
struct SupportContact {
  int particle = 0;
  const PlacedCollider* collider = nullptr;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward unit normal
  double normal_speed = 0.0;  // v_n' relative to the collider, m/s (the bounce; 0 at rest)
  double impulse = 0.0;       // Δ_n, per unit mass, m/s
  bool pressing = false;      // the predicted velocity pressed into the collider
  bool several = false;       // the particle touched more than one collider in this step
};

/// Projects the state (x, v) at time t, reached from `in` over dt, onto every collider: the
/// velocity, then the position of every particle in contact (the rules above); with
/// `resting_only`, only onto the colliders a particle rested on at the start (within 1e-9 m).
/// Sets touched[i] for the particles that had a contact and appends each contact to `records`
/// (both optional); returns the number of particle–collider contacts.
int project_onto_supports(const Model& model, std::span<const PlacedCollider> colliders,
                          const State& in, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v, double t,
                          double dt, std::vector<char>* touched,
                          std::vector<SupportContact>* records, bool resting_only = false);

/// Resolves contacts of every free particle of `out` (the unconstrained step from `in`) against
/// every collider; sets touched[i] for the particles that had a contact and returns the number of
/// particle–collider contacts.
inline int resolve_contacts(const Model& model, std::span<const PlacedCollider> colliders,
                            const State& in, State& out, double h, std::vector<char>& touched,
                            std::vector<SupportContact>* records = nullptr) {
  return project_onto_supports(model, colliders, in, out.x, out.v, out.t, h, &touched, records);
}

/// The supports as the stages of rk4, midpoint, Heun, Störmer–Verlet and leapfrog see them: a
/// stage state reached from the step's start over a fraction c of the step is projected like
/// the step itself over c·h, onto the supports the particle rests on at the start of the step
/// (engine/README.md §8.3). Only those: a stage that stopped a particle arriving within the step
/// would leave the step's position short of the support while its velocity, made of the
/// stages' unconstrained accelerations, kept the whole fall (the energy would rise); the
/// arrival is the step's own projection's. Without colliders it does nothing. Fast mass-spring
/// reads the same supports in its iterations (integrators/fast_mass_spring.hpp).
struct StageSupports {
  const Model* model = nullptr;
  std::span<const PlacedCollider> colliders;
  /// Returns the number of contacts (0 without colliders).
  int project(const State& in, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v, double dt) const {
    if (model == nullptr || colliders.empty()) return 0;
    return project_onto_supports(*model, colliders, in, x, v, in.t + dt, dt, nullptr, nullptr,
                                 /*resting_only=*/true);
  }
};

}  // namespace ressort::contacts
