#include "game_log.hpp"

#include <sstream>

#include "game.hpp"

namespace ressort::game {

std::size_t replay_frame(Game& game, const playground::Recording& recording, std::size_t next) {
  using playground::read_double;
  using playground::read_vector;
  while (next < recording.lines.size()) {
    const std::string& line = recording.lines[next++];
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    try {
      if (kind == "frame") {
        game.frame(read_double(in));
        return next;
      } else if (kind == "press" || kind == "drag") {
        Ray ray;
        ray.origin = read_vector(in);
        ray.direction = read_vector(in);
        if (kind == "press") {
          game.press(ray);
        } else {
          game.drag(ray);
        }
      } else if (kind == "release") {
        game.release();
      } else if (kind == "reset") {
        game.reset();
      } else {
        throw playground::RecordingError("unknown input '" + kind + "'");
      }
    } catch (const std::exception& e) {
      throw playground::RecordingError("recording line '" + line + "': " + e.what());
    }
  }
  return next;
}

}  // namespace ressort::game
