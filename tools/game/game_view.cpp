#include "game_view.hpp"

#include <array>
#include <cmath>
#include <utility>
#include <variant>
#include <vector>

namespace ressort::game {
namespace {

/// The course's extent: every collider's (planes aside: the course has none).
Eigen::AlignedBox3d course_bounds(const Game& game) {
  Eigen::AlignedBox3d box;
  for (const Collider& c : game.colliders()) {
    if (const auto* b = std::get_if<Box>(&c.shape)) {
      box.extend(b->center - b->half_extents);
      box.extend(b->center + b->half_extents);
    } else if (const auto* capsule = std::get_if<Capsule>(&c.shape)) {
      box.extend(capsule->a);
      box.extend(capsule->b);
    }
  }
  return box;
}

}  // namespace

GameView::GameView(const Game& game) {
  renderer_.set_colliders(game.colliders(), course_bounds(game));
  // Platforms grey, moving ones blue-grey, the target green, the rod and pole dark.
  std::vector<std::array<float, 3>> colours;
  for (const Platform& p : game.course().platforms) {
    colours.push_back(p.target    ? std::array<float, 3>{0.35f, 0.75f, 0.4f}
                      : p.moves() ? std::array<float, 3>{0.45f, 0.55f, 0.7f}
                                  : std::array<float, 3>{0.6f, 0.6f, 0.62f});
  }
  colours.resize(game.colliders().size(), {0.3f, 0.3f, 0.32f});
  renderer_.set_collider_colours(colours);
}

void GameView::frame(const Game& game, double aspect) {
  const Eigen::AlignedBox3d box = course_bounds(game);
  camera.target = box.center();
  // Three quarters from the start's side (eye towards −x), so the curtain, in a plane x = const,
  // shows its face.
  camera.yaw = -0.75;
  camera.pitch = 0.35;
  camera.fov_y = 0.5;  // a long lens: the near and far ends of the course look alike
  // Back off until the course's length, as seen at that angle, fits the width, with a margin.
  // The near end, 0.5 · length · sin(yaw) closer than the centre, looks the larger: add that.
  const double half_length = 0.5 * box.sizes().x();
  const double half_width = half_length * std::cos(camera.yaw) + 0.5;
  camera.distance = half_width / (std::tan(0.5 * camera.fov_y) * aspect) +
                    half_length * std::abs(std::sin(camera.yaw)) + 0.5 * box.sizes().z();
}

void GameView::draw(const Game& game, int width, int height) {
  renderer_.set_collider_offsets(game.collider_offsets());
  std::vector<playground::Renderer::Tint> tints;
  for (BodyId body : game.world().bodies()) {
    if (body == game.jelly()) {
      tints.push_back({{0.45f, 0.85f, 0.3f}, {0.3f, 0.6f, 0.2f}});
    } else if (body == game.curtain()) {
      tints.push_back({{0.8f, 0.25f, 0.3f}, {0.6f, 0.2f, 0.25f}});
    } else {
      tints.push_back({{0.95f, 0.8f, 0.2f}, {0.9f, 0.55f, 0.15f}});
    }
  }
  renderer_.set_body_tints(std::move(tints));
  std::vector<Eigen::Vector3d> lines;
  if (const std::optional<Game::Aim> aim = game.aim()) {
    // The band pulled back, and where the jelly will head (0.1 s of the launch velocity).
    lines = {aim->from, aim->to, aim->from, aim->from + 0.1 * game.launch_velocity()};
  }
  renderer_.set_overlay_lines(std::move(lines));
  const double aspect = static_cast<double>(width) / height;
  renderer_.draw(game.world(), camera.view_projection(aspect), camera.eye(), width, height,
                 std::nullopt);
}

}  // namespace ressort::game
