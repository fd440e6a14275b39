// ressort-playground --headless: the screenshot shows the cloth where the simulation says it is.
// The playground writes, next to the PNG, the view-projection matrix it drew with and every
// surface vertex as drawn (tools/playground/sidecar.hpp); the test projects those vertices itself
// and compares with the pixels.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr int exit_no_context = 77;  // tools/playground/options.hpp

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

RunResult run_playground(const std::string& arguments, const fs::path& dir) {
  const fs::path log = dir / "output.txt";
  const std::string command =
      std::string(RESSORT_PLAYGROUND) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  RunResult run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  return run;
}

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom
};

Png read_png(const fs::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Png png;
  if (!png_image_begin_read_from_file(&image, file.string().c_str())) return png;
  image.format = PNG_FORMAT_RGB;
  png.width = static_cast<int>(image.width);
  png.height = static_cast<int>(image.height);
  png.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, png.rgb.data(), 0, nullptr)) png = Png{};
  return png;
}

struct Sidecar {
  int width = 0, height = 0;
  std::array<int, 3> background{};
  std::array<double, 16> view_projection{};  // row-major
  std::vector<std::array<double, 3>> vertices;
};

Sidecar read_sidecar(const fs::path& file) {
  std::ifstream in(file);
  Sidecar s;
  std::string word;
  std::size_t n = 0;
  in >> word >> s.width >> s.height;
  in >> word >> s.background[0] >> s.background[1] >> s.background[2];
  in >> word;
  for (double& m : s.view_projection) in >> m;
  in >> word >> n;
  s.vertices.resize(n);
  for (auto& v : s.vertices) in >> v[0] >> v[1] >> v[2];
  if (!in) return Sidecar{};
  return s;
}

/// Window coordinates of a point, px: x to the right, y down from the top row (PNG order), as
/// GL maps clip space to a width × height viewport. False behind the eye.
bool project(const Sidecar& s, const std::array<double, 3>& p, double& x, double& y) {
  double clip[4];
  for (int r = 0; r < 4; ++r) {
    clip[r] = s.view_projection[4 * r] * p[0] + s.view_projection[4 * r + 1] * p[1] +
              s.view_projection[4 * r + 2] * p[2] + s.view_projection[4 * r + 3];
  }
  if (clip[3] <= 0.0) return false;
  x = (clip[0] / clip[3] + 1.0) / 2.0 * s.width;
  y = (1.0 - clip[1] / clip[3]) / 2.0 * s.height;
  return true;
}

class PlaygroundHeadless : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ressort_playground_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept on failure, to look at the picture
  }
  fs::path dir_;
};

