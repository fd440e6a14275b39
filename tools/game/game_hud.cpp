#include "game_hud.hpp"

#include <imgui.h>

namespace ressort::game {

void draw_hud(const Game& game, const playground::FrameStats& stats, bool help) {
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  ImGui::Begin("jelly", nullptr, flags);
  const Score& s = game.score();
  ImGui::Text("flings %d   falls %d   time %.1f s", s.flings, s.falls, s.time);
  if (s.reached) {
    ImGui::TextColored(ImVec4(0.5f, 1.0f, 0.5f, 1.0f), "On target! Score %d   (R: again)",
                       s.points());
  } else if (game.aim()) {
    const double speed = game.launch_velocity().norm();
    if (game.grounded()) {
      ImGui::Text("release to fling at %.1f m/s", speed);
    } else {
      ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "in the air: land first");
    }
  } else {
    ImGui::Text("drag back from the jelly, release to fling");
  }
  if (s.blow_ups > 0) ImGui::Text("guard resets: %d", s.blow_ups);
  ImGui::Text("physics %.1f ms, drawing %.1f ms", 1e3 * stats.recent_physics(),
              1e3 * stats.recent_draw());
  if (help) {
    ImGui::Separator();
    ImGui::TextUnformatted(
        "left drag from the jelly: aim, release: fling\n"
        "right drag: orbit   wheel: zoom   F: frame the course\n"
        "R: start again   H: this help   Esc: quit");
  }
  ImGui::End();
}

}  // namespace ressort::game
