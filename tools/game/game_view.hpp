#pragma once
/// \file
/// The jelly game drawn with the playground's renderer (tools/playground/renderer.hpp): the
/// course's colliders where the game has moved them, each body in its colour, the pull being
/// aimed, and a camera that frames the course from the side. Needs a current GL context.

#include "camera.hpp"
#include "game.hpp"
#include "renderer.hpp"

namespace ressort::game {

class GameView {
 public:
  explicit GameView(const Game& game);

  /// The camera back on the whole course, seen from +z a little above and to the side, for a
  /// viewport of aspect w / h.
  void frame(const Game& game, double aspect);
  /// Draws the game into the current framebuffer's width × height viewport.
  void draw(const Game& game, int width, int height);

  playground::OrbitCamera camera;

 private:
  playground::Renderer renderer_;
};

}  // namespace ressort::game
