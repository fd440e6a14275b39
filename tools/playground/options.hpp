#pragma once
/// \file
/// The playground's command line: which file to open, window or headless, and what the headless
/// run writes.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ressort::playground {

/// Exit codes: 0 done, 1 failure, 2 bad input (usage, missing or bad file), and 77 when no GL
/// context can be made (no display, no EGL): the test skips on it, as automake's convention.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_no_context = 77;

/// A bad command line; what() is the one line to print.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::filesystem::path file;     ///< scene (.json) or mesh (anything else assimp reads)
  std::vector<std::string> sets;  ///< scene overrides "POINTER=VALUE" (scene files only)
  bool headless = false;          ///< EGL surfaceless + FBO instead of a window
  /// Frames to step and draw (≥ 1), then quit; headless default 60, a window runs until closed.
  std::optional<int> frames;
  std::filesystem::path screenshot;  ///< headless: PNG of the last frame (empty: none)
  std::filesystem::path sidecar;     ///< headless: view-projection and drawn vertices (text)
  bool panel = false;                ///< headless: draw the ImGui panel into the screenshot
  std::filesystem::path record;      ///< write every input to this file (input_log.hpp)
  std::filesystem::path replay;      ///< headless: play this recording's inputs, check its end hash
  int width = 960;                   ///< framebuffer width, px
  int height = 640;                  ///< framebuffer height, px
  double frame_dt = 1.0 / 60.0;      ///< headless: simulated time per frame, s
  bool help = false;                 ///< --help was given
};

/// An integer option's value in [min, max]; throws UsageError naming `flag` otherwise.
int parse_int(std::string_view flag, std::string_view text, int min, int max);
/// A `--size WxH` value (16–8192 each); throws UsageError.
void parse_size(std::string_view text, int& width, int& height);

/// The usage text.
std::string usage();

/// Parses argv; a missing file argument means `default_file`. Throws UsageError.
Options parse_options(int argc, char** argv, const std::filesystem::path& default_file);

}  // namespace ressort::playground
