#pragma once
/// \file
/// The headless run: N frames (or a recording's) played, drawn into an EGL framebuffer or not
/// drawn at all (--no-render), the last one written as PNG, median frame times printed, and a
/// replay's final state checked against its recorded hash.

#include "game.hpp"
#include "game_options.hpp"

namespace ressort::game {

/// Returns the exit code (exit_no_context when EGL cannot make a context).
int run_headless(const GameOptions& options, Game& game);

}  // namespace ressort::game
