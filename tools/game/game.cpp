#include "game.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "bodies.hpp"
#include "recording.hpp"

namespace ressort::game {
namespace {

constexpr std::size_t kept_messages = 4;

/// Air between the curtain's pins and the rod drawn above them, m.
constexpr double rod_gap = 0.03;

std::string ray_line(const char* kind, const Ray& ray) {
  using playground::hex;
  std::string line = kind;
  for (int k = 0; k < 3; ++k) line += ' ' + hex(ray.origin[k]);
  for (int k = 0; k < 3; ++k) line += ' ' + hex(ray.direction[k]);
  return line;
}

BodyDef jelly_def(const Jelly& j) {
  const Eigen::Vector3d corner = j.start - Eigen::Vector3d::Constant(0.5 * j.side);
  BodyDef def = jelly_cube_def(j.lattice, j.side, corner, j.mass, j.stiffness, j.damping);
  // The wind does not push the jelly: a fling goes where it was aimed (engine/README.md §13).
  def.aerodynamics = Aerodynamics{0.0, 0.0};
  def.collision.with_bodies = true;  // it meets the curtain (engine/README.md §15)
  def.collision.thickness = 0.01;
  def.collision.surface = Surface{0.4, 0.3, 0.0};
  return def;
}

BodyDef curtain_def(const Curtain& c) {
  BodyDef def = cloth_def(c.columns, c.rows, c.top_left, Eigen::Vector3d(0.0, 0.0, c.width),
                          Eigen::Vector3d(0.0, -c.height, 0.0), c.mass, c.stiffness, c.damping);
  for (int col = 0; col < c.columns; ++col) def.pins.push_back(col);  // the top row
  // A heavy fabric indoors: the gusts sway it a little, they do not lift it (C_d, C_l ≪ 1).
  def.aerodynamics = Aerodynamics{0.04, 0.02};
  def.collision.with_bodies = true;
  def.collision.thickness = 0.01;
  def.collision.surface = Surface{0.4, 0.3, 0.0};
  return def;
}

BodyDef flag_def(const Flag& f) {
  const Eigen::Vector3d top =
      f.pole_foot + Eigen::Vector3d(f.pole_radius + 0.01, f.pole_height - 0.05, 0.0);
  BodyDef def = cloth_def(f.columns, f.rows, top, Eigen::Vector3d(f.width, 0.0, 0.0),
                          Eigen::Vector3d(0.0, -f.height, 0.0), f.mass, f.stiffness, f.damping);
  for (int row = 0; row < f.rows; ++row) def.pins.push_back(row * f.columns);  // at the pole
  return def;
}

Collider rod(const Curtain& c) {
  const Eigen::Vector3d lift(0.0, rod_gap, 0.0);
  return Collider{Capsule{c.top_left + lift - Eigen::Vector3d(0.0, 0.0, 0.05),
                          c.top_left + lift + Eigen::Vector3d(0.0, 0.0, c.width + 0.05), 0.02},
                  Surface{}, Eigen::Vector3d::Zero()};
}

Collider pole(const Flag& f, const Surface& surface) {
  return Collider{
      Capsule{f.pole_foot, f.pole_foot + Eigen::Vector3d(0.0, f.pole_height, 0.0), f.pole_radius},
      surface, Eigen::Vector3d::Zero()};
}

}  // namespace

int Score::points() const {
  const int seconds = static_cast<int>(std::floor(time));
  return std::max(0, 1000 - 100 * std::max(flings - 1, 0) - 200 * falls - 10 * seconds);
}

WorldSettings game_settings() {
  WorldSettings settings;
  settings.integrator = Integrator::implicit_euler;
  settings.dt = 1.0 / 240.0;
  settings.max_substeps = 8;  // a frame slower than 1/30 s drops time rather than spiralling
  // CG to a relative residual of 1e-4, not the studies' 1e-10 (engine/README.md §3.9): the
  // velocity change is off by about 1e-4 of itself, which nobody sees, and the guard still
  // watches. On tests/game/through_curtain.rec: 25 iterations per solve instead of 57 (37 at
  // 1e-6), the same landings; the CG is most of a frame's physics.
  settings.solver.tolerance = 1e-4;
  settings.policy = BlowUpPolicy::reset_body;
  return settings;
}

Game::Game(Course course) : course_(std::move(course)), world_(game_settings()) { build(); }

void Game::build() {
  world_ = World(game_settings());
  collider_defs_.clear();
  collider_ids_.clear();
  for (std::size_t k = 0; k < course_.platforms.size(); ++k) {
    const Platform& p = course_.platforms[k];
    collider_defs_.push_back(Collider{p.box, course_.platform_surface, Eigen::Vector3d::Zero()});
    if (p.target) target_index_ = static_cast<int>(k);
  }
  collider_defs_.push_back(rod(course_.curtain));
  collider_defs_.push_back(pole(course_.flag, course_.platform_surface));
  for (const Collider& c : collider_defs_) collider_ids_.push_back(world_.add_collider(c));
  place_colliders();
  curtain_ = world_.add_body(curtain_def(course_.curtain));
  flag_ = world_.add_body(flag_def(course_.flag));
  jelly_ = world_.add_body(jelly_def(course_.jelly));
  aim_.reset();
  score_ = Score{};
  rest_on_target_ = 0.0;
  messages_.clear();
}

void Game::respawn_jelly() {
  // A body leaves and a new one comes, by handle (README.md, "Using the engine from C++"): the
  // curtain and the flag step on untouched.
  world_.remove_body(jelly_);
  jelly_ = world_.add_body(jelly_def(course_.jelly));
  aim_.reset();
}

Eigen::Vector3d Game::platform_offset(const Platform& p, double t) const {
  return p.amplitude * std::sin(2.0 * std::numbers::pi * t / p.period + p.phase);
}

void Game::place_colliders() {
  const double t = world_.time();
  for (std::size_t k = 0; k < course_.platforms.size(); ++k) {
    const Platform& p = course_.platforms[k];
    if (!p.moves()) continue;
    // The pose of this instant and its velocity: the engine moves the box linearly over the
    // frame's steps, and friction carries a resting jelly along (engine/README.md §14).
    const double w = 2.0 * std::numbers::pi / p.period;
    const Eigen::Vector3d velocity = p.amplitude * w * std::cos(w * t + p.phase);
    world_.set_collider_pose(collider_ids_[k], platform_offset(p, t), Eigen::Matrix3d::Identity(),
                             velocity);
  }
}

std::vector<Eigen::Vector3d> Game::collider_offsets() const {
  std::vector<Eigen::Vector3d> offsets(collider_defs_.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < course_.platforms.size(); ++k) {
    offsets[k] = platform_offset(course_.platforms[k], world_.time());
  }
  return offsets;
}

void Game::record(const std::string& line) {
  if (recorder_ != nullptr) recorder_->line(line);
}

bool Game::press(const Ray& ray) {
  record(ray_line("press", ray));
  const std::optional<SurfaceHit> hit = world_.raycast(ray);
  if (!hit || hit->body != jelly_) return false;
  aim_ = Aim{hit->point, hit->point};
  return true;
}

void Game::drag(const Ray& ray) {
  record(ray_line("drag", ray));
  if (!aim_) return;
  // The mouse's point on the plane z = z_press, facing the camera that looks along −z.
  if (std::abs(ray.direction.z()) < 1e-12) return;
  const double s = (aim_->from.z() - ray.origin.z()) / ray.direction.z();
  if (s > 0.0) aim_->to = ray.origin + s * ray.direction;
}

Eigen::Vector3d Game::launch_velocity() const {
  if (!aim_) return Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = -course_.sling.gain * (aim_->to - aim_->from);
  const double speed = dv.norm();
  if (speed > course_.sling.max_speed) dv *= course_.sling.max_speed / speed;
  return dv;
}

void Game::release() {
  record("release");
  if (!aim_) return;
  const Eigen::Vector3d dv = launch_velocity();
  aim_.reset();
  if (!grounded() || dv.isZero()) return;
  // The same Δv for the whole jelly: an impulse m_i Δv M / M_surface on each surface particle,
  // at its corner of one of its triangles (barycentric weight 1 there), so the body's momentum
  // changes by exactly M Δv (World::apply_impulse, engine/README.md §14) and the interior
  // particles, which belong to no triangle, are pulled along by the springs: a wobble.
  const Model& model = world_.model(jelly_);
  const auto& triangles = world_.triangles(jelly_);
  std::vector<std::pair<int, int>> corner_of(static_cast<std::size_t>(model.size()), {-1, -1});
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      auto& slot = corner_of[static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(c)])];
      if (slot.first < 0) slot = {static_cast<int>(t), c};
    }
  }
  double surface_mass = 0.0;
  for (int i = 0; i < model.size(); ++i) {
    if (corner_of[static_cast<std::size_t>(i)].first >= 0) surface_mass += model.mass[i];
  }
  const double share = model.mass.sum() / surface_mass;
  for (int i = 0; i < model.size(); ++i) {
    const auto [triangle, corner] = corner_of[static_cast<std::size_t>(i)];
    if (triangle < 0) continue;
    world_.apply_impulse(jelly_, triangle, Eigen::Vector3d::Unit(corner),
                         model.mass[i] * share * dv);
  }
  ++score_.flings;
}