TEST_F(PlaygroundHeadless, ClothPixelsSitWhereItsParticlesProject) {
  const fs::path png_file = dir_ / "cloth.png";
  const fs::path sidecar_file = dir_ / "cloth.txt";
  const auto start = std::chrono::steady_clock::now();
  const RunResult run =
      run_playground(std::string(RESSORT_SCENES_DIR) +
                         "/hanging_cloth.json --headless --frames 60 --size 480x360 "
                         "--screenshot " +
                         png_file.string() + " --sidecar " + sidecar_file.string(),
                     dir_);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (run.exit_code == exit_no_context) GTEST_SKIP() << "no EGL context: " << run.output;
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::printf("playground: 60 frames in %.1f s: %s", seconds, run.output.c_str());

  const Png png = read_png(png_file);
  const Sidecar side = read_sidecar(sidecar_file);
  ASSERT_GT(png.width, 0) << "cannot read " << png_file;
  ASSERT_EQ(side.vertices.size(), 32u * 32u) << "cannot read " << sidecar_file;
  ASSERT_EQ(png.width, side.width);
  ASSERT_EQ(png.height, side.height);

  // A pixel belongs to the cloth when a channel differs from the clear colour by more than 20
  // (of 255): the clear colour is exact (no antialiasing, no dithering), and the cloth's darkest
  // shade — ambient 0.3 of its colour, on a face lit edge-on — still differs by more than 30.
  const int w = png.width, h = png.height;
  std::vector<char> cloth(static_cast<std::size_t>(w * h), 0);
  int count = 0, min_x = w, max_x = -1, min_y = h, max_y = -1;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &png.rgb[3 * static_cast<std::size_t>(y * w + x)];
      int diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(p[c] - side.background[c]));
      if (diff > 20) {
        cloth[static_cast<std::size_t>(y * w + x)] = 1;
        ++count;
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
  }
  // Not blank, and not all cloth: the camera frames the cloth with a margin.
  EXPECT_GT(count, w * h / 50) << "the image is (nearly) blank";
  EXPECT_LT(count, w * h * 9 / 10) << "the image is (nearly) all cloth";

  // Tolerance, px. The rasterizer colours a pixel when its centre is inside a triangle, so a
  // vertex on the silhouette has a coloured pixel centre within √2/2 px and the coloured pixels'
  // bounding box lies within 0.5 px of the projected one; GL's float transform against this
  // double one adds well under 0.01 px. 2 px leaves a margin for llvmpipe's subpixel snapping
  // and a sliver triangle at the silhouette, and is still far below a misplaced picture (a
  // flipped row order or a wrong matrix moves the cloth by tens of pixels).
  constexpr double tolerance = 2.0;
  double pmin_x = 1e300, pmax_x = -1e300, pmin_y = 1e300, pmax_y = -1e300;
  int misses = 0, inside = 0;
  for (const auto& v : side.vertices) {
    double x = 0.0, y = 0.0;
    ASSERT_TRUE(project(side, v, x, y)) << "a vertex is behind the camera";
    pmin_x = std::min(pmin_x, x);
    pmax_x = std::max(pmax_x, x);
    pmin_y = std::min(pmin_y, y);
    pmax_y = std::max(pmax_y, y);
    if (x < 0.0 || y < 0.0 || x >= w || y >= h) continue;
    ++inside;
    bool found = false;
    const int r = static_cast<int>(std::ceil(tolerance));
    for (int py = static_cast<int>(y) - r; py <= static_cast<int>(y) + r && !found; ++py) {
      for (int px = static_cast<int>(x) - r; px <= static_cast<int>(x) + r && !found; ++px) {
        if (px < 0 || py < 0 || px >= w || py >= h) continue;
        const double dx = px + 0.5 - x, dy = py + 0.5 - y;
        found = cloth[static_cast<std::size_t>(py * w + px)] != 0 &&
                dx * dx + dy * dy <= (tolerance + 0.5) * (tolerance + 0.5);
      }
    }
    if (!found) ++misses;
  }
  EXPECT_EQ(inside, static_cast<int>(side.vertices.size())) << "the cloth leaves the picture";
  EXPECT_EQ(misses, 0) << "vertices with no cloth pixel within " << tolerance << " px";
  // The coloured pixels [min, max] against the projected box [pmin, pmax): pixel i is coloured
  // when its centre i + 0.5 is inside, so min ≈ pmin − 0.5 and max ≈ pmax − 0.5.
  EXPECT_NEAR(min_x + 0.5, pmin_x, tolerance);
  EXPECT_NEAR(max_x + 0.5, pmax_x, tolerance);
  EXPECT_NEAR(min_y + 0.5, pmin_y, tolerance);
  EXPECT_NEAR(max_y + 0.5, pmax_y, tolerance);
}

TEST_F(PlaygroundHeadless, PanelIsDrawnIntoTheScreenshot) {
  const fs::path with = dir_ / "with.png", without = dir_ / "without.png";
  const std::string scene = std::string(RESSORT_SCENES_DIR) + "/hanging_cloth.json";
  const RunResult a = run_playground(
      scene + " --headless --frames 3 --size 480x360 --panel --screenshot " + with.string(), dir_);
  if (a.exit_code == exit_no_context) GTEST_SKIP() << "no EGL context: " << a.output;
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const RunResult b = run_playground(
      scene + " --headless --frames 3 --size 480x360 --screenshot " + without.string(), dir_);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const Png p = read_png(with), q = read_png(without);
  ASSERT_EQ(p.rgb.size(), q.rgb.size());
  ASSERT_FALSE(p.rgb.empty());
  // The panel sits at the top left: that corner differs, the bottom-right corner does not.
  int top_left = 0, bottom_right = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const std::size_t a0 = 3 * static_cast<std::size_t>((20 + y) * p.width + 20 + x);
      const std::size_t b0 =
          3 * static_cast<std::size_t>((p.height - 1 - y) * p.width + p.width - 1 - x);
      top_left += p.rgb[a0] != q.rgb[a0] || p.rgb[a0 + 1] != q.rgb[a0 + 1];
      bottom_right += p.rgb[b0] != q.rgb[b0] || p.rgb[b0 + 1] != q.rgb[b0 + 1];
    }
  }
  EXPECT_GT(top_left, 400) << "no panel drawn";
  EXPECT_EQ(bottom_right, 0);
}

