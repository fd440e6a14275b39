#pragma once
/// \file
/// A GLFW window with an OpenGL 3.3 core context and Dear ImGui on it (its GLFW and OpenGL 3
/// backends), opened and closed in one place for the playground and the jelly game.

#include <string>

#include "headless_context.hpp"

struct GLFWwindow;

namespace ressort::playground {

class ImGuiWindow {
 public:
  /// Opens a width × height window titled `title`, makes its context current with vsync, and
  /// sets ImGui up on it (no imgui.ini). Throws NoContextError (the caller exits 77) when no
  /// window or no GL 3.3 core context can be made.
  ImGuiWindow(int width, int height, const std::string& title);
  ~ImGuiWindow();
  ImGuiWindow(const ImGuiWindow&) = delete;
  ImGuiWindow& operator=(const ImGuiWindow&) = delete;

  GLFWwindow* get() const { return window_; }
  /// Polls events and starts ImGui's frame.
  void begin_frame();
  /// Draws ImGui's frame over what was drawn (not yet shown).
  void render_imgui();
  /// Shows the frame (waits for the display's refresh).
  void swap();

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace ressort::playground
