#pragma once
// Small networks built in code for the engine tests, with their exact solutions
// (engine/README.md §4, §5, §7).

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "ressort/ressort.hpp"

namespace ressort::test {

/// A world on `model` from positions x0 (velocities v0) with integrator and step h.
inline World make_world(Model model, Eigen::Matrix3Xd x0, Eigen::Matrix3Xd v0,
                        Integrator integrator, double h, bool guard = true) {
  State s;
  s.x = std::move(x0);
  s.v = std::move(v0);
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = h;
  settings.guard.enabled = guard;
  return World(std::move(model), std::move(s), settings);
}

/// The oscillator of compare/scenes/oscillator.json: particle 0 pinned at the origin, particle 1
/// of mass m on a spring (k, rest length L0, damping c) starting at (L0 + x0, 0, 0) with velocity
/// v0 along x. ω = √(k/m). The motion stays on the x axis, where the force is linear as long as
/// the particle does not reach the origin; L0 = 0 makes it linear at every amplitude (F = −k d),
/// which tests that let the amplitude grow need.
struct Oscillator {
  double k = 100.0, m = 1.0, c = 0.0, x0 = 0.1, v0 = 0.0, L0 = 1.0;
  double omega() const { return std::sqrt(k / m); }
  double zeta() const { return c / (2.0 * std::sqrt(k * m)); }

  World world(Integrator integrator, double h, bool guard = true) const {
    Model model;
    model.mass = Eigen::Vector2d(1.0, m);
    model.pinned = {true, false};
    model.springs.push_back({0, 1, L0, k, c});
    Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2), v = Eigen::Matrix3Xd::Zero(3, 2);
    x(0, 1) = L0 + x0;
    v(0, 1) = v0;
    return make_world(model, x, v, integrator, h, guard);
  }
  /// Exact displacement from rest and velocity at time t (engine/README.md §5; ζ = 0 gives §4).
  std::pair<double, double> exact(double t) const {
    const double w = omega(), z = zeta(), wd = w * std::sqrt(1.0 - z * z);
    const double A = x0, B = (v0 + z * w * x0) / wd, e = std::exp(-z * w * t);
    const double x = e * (A * std::cos(wd * t) + B * std::sin(wd * t));
    const double v = -z * w * x + e * (-A * wd * std::sin(wd * t) + B * wd * std::cos(wd * t));
    return {x, v};
  }
};

/// First step of an h-halving study on the oscillator (ω = 10 rad/s over T = 2 s), chosen so
/// the error is in its asymptotic regime: first-order methods need ω² h T ≪ 1 (their error grows
/// like e^{±ω²hT/2}), hence h0 = 1e-3 s (ω²hT = 0.2); second-order ones h0 = 1e-2 s (hω = 0.1);
/// rk4 h0 = 0.04 s so that its smallest error (~1e-9) stays far above round-off.
inline double first_step(Integrator i) {
  if (i == Integrator::rk4) return 0.04;
  return integrator_order(i) == 1 ? 1e-3 : 1e-2;
}

/// Displacement from rest and velocity of the oscillator's moving particle.
inline std::pair<double, double> displacement(const World& w) {
  return {w.state().x(0, 1) - w.model().springs[0].rest_length, w.state().v(0, 1)};
}

/// Steps `world` n times; returns false if the guard refused a step.
inline bool run(World& world, std::int64_t n) {
  for (std::int64_t i = 0; i < n; ++i)
    if (!world.step().ok()) return false;
  return true;
}

/// The error ‖(x − x_exact, (v − v_exact)/ω)‖ of `osc` at time T stepped by `integrator` at h
/// (guard off: the study wants the error, not a refusal).
inline double error_at(const Oscillator& osc, Integrator integrator, double h, double T) {
  World w = osc.world(integrator, h, /*guard=*/false);
  run(w, std::llround(T / h));
  const auto [x, v] = displacement(w);
  const auto [xe, ve] = osc.exact(w.state().t);
  return std::hypot(x - xe, (v - ve) / osc.omega());
}

/// The two-body Kepler problem of compare/scenes/kepler.json: G = 1, masses 1 and 1e-6 kg,
/// semi-major axis a = 1 m, eccentricity e = 0.5, started at periapsis along x with the centre of
/// mass at rest at the origin. Period T = 2π √(a³ / (G M)).
struct Kepler {
  double m1 = 1.0, m2 = 1e-6, a = 1.0, e = 0.5;
  double M() const { return m1 + m2; }
  double period() const { return 2.0 * std::numbers::pi * std::sqrt(a * a * a / M()); }
  World world(Integrator integrator, double h) const {
    Model model;
    model.mass = Eigen::Vector2d(m1, m2);
    model.gravitation = Gravitation{1.0, 0.0};
    const double rp = a * (1.0 - e), vp = std::sqrt(M() * (1.0 + e) / (a * (1.0 - e)));
    Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2), v = Eigen::Matrix3Xd::Zero(3, 2);
    x(0, 0) = -m2 / M() * rp;
    x(0, 1) = m1 / M() * rp;
    v(1, 0) = -m2 / M() * vp;
    v(1, 1) = m1 / M() * vp;
    return make_world(model, x, v, integrator, h);
  }
};

