#include "window_app.hpp"

// GL comes from libepoxy: GLFW must not include the system's GL header, or epoxy's clashes.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>

#include "background_step.hpp"
#include "camera.hpp"
#include "frame_stats.hpp"
#include "imgui_window.hpp"
#include "input_log.hpp"
#include "panel.hpp"
#include "renderer.hpp"
#include "view.hpp"

namespace ressort::playground {
namespace {

/// The mouse: a left press on a body grabs it, elsewhere orbits; right or middle pans.
class Mouse {
 public:
  void update(GLFWwindow* window, Simulation& sim, OrbitCamera& camera) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    int width = 1, height = 1;
    glfwGetWindowSize(window, &width, &height);
    const ImGuiIO& io = ImGui::GetIO();
    const bool left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool pan = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                     glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    World& world = sim.world();

    if (left && mode_ == Mode::none && !io.WantCaptureMouse) {
      const Ray ray = camera.ray_through(x, y, width, height);
      if (const std::optional<SurfaceHit> hit = world.raycast(ray)) {
        // The grab spring pulls about the body's weight at 0.5 m: k = 20 N/m per kg of body,
        // soft enough for the explicit integrators at the scenes' steps (for a 1 kg cloth of
        // 1024 particles, ω = √(k / m_triangle) ≈ 80 rad/s, h ω ≈ 0.3 at h = 1/240 s), and
        // damped to about 0.3 of critical on the triangle's corners.
        const Model& model = world.model(hit->body);
        const double mass = model.mass.sum();
        const double k = 20.0 * mass;
        const double corner_mass = 3.0 * mass / std::max(model.size(), 1);
        sim.grab(ray, k, 0.6 * std::sqrt(k * corner_mass));
        grab_normal_ = (camera.target - camera.eye()).normalized();
        grab_target_ = hit->point;
        mode_ = Mode::grab;
      } else {
        mode_ = Mode::orbit;
      }
    } else if (!left && mode_ != Mode::none) {
      if (mode_ == Mode::grab) sim.release();
      mode_ = Mode::none;
      grab_target_.reset();
    }

    if (mode_ == Mode::grab && world.grabbed()) {
      // The target follows the cursor on the plane through the grab point facing the camera.
      const Ray ray = camera.ray_through(x, y, width, height);
      const double denominator = grab_normal_.dot(ray.direction);
      if (std::abs(denominator) > 1e-9) {
        const double s = grab_normal_.dot(*grab_target_ - ray.origin) / denominator;
        if (s > 0.0) grab_target_ = ray.origin + s * ray.direction;
      }
      sim.move_grab(*grab_target_);
    } else if (mode_ == Mode::orbit) {
      camera.orbit(dx, dy);
    }
    if (pan && !io.WantCaptureMouse) camera.pan(dx, dy, height);
    if (!io.WantCaptureMouse && io.MouseWheel != 0.0f) camera.zoom(io.MouseWheel);
  }

  const std::optional<Eigen::Vector3d>& grab_target() const { return grab_target_; }
  void drop() {
    mode_ = Mode::none;
    grab_target_.reset();
  }

 private:
  enum class Mode { none, orbit, grab };
  Mode mode_ = Mode::none;
  double last_x_ = 0.0, last_y_ = 0.0;
  Eigen::Vector3d grab_normal_ = Eigen::Vector3d::UnitZ();
  std::optional<Eigen::Vector3d> grab_target_;
};

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

}  // namespace

int run_window(const Options& options, Simulation& sim) {
  std::unique_ptr<ImGuiWindow> app;
  try {
    app = std::make_unique<ImGuiWindow>(options.width, options.height,
                                        "ressort playground: " + sim.scene().name);
  } catch (const NoContextError& e) {
    std::cerr << "ressort-playground: " << e.what() << '\n';
    return exit_no_context;
  }
  GLFWwindow* window = app->get();
  int exit_code = exit_ok;
  std::unique_ptr<InputRecorder> recorder;
  if (!options.record.empty()) {
    recorder = std::make_unique<InputRecorder>(options.record, playground_header);
    sim.record_to(recorder.get());
  }
  {
    Renderer renderer;
    const std::string renderer_name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const Eigen::AlignedBox3d bounds = view_bounds(sim);
    renderer.set_colliders(sim.scene(), bounds);
    OrbitCamera camera;
    camera.frame(bounds);
    Mouse mouse;
    FrameStats stats;
    bool show_panel = true, show_help = false;
    double last = now_s();
    for (std::int64_t frame = 0; !glfwWindowShouldClose(window); ++frame) {
      if (options.frames && frame >= *options.frames) break;
      app->begin_frame();

      bool reset = false, step = false;
      if (!ImGui::GetIO().WantCaptureKeyboard) {
        if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
        if (pressed(GLFW_KEY_SPACE)) sim.paused = !sim.paused;
        if (pressed(GLFW_KEY_N)) step = true;
        if (pressed(GLFW_KEY_R)) reset = true;
        if (pressed(GLFW_KEY_F)) camera.frame(view_bounds(sim));
        if (pressed(GLFW_KEY_TAB)) show_panel = !show_panel;
        if (pressed(GLFW_KEY_H)) show_help = !show_help;
      }
      if (show_panel) {
        const PanelActions actions = draw_panel(sim, stats, renderer_name);
        reset = reset || actions.reset;
        step = step || actions.step;
      }
      draw_help(show_help);
      if (reset) {
        sim.reset();
        mouse.drop();
      }
      mouse.update(window, sim, camera);

      // A frame advances the world by the wall-clock time since the last one (at most 0.1 s: a
      // stall, e.g. dragging the window, does not make the world jump). Its physics runs on a
      // second thread while the state before it is drawn (BackgroundStep): a frame of display
      // latency, as in a game's loop, for max(physics, drawing) per frame instead of the sum.
      const double now = now_s();
      const double period = now - last;  // since the last frame started
      const double frame_dt = std::min(period, 0.1);
      last = now;
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      const bool visible = width > 0 && height > 0;
      if (visible) renderer.capture(sim.world(), mouse.grab_target());
      BackgroundStep physics([&] {
        if (step) {
          sim.single_step();
        } else {
          sim.frame(frame_dt);
        }
      });
      const double t1 = now_s();
      if (visible) {
        renderer.render(camera.view_projection(static_cast<double>(width) / height), camera.eye(),
                        width, height);
      }
      app->render_imgui();
      // Drawing time without the swap: the swap waits for the display's refresh.
      const double drawing = now_s() - t1;
      stats.add(physics.join(), drawing);
      stats.add_period(period);
      app->swap();
    }
  }
  if (recorder) {
    sim.record_to(nullptr);
    recorder->finish(sim.played(), state_hash(sim.world()));
  }
  return exit_code;
}

}  // namespace ressort::playground
