#include "options.hpp"

#include <charconv>
#include <string_view>

namespace ressort::playground {

int parse_int(std::string_view flag, std::string_view text, int min, int max) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || value < min || value > max) {
    throw UsageError(std::string(flag) + " wants an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "], got '" + std::string(text) + "'");
  }
  return value;
}

void parse_size(std::string_view text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) throw UsageError("--size wants WxH, e.g. 960x640");
  width = parse_int("--size", text.substr(0, x), 16, 8192);
  height = parse_int("--size", text.substr(x + 1), 16, 8192);
}

std::string usage() {
  return "usage: ressort-playground [FILE] [options]\n"
         "  FILE                 scene (.json) or mesh file (default: compare/scenes/"
         "hanging_cloth.json)\n"
         "  --set POINTER=VALUE  override a scene value, e.g. /mesh/file=cloth_quad_64x64.obj\n"
         "  --size WxH           framebuffer size in pixels (default 960x640)\n"
         "  --headless           render through EGL without a display (Mesa surfaceless)\n"
         "  --frames N           frames to step and draw, then quit (headless default 60)\n"
         "  --screenshot FILE    headless: write the last frame as PNG\n"
         "  --sidecar FILE       headless: write the view-projection and drawn vertices\n"
         "  --panel              headless: draw the ImGui panel too\n"
         "  --record FILE        write every input (mouse, panel, frames) to FILE\n"
         "  --replay FILE        headless: play FILE's inputs; exit 1 unless the final state\n"
         "                       hash equals the recorded one\n"
         "  -h, --help           this text\n"
         "Exit codes: 0 ok, 1 failure, 2 bad input, 77 no GL context could be made.\n";
}

Options parse_options(int argc, char** argv, const std::filesystem::path& default_file) {
  Options options;
  bool have_file = false;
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
    } else if (arg == "--panel") {
      options.panel = true;
    } else if (arg == "--frames") {
      options.frames = parse_int(arg, value(), 1, 10'000'000);
    } else if (arg == "--screenshot") {
      options.screenshot = value();
    } else if (arg == "--sidecar") {
      options.sidecar = value();
    } else if (arg == "--record") {
      options.record = value();
    } else if (arg == "--replay") {
      options.replay = value();
    } else if (arg == "--set") {
      options.sets.emplace_back(value());
    } else if (arg == "--size") {
      parse_size(value(), options.width, options.height);
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("unknown option '" + std::string(arg) + "' (see --help)");
    } else if (have_file) {
      throw UsageError("one file only, got '" + options.file.string() + "' and '" +
                       std::string(arg) + "'");
    } else {
      options.file = arg;
      have_file = true;
    }
  }
  if (!have_file) options.file = default_file;
  if (!options.headless &&
      (!options.screenshot.empty() || !options.sidecar.empty() || !options.replay.empty())) {
    throw UsageError("--screenshot, --sidecar and --replay need --headless");
  }
  if (!options.replay.empty() && options.frames) {
    throw UsageError("--replay plays the recording's frames: no --frames with it");
  }
  return options;
}

}  // namespace ressort::playground
