#pragma once
/// \file
/// Dear ImGui for a headless run: its OpenGL 3 renderer only, no platform backend; the display
/// size is set here and the frame time by the caller (io.DeltaTime). Needs a current context.

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace ressort::playground {

/// An ImGui context with its OpenGL 3 backend for the lifetime of the object.
struct HeadlessImGui {
  HeadlessImGui(int width, int height) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // a headless run leaves no imgui.ini behind
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    ImGui::StyleColorsDark();
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~HeadlessImGui() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
};

}  // namespace ressort::playground
