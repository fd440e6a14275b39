#pragma once
/// \file
/// ressort-jelly-game's command line: window or headless, logic only, what a headless run
/// writes, and recording and replay. Exit codes and UsageError are the playground's
/// (tools/playground/options.hpp).

#include <filesystem>
#include <optional>
#include <string>

#include "options.hpp"

namespace ressort::game {

struct GameOptions {
  bool headless = false;   ///< EGL surfaceless + FBO instead of a window
  bool no_render = false;  ///< the logic alone, no GL at all (replays in tests)
  /// Frames to play, then quit: headless default 60 (with --replay: the recording's, or fewer).
  std::optional<int> frames;
  std::filesystem::path screenshot;  ///< headless: PNG of the last frame (empty: none)
  std::filesystem::path record;      ///< write every input to this file (game_log.hpp)
  std::filesystem::path replay;      ///< play this recording; check its end hash if played out
  int width = 960;                   ///< framebuffer width, px
  int height = 540;                  ///< framebuffer height, px
  double frame_dt = 1.0 / 60.0;      ///< headless: game time per frame, s
  bool help = false;                 ///< --help was given
};

/// The usage text.
std::string game_usage();

/// Parses argv; throws playground::UsageError.
GameOptions parse_game_options(int argc, char** argv);

}  // namespace ressort::game