void Game::reset() {
  record("reset");
  build();
}

bool Game::grounded() const { return world_.contact_count(jelly_) > 0; }

Eigen::Vector3d Game::jelly_centre() const {
  const Model& model = world_.model(jelly_);
  return world_.state(jelly_).x * model.mass / model.mass.sum();
}

Eigen::Vector3d Game::jelly_velocity() const {
  const Model& model = world_.model(jelly_);
  return world_.state(jelly_).v * model.mass / model.mass.sum();
}

void Game::frame(double frame_dt) {
  record("frame " + playground::hex(frame_dt));
  ++played_;
  // Inputs of this instant: the moving platforms' poses and the gust (engine/README.md §13, §14).
  place_colliders();
  const Gusts& g = course_.gusts;
  const double phase = 2.0 * std::numbers::pi * world_.time() / g.gust_period;
  const Eigen::Vector3d wave(std::sin(phase), std::sin(0.7 * phase), std::sin(1.3 * phase));
  world_.set_wind(Wind{g.mean + g.gust.cwiseProduct(wave), g.density});

  world_.step(frame_dt);
  for (const BodyEvent& e : world_.events()) {
    ++score_.blow_ups;
    messages_.push_back(e.status.message());
    if (messages_.size() > kept_messages) messages_.erase(messages_.begin());
  }

  const Eigen::Vector3d centre = jelly_centre();
  if (centre.y() < course_.fall_height) {
    ++score_.falls;
    respawn_jelly();
    return;
  }
  if (score_.reached || target_index_ < 0) return;
  score_.time = world_.time();
  // On the target: above its top face (where it is now), slow, touching it.
  const Platform& target = course_.platforms[static_cast<std::size_t>(target_index_)];
  const Eigen::Vector3d c = target.box.center + platform_offset(target, world_.time());
  const Eigen::Vector3d& half = target.box.half_extents;
  const bool over = std::abs(centre.x() - c.x()) <= half.x() &&
                    std::abs(centre.z() - c.z()) <= half.z() && centre.y() > c.y() + half.y();
  if (over && grounded() && jelly_velocity().norm() < 0.3) {
    rest_on_target_ += frame_dt;
    if (rest_on_target_ >= course_.rest_time) score_.reached = true;
  } else {
    rest_on_target_ = 0.0;
  }
}

std::optional<Game::Aim> Game::aim() const { return aim_; }

}  // namespace ressort::game
