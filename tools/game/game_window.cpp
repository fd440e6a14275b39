#include "game_window.hpp"

// GL comes from libepoxy: GLFW must not include the system's GL header, or epoxy's clashes.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "frame_stats.hpp"
#include "game_hud.hpp"
#include "game_log.hpp"
#include "game_view.hpp"
#include "imgui_window.hpp"

namespace ressort::game {
namespace {

// Dear ImGui 1.86 (Debian 12) indexes keys by the GLFW backend's key codes.
bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

/// The mouse: a left press on the jelly aims and its release flings (Game::press, drag,
/// release, so a recording has them); a right drag orbits the camera, the wheel zooms.
class Mouse {
 public:
  void update(GLFWwindow* window, Game& game, playground::OrbitCamera& camera) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    int width = 1, height = 1;
    glfwGetWindowSize(window, &width, &height);
    const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    const ImGuiIO& io = ImGui::GetIO();
    const Ray ray = camera.ray_through(x, y, width, height);
    if (left && !held_ && !io.WantCaptureMouse) {
      held_ = true;
      aiming_ = game.press(ray);
    } else if (left && held_ && aiming_ && (dx != 0.0 || dy != 0.0)) {
      game.drag(ray);
    } else if (!left && held_) {
      if (aiming_) game.release();
      held_ = aiming_ = false;
    }
    if (right) camera.orbit(dx, dy);
    if (!io.WantCaptureMouse && io.MouseWheel != 0.0f) camera.zoom(io.MouseWheel);
  }
  void drop() { held_ = aiming_ = false; }

 private:
  bool held_ = false, aiming_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace

int run_window(const GameOptions& options, Game& game) {
  using namespace playground;
  std::unique_ptr<ImGuiWindow> app;
  try {
    app = std::make_unique<ImGuiWindow>(options.width, options.height, "ressort jelly game");
  } catch (const NoContextError& e) {
    std::cerr << "ressort-jelly-game: " << e.what() << '\n';
    return exit_no_context;
  }
  GLFWwindow* window = app->get();
  std::unique_ptr<InputRecorder> recorder;
  if (!options.record.empty()) {
    recorder = std::make_unique<InputRecorder>(options.record, game_header);
    game.record_to(recorder.get());
  }
  {
    GameView view(game);
    auto aspect = [window] {
      int width = 1, height = 1;
      glfwGetFramebufferSize(window, &width, &height);
      return height > 0 ? static_cast<double>(width) / height : 1.0;
    };
    view.frame(game, aspect());
    Mouse mouse;
    FrameStats stats;
    bool help = true;
    double last = now_s();
    for (std::int64_t frame = 0; !glfwWindowShouldClose(window); ++frame) {
      if (options.frames && frame >= *options.frames) break;
      app->begin_frame();
      if (!ImGui::GetIO().WantCaptureKeyboard) {
        if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
        if (pressed(GLFW_KEY_R)) {
          game.reset();
          mouse.drop();
        }
        if (pressed(GLFW_KEY_F)) view.frame(game, aspect());
        if (pressed(GLFW_KEY_H)) help = !help;
      }
      mouse.update(window, game, view.camera);
      draw_hud(game, stats, help);

      // A frame advances the game by the wall-clock time since the last one (at most 0.1 s: a
      // stall, e.g. dragging the window, does not make the world jump); the world takes as many
      // steps of h as fit (World::step(frame_dt), engine/README.md §12).
      const double now = now_s();
      const double frame_dt = std::min(now - last, 0.1);
      last = now;
      const double t0 = now_s();
      game.frame(frame_dt);
      const double t1 = now_s();
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      if (width > 0 && height > 0) view.draw(game, width, height);
      app->render_imgui();
      stats.add(t1 - t0, now_s() - t1);  // drawing without the swap, which waits for the display
      app->swap();
    }
  }
  if (recorder) {
    game.record_to(nullptr);
    recorder->finish(game.played(), state_hash(game.world()));
  }
  return exit_ok;
}

}  // namespace ressort::game
