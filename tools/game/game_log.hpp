#pragma once
/// \file
/// The jelly game's recording (the common format, its end line and hash:
/// tools/playground/recording.hpp). Lines, numbers as hexadecimal floats:
/// - `ressort-jelly-game-input 1`: the header;
/// - `press ox oy oz dx dy dz`: Game::press along the ray (m; direction of any length);
/// - `drag ox oy oz dx dy dz`: Game::drag; `release`: Game::release; `reset`: Game::reset;
/// - `frame dt`: Game::frame(dt), one frame;
/// - `end frames hash`: the last line of a finished recording.

#include <cstddef>
#include <string>

#include "recording.hpp"

namespace ressort::game {

class Game;

/// The game's first line.
inline const std::string game_header = "ressort-jelly-game-input 1";

/// Applies lines from `next` up to and including the next frame line. Returns the index after
/// it. Throws playground::RecordingError for a malformed line.
std::size_t replay_frame(Game& game, const playground::Recording& recording, std::size_t next);

}  // namespace ressort::game
