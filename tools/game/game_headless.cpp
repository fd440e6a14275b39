#include "game_headless.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "frame_stats.hpp"
#include "game_hud.hpp"
#include "game_log.hpp"
#include "game_view.hpp"
#include "headless_context.hpp"
#include "headless_imgui.hpp"
#include "png_file.hpp"

namespace ressort::game {

int run_headless(const GameOptions& options, Game& game) {
  using namespace playground;
  std::unique_ptr<HeadlessContext> context;
  std::unique_ptr<GameView> view;
  std::unique_ptr<HeadlessImGui> imgui;
  std::string renderer_name = "no renderer";
  if (!options.no_render) {
    try {
      context = std::make_unique<HeadlessContext>(options.width, options.height);
    } catch (const NoContextError& e) {
      std::cerr << "ressort-jelly-game: no headless GL context: " << e.what() << '\n';
      return exit_no_context;
    }
    renderer_name = context->renderer();
    view = std::make_unique<GameView>(game);
    view->frame(game, static_cast<double>(options.width) / options.height);
    imgui = std::make_unique<HeadlessImGui>(options.width, options.height);
  }

  std::optional<Recording> recording;
  if (!options.replay.empty()) recording = read_recording(options.replay, game_header);
  std::unique_ptr<InputRecorder> recorder;
  if (!options.record.empty()) {
    recorder = std::make_unique<InputRecorder>(options.record, game_header);
    game.record_to(recorder.get());
  }
  std::int64_t frames = recording ? recording->frames : options.frames.value_or(60);
  if (recording && options.frames) frames = std::min<std::int64_t>(frames, *options.frames);
  FrameStats stats;
  std::size_t next_line = 0;
  for (std::int64_t frame = 0; frame < frames; ++frame) {
    const double t0 = now_s();
    if (recording) {
      next_line = replay_frame(game, *recording, next_line);
    } else {
      game.frame(options.frame_dt);
    }
    const double t1 = now_s();
    if (view) {
      view->draw(game, options.width, options.height);
      ImGui::GetIO().DeltaTime = static_cast<float>(options.frame_dt);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      draw_hud(game, stats, false);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glFinish();  // the drawing time includes llvmpipe's rasterization, not just the submission
    }
    stats.add(t1 - t0, now_s() - t1);
  }
  if (context && !options.screenshot.empty()) write_png(options.screenshot, context->read_pixels());

  const std::uint64_t hash = state_hash(game.world());
  if (recorder) {
    game.record_to(nullptr);
    recorder->finish(game.played(), hash);
  }
  const double physics_ms = 1e3 * stats.median_physics();
  const double draw_ms = 1e3 * stats.median_draw();
  const Score& s = game.score();
  std::printf(
      "ressort-jelly-game: %lld frames at %dx%d on %s: median physics %.2f ms, drawing %.2f ms "
      "per frame (%.1f fps); flings %d, falls %d, %s, t = %.3f s\n",
      static_cast<long long>(frames), options.width, options.height, renderer_name.c_str(),
      physics_ms, draw_ms, 1e3 / (physics_ms + draw_ms), s.flings, s.falls,
      s.reached ? "on target" : "not on target", game.world().time());
  const bool played_out = recording && recording->finished && frames == recording->frames;
  if (played_out) {
    if (hash != recording->hash) {
      std::printf(
          "ressort-jelly-game: replay of %s ends in state %016llx, the recording in %016llx\n",
          options.replay.string().c_str(), static_cast<unsigned long long>(hash),
          static_cast<unsigned long long>(recording->hash));
      return exit_failure;
    }
    std::printf("ressort-jelly-game: replay of %s ends in the recorded state %016llx\n",
                options.replay.string().c_str(), static_cast<unsigned long long>(hash));
  }
  return exit_ok;
}

}  // namespace ressort::game
