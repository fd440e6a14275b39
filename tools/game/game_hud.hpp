#pragma once
/// \file
/// The score, the hints and the frame times, drawn with Dear ImGui over the game.

#include "frame_stats.hpp"
#include "game.hpp"

namespace ressort::game {

/// One ImGui window in the top-left corner; `help` adds the controls. Between ImGui::NewFrame
/// and ImGui::Render.
void draw_hud(const Game& game, const playground::FrameStats& stats, bool help);

}  // namespace ressort::game