// A drag on the cloth, written as the window would record it: a grab ray through the cloth's
// middle, the target moved along a path for 14 frames, the release, 30 frames of 1/60 s. A first
// run plays it and records what it played with the final state's hash; replaying that recording
// must end in the same state bit for bit (the playground exits 1 otherwise).
TEST_F(PlaygroundHeadless, ReplayedDragEndsInTheRecordedState) {
  auto h = [](double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%a", x);
    return std::string(text);
  };
  const fs::path script = dir_ / "drag.txt", recording = dir_ / "recording.txt";
  {
    std::ofstream out(script);
    out << "ressort-playground-input 1\n";
    for (int frame = 0; frame < 30; ++frame) {
      if (frame == 2) {
        out << "grab " << h(0.0) << ' ' << h(0.5) << ' ' << h(2.0) << ' ' << h(0.0) << ' ' << h(0.0)
            << ' ' << h(-1.0) << ' ' << h(20.0) << ' ' << h(0.1) << '\n';
      }
      if (frame > 2 && frame < 16) {
        const double s = frame - 2;
        out << "move " << h(0.02 * s) << ' ' << h(0.5 + 0.01 * s) << ' ' << h(0.03 * s) << '\n';
      }
      if (frame == 16) out << "release\n";
      out << "frame " << h(1.0 / 60.0) << '\n';
    }
  }
  const std::string scene = std::string(RESSORT_SCENES_DIR) + "/hanging_cloth.json --headless ";
  const RunResult first = run_playground(
      scene + "--replay " + script.string() + " --record " + recording.string(), dir_);
  if (first.exit_code == exit_no_context) GTEST_SKIP() << "no EGL context: " << first.output;
  ASSERT_EQ(first.exit_code, 0) << first.output;
  std::ifstream in(recording);
  std::string line, last;
  int grabs = 0, moves = 0;
  while (std::getline(in, line)) {
    grabs += line.rfind("grab ", 0) == 0;
    moves += line.rfind("move ", 0) == 0;
    last = line;
  }
  EXPECT_EQ(grabs, 1);
  EXPECT_EQ(moves, 13);
  ASSERT_EQ(last.rfind("end 30 ", 0), 0u) << last;
  const std::string hash = last.substr(7);

  const RunResult second = run_playground(scene + "--replay " + recording.string(), dir_);
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("ends in the recorded state " + hash), std::string::npos)
      << second.output;
}

// The window mode, run for 40 frames on a virtual X display (xvfb-run, from tools/setup) with
// its inputs recorded: the frame loop that overlaps physics and drawing (README.md,
// "Playground") ends, and the headless replay of what it recorded — the wall-clock frame times
// included — ends in the same state bit for bit.
TEST_F(PlaygroundHeadless, AWindowRunReplaysHeadlessToTheSameState) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (tools/setup installs it)";
  const fs::path recording = dir_ / "window.txt";
  const std::string scene = std::string(RESSORT_SCENES_DIR) + "/hanging_cloth.json";
  const fs::path log = dir_ / "window_output.txt";
  // Under the asan preset, leak checking is off for this run only: the X11/GLX driver stack
  // leaks from a module it unloads before exit, which no suppression can name (the headless
  // tests above still check our code for leaks; every other sanitizer check stays on).
  const std::string command =
      "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 1024x768x24' " +
      std::string(RESSORT_PLAYGROUND) + " " + scene + " --frames 40 --record " +
      recording.string() + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream window_log(log);
  std::stringstream window_output;
  window_output << window_log.rdbuf();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << window_output.str();
  std::ifstream in(recording);
  std::string line, last;
  int frames = 0;
  while (std::getline(in, line)) {
    frames += line.rfind("frame ", 0) == 0;
    last = line;
  }
  EXPECT_EQ(frames, 40);
  ASSERT_EQ(last.rfind("end 40 ", 0), 0u) << last;
  const RunResult replay =
      run_playground(scene + " --headless --replay " + recording.string(), dir_);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("ends in the recorded state " + last.substr(7)), std::string::npos)
      << replay.output;
}

TEST_F(PlaygroundHeadless, BadInputIsOneLineAndExitTwo) {
  const RunResult missing =
      run_playground((dir_ / "no_such_scene.json").string() + " --headless", dir_);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no_such_scene.json"), std::string::npos) << missing.output;
  EXPECT_EQ(std::count(missing.output.begin(), missing.output.end(), '\n'), 1) << missing.output;
  const RunResult usage = run_playground("--frames zero --headless", dir_);
  EXPECT_EQ(usage.exit_code, 2) << usage.output;
}

}  // namespace
