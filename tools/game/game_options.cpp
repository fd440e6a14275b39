#include "game_options.hpp"

#include <string_view>

namespace ressort::game {

using playground::parse_int;
using playground::UsageError;

std::string game_usage() {
  return "usage: ressort-jelly-game [options]\n"
         "  Drag back from the jelly with the left mouse button and release to fling it; reach\n"
         "  the green platform. R: start again, F: frame the course, right drag: orbit, wheel:\n"
         "  zoom, Esc: quit.\n"
         "  --size WxH           framebuffer size in pixels (default 960x540)\n"
         "  --headless           render through EGL without a display (Mesa surfaceless)\n"
         "  --no-render          the game logic alone, no GL (with --replay: a test)\n"
         "  --frames N           frames to play, then quit (headless default 60; with --replay\n"
         "                       stop after N of the recording's frames)\n"
         "  --screenshot FILE    headless: write the last frame as PNG\n"
         "  --record FILE        write every input (mouse, keys, frames) to FILE\n"
         "  --replay FILE        headless or --no-render: play FILE's inputs; played out, exit 1\n"
         "                       unless the final state hash equals the recorded one\n"
         "  -h, --help           this text\n"
         "Exit codes: 0 ok, 1 failure, 2 bad input, 77 no GL context could be made.\n";
}

GameOptions parse_game_options(int argc, char** argv) {
  GameOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> std::string_view {
      if (i + 1 >= argc) throw UsageError(std::string(arg) + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--headless") {
      options.headless = true;
    } else if (arg == "--no-render") {
      options.no_render = true;
    } else if (arg == "--frames") {
      options.frames = parse_int(arg, value(), 1, 10'000'000);
    } else if (arg == "--screenshot") {
      options.screenshot = value();
    } else if (arg == "--record") {
      options.record = value();
    } else if (arg == "--replay") {
      options.replay = value();
    } else if (arg == "--size") {
      playground::parse_size(value(), options.width, options.height);
    } else {
      throw UsageError("unknown argument '" + std::string(arg) + "' (see --help)");
    }
  }
  if (options.no_render && !options.screenshot.empty()) {
    throw UsageError("--no-render draws nothing: no --screenshot with it");
  }
  if (!options.headless && !options.no_render &&
      (!options.screenshot.empty() || !options.replay.empty())) {
    throw UsageError("--screenshot and --replay need --headless or --no-render");
  }
  return options;
}

}  // namespace ressort::game
