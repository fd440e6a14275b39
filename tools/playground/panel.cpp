#include "panel.hpp"

#include <imgui.h>

#include <cstdio>

#include "ressort/integrator.hpp"

namespace ressort::playground {
namespace {

const ImVec4 warning_colour(1.0f, 0.8f, 0.2f, 1.0f);
const ImVec4 error_colour(1.0f, 0.35f, 0.3f, 1.0f);

bool slider_double(const char* label, double& value, double min, double max, const char* format,
                   bool logarithmic) {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &min, &max, format,
                             logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
}

bool input_vector(const char* label, Eigen::Vector3d& v) {
  return ImGui::InputScalarN(label, ImGuiDataType_Double, v.data(), 3, nullptr, nullptr, "%.2f");
}

}  // namespace

PanelActions draw_panel(Simulation& sim, const FrameStats& stats, const std::string& renderer) {
  PanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("ressort playground");
  const World& world = sim.world();
  ImGui::Text("%s: %d particles, t = %.3f s", sim.scene().name.c_str(), sim.scene().model.size(),
              world.time());

  if (ImGui::Button(sim.paused ? "Run (Space)" : "Pause (Space)")) sim.paused = !sim.paused;
  ImGui::SameLine();
  if (ImGui::Button("Step (N)")) actions.step = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) actions.reset = true;

  Params p = sim.params();
  if (ImGui::BeginCombo("integrator", std::string(integrator_name(p.integrator)).c_str())) {
    for (Integrator integrator : all_integrators()) {
      const bool selected = integrator == p.integrator;
      if (ImGui::Selectable(std::string(integrator_name(integrator)).c_str(), selected)) {
        p.integrator = integrator;
      }
    }
    ImGui::EndCombo();
  }
  slider_double("h (s)", p.dt, 1e-5, 0.05, "%.6f", true);
  ImGui::SliderInt("max substeps", &p.max_substeps, 1, 64);
  slider_double("stiffness x", p.stiffness_scale, 0.01, 100.0, "%.3f", true);
  slider_double("damping x", p.damping_scale, 0.0, 100.0, "%.3f", true);
  slider_double("drag (N s/m)", p.drag, 0.0, 10.0, "%.3f", true);
  ImGui::Checkbox("gravity", &p.gravity_on);
  ImGui::SameLine();
  input_vector("m/s2", p.gravity);
  ImGui::Checkbox("wind", &p.wind_on);
  ImGui::SameLine();
  input_vector("m/s", p.wind);
  slider_double("air density (kg/m3)", p.wind_density, 0.0, 10.0, "%.2f", false);
  ImGui::Checkbox("reset a body that blows up (else freeze)", &p.reset_on_blow_up);
  if (p.dt <= 0.0) p.dt = sim.params().dt;  // the slider's bounds keep it > 0; typed text may not
  sim.set_params(p);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled(
      "Every change applies to the live world (no rebuild needed); Reset rebuilds "
      "it from the scene with these values.");
  ImGui::PopTextWrapPos();

  if (!sim.stability_warning().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(warning_colour, "warning: %s", sim.stability_warning().c_str());
    ImGui::PopTextWrapPos();
  }
  if (sim.dropped_fraction() > 0.01) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(warning_colour,
                       "slower than real time: %.0f%% of the frame time dropped (max substeps)",
                       100.0 * sim.dropped_fraction());
    ImGui::PopTextWrapPos();
  }
  if (const std::string refusal = sim.refusal(); !refusal.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(error_colour, "frozen: %s (press R)", refusal.c_str());
    ImGui::PopTextWrapPos();
  }

  const std::vector<float>& energy = sim.energy_history();
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "E = %.4g J", energy.empty() ? 0.0 : energy.back());
  ImGui::PlotLines("##energy", energy.data(), static_cast<int>(energy.size()), 0, overlay, FLT_MAX,
                   FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, 70.0f));

  const double physics_ms = 1e3 * stats.recent_physics();
  const double draw_ms = 1e3 * stats.recent_draw();
  const double period_ms = 1e3 * stats.recent_period();
  ImGui::Text("physics %.2f ms, drawing %.2f ms (%.0f fps)", physics_ms, draw_ms,
              period_ms > 0.0 ? 1e3 / period_ms : 0.0);
  ImGui::TextDisabled("%s", renderer.c_str());

  if (ImGui::CollapsingHeader("guard events", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (sim.events().empty()) ImGui::TextDisabled("none");
    ImGui::PushTextWrapPos(0.0f);
    for (const EventLine& line : sim.events()) {
      ImGui::TextColored(error_colour, "frame %lld: %s", static_cast<long long>(line.frame),
                         line.text.c_str());
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::TextDisabled("H: help");
  ImGui::End();
  return actions;
}

void draw_help(bool& open) {
  if (!open) return;
  ImGui::SetNextWindowPos(ImVec2(380, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("help", &open, ImGuiWindowFlags_AlwaysAutoResize);
  static constexpr const char* lines[][2] = {
      {"left drag on a body", "grab and drag it (the engine's grab spring)"},
      {"left drag elsewhere", "orbit"},
      {"right or middle drag", "pan"},
      {"wheel", "zoom"},
      {"Space", "pause / run"},
      {"N", "one step of h (paused)"},
      {"R", "reset: rebuild the world from the scene"},
      {"F", "frame the scene"},
      {"Tab", "hide / show the panel"},
      {"H", "this help"},
      {"Esc", "quit"},
  };
  for (const auto& line : lines) {
    ImGui::Text("%-22s %s", line[0], line[1]);
  }
  ImGui::End();
}

}  // namespace ressort::playground
