#pragma once
/// \file
/// The game in a GLFW window: the mouse flings, the keys reset and move the camera, the world
/// steps by the wall-clock time of each frame.

#include "game.hpp"
#include "game_options.hpp"

namespace ressort::game {

/// Returns the exit code (exit_no_context when no window can be opened).
int run_window(const GameOptions& options, Game& game);

}  // namespace ressort::game