/// Total angular momentum Σ m x × v, kg·m²/s.
inline Eigen::Vector3d angular_momentum(const World& w) {
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  for (int i = 0; i < w.model().size(); ++i) {
    L += w.model().mass[i] * w.state().x.col(i).cross(w.state().v.col(i));
  }
  return L;
}

/// A vertical chain of n particles of mass m spaced L0 apart below the pinned particle 0, joined
/// by springs (k, L0, c), under gravity (0, −g, 0), starting at rest at rest length.
inline World hanging_chain(int n, double m, double k, double c, Integrator integrator, double h,
                           double L0 = 0.05, double g = 9.81) {
  Model model;
  model.mass = Eigen::VectorXd::Constant(n, m);
  model.pinned.assign(static_cast<std::size_t>(n), false);
  model.pinned[0] = true;
  model.gravity = Eigen::Vector3d(0.0, -g, 0.0);
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, n);
  for (int i = 0; i < n; ++i) x(1, i) = -L0 * i;
  for (int i = 0; i + 1 < n; ++i) model.springs.push_back({i, i + 1, L0, k, c});
  return make_world(model, x, Eigen::Matrix3Xd::Zero(3, n), integrator, h);
}

/// An n×n cloth grid in the xz plane at height y, centred on the origin, `side` m wide, of total
/// mass `mass` kg: structural springs to the right and below, shear springs on both diagonals of
/// each cell and, if `bending`, springs two apart along rows and columns; every spring k N/m,
/// c N·s/m, at rest in the flat grid. Appends the springs to `model`, sets its masses, returns
/// the positions (3×n², particle r·n + c at row r, column c).
inline Eigen::Matrix3Xd add_cloth_grid(Model& model, int n, double side, double y, double mass,
                                       double k, double c, bool bending) {
  const double spacing = side / (n - 1);
  model.mass = Eigen::VectorXd::Constant(n * n, mass / (n * n));
  Eigen::Matrix3Xd x(3, n * n);
  auto id = [n](int r, int col) { return r * n + col; };
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col)
      x.col(id(r, col)) = Eigen::Vector3d(col * spacing - side / 2, y, r * spacing - side / 2);
  auto link = [&](int a, int b) {
    model.springs.push_back({a, b, (x.col(b) - x.col(a)).norm(), k, c});
  };
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) {
      if (col + 1 < n) link(id(r, col), id(r, col + 1));
      if (r + 1 < n) link(id(r, col), id(r + 1, col));
      if (r + 1 < n && col + 1 < n) {
        link(id(r, col), id(r + 1, col + 1));
        link(id(r, col + 1), id(r + 1, col));
      }
      if (bending && col + 2 < n) link(id(r, col), id(r, col + 2));
      if (bending && r + 2 < n) link(id(r, col), id(r + 2, col));
    }
  }
  return x;
}

/// The triangles of a grid of `cols` × `rows` particles numbered r·cols + c (row r, column c):
/// two per cell, (r,c)–(r,c+1)–(r+1,c+1) then (r,c)–(r+1,c+1)–(r+1,c), so triangle 2(r(cols−1)+c)
/// and the next one split cell (r, c). Both wind counter-clockwise seen from du × dv when
/// particle (r, c) is at origin + c du + r dv.
inline std::vector<std::array<int, 3>> grid_triangles(int cols, int rows) {
  std::vector<std::array<int, 3>> t;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      const int a = r * cols + c, b = a + 1, d = a + cols, e = d + 1;
      t.push_back({a, b, e});
      t.push_back({a, e, d});
    }
  return t;
}

/// A rectangular cloth body of `cols` × `rows` particles, particle r·cols + c at
/// origin + c du + r dv, of total mass `mass` kg split equally: structural springs along rows and
/// columns, shear springs on both diagonals of each cell and, if `bending`, springs two apart
/// along rows and columns; every spring k N/m, c N·s/m, at rest. Surface: grid_triangles.
inline BodyDef cloth_body(int cols, int rows, const Eigen::Vector3d& origin,
                          const Eigen::Vector3d& du, const Eigen::Vector3d& dv, double mass,
                          double k, double c, bool bending) {
  BodyDef def;
  def.positions.resize(3, cols * rows);
  auto id = [cols](int r, int col) { return r * cols + col; };
  for (int r = 0; r < rows; ++r)
    for (int col = 0; col < cols; ++col) def.positions.col(id(r, col)) = origin + col * du + r * dv;
  def.masses = Eigen::VectorXd::Constant(cols * rows, mass / (cols * rows));
  auto link = [&](int a, int b) {
    def.springs.push_back({a, b, (def.positions.col(b) - def.positions.col(a)).norm(), k, c});
  };
  for (int r = 0; r < rows; ++r)
    for (int col = 0; col < cols; ++col) {
      if (col + 1 < cols) link(id(r, col), id(r, col + 1));
      if (r + 1 < rows) link(id(r, col), id(r + 1, col));
      if (r + 1 < rows && col + 1 < cols) {
        link(id(r, col), id(r + 1, col + 1));
        link(id(r, col + 1), id(r + 1, col));
      }
      if (bending && col + 2 < cols) link(id(r, col), id(r, col + 2));
      if (bending && r + 2 < rows) link(id(r, col), id(r + 2, col));
    }
  def.triangles = grid_triangles(cols, rows);
  return def;
}

}  // namespace ressort::test
