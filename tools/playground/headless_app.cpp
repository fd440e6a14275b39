#include "headless_app.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "background_step.hpp"
#include "camera.hpp"
#include "frame_stats.hpp"
#include "headless_context.hpp"
#include "headless_imgui.hpp"
#include "input_log.hpp"
#include "panel.hpp"
#include "png_file.hpp"
#include "renderer.hpp"
#include "sidecar.hpp"
#include "view.hpp"

namespace ressort::playground {

int run_headless(const Options& options, Simulation& sim) {
  std::unique_ptr<HeadlessContext> context;
  try {
    context = std::make_unique<HeadlessContext>(options.width, options.height);
  } catch (const NoContextError& e) {
    std::cerr << "ressort-playground: no headless GL context: " << e.what() << '\n';
    return exit_no_context;
  }
  Renderer renderer;
  const Eigen::AlignedBox3d bounds = view_bounds(sim);
  renderer.set_colliders(sim.scene(), bounds);
  OrbitCamera camera;
  camera.frame(bounds);
  const double aspect = static_cast<double>(options.width) / options.height;
  std::unique_ptr<HeadlessImGui> imgui;
  if (options.panel) imgui = std::make_unique<HeadlessImGui>(options.width, options.height);

  FrameStats stats;
  const std::string renderer_name = context->renderer();
  std::optional<Recording> recording;
  if (!options.replay.empty()) recording = read_recording(options.replay, playground_header);
  std::unique_ptr<InputRecorder> recorder;
  if (!options.record.empty()) {
    recorder = std::make_unique<InputRecorder>(options.record, playground_header);
    sim.record_to(recorder.get());
  }
  const std::int64_t frames = recording ? recording->frames : options.frames.value_or(60);
  std::size_t next_line = 0;
  // Frame n's physics runs on a second thread while frame n − 1 is drawn (BackgroundStep), as a
  // game's frame loop does; the world is read before the step starts. A last drawing after the
  // loop shows the state after every frame: what the screenshot and the sidecar hold.
  const Eigen::Matrix4f view_projection = camera.view_projection(aspect);
  // What a frame shows, read from the world (and the panel, which reads the simulation) while
  // no step runs.
  auto capture = [&] {
    renderer.capture(sim.world(), std::nullopt);
    if (!imgui) return;
    ImGui::GetIO().DeltaTime = static_cast<float>(options.frame_dt);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    (void)draw_panel(sim, stats, renderer_name);  // nobody clicks in a headless run
    ImGui::Render();
  };
  auto draw = [&] {
    renderer.render(view_projection, camera.eye(), options.width, options.height);
    if (imgui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();  // the drawing time includes llvmpipe's rasterization, not just the submission
  };
  for (std::int64_t frame = 0; frame < frames; ++frame) {
    const double start = now_s();
    capture();
    BackgroundStep physics([&] {
      if (recording) {
        next_line = replay_frame(sim, *recording, next_line);
      } else {
        sim.frame(options.frame_dt);
      }
    });
    const double t1 = now_s();
    draw();
    const double drawing = now_s() - t1;
    stats.add(physics.join(), drawing);
    stats.add_period(now_s() - start);
  }
  capture();
  draw();

  if (!options.screenshot.empty()) write_png(options.screenshot, context->read_pixels());
  if (!options.sidecar.empty()) {
    write_sidecar(options.sidecar, options.width, options.height, camera.view_projection(aspect),
                  renderer.drawn_positions());
  }
  const std::uint64_t hash = state_hash(sim.world());
  if (recorder) {
    sim.record_to(nullptr);
    recorder->finish(sim.played(), hash);
  }
  const double physics_ms = 1e3 * stats.median_physics();
  const double draw_ms = 1e3 * stats.median_draw();
  const double frame_ms = 1e3 * stats.median_period();
  std::printf(
      "ressort-playground: %d frames of %s (%d particles) at %dx%d on %s: median physics %.2f "
      "ms, drawing %.2f ms, side by side %.2f ms per frame (%.1f fps)\n",
      static_cast<int>(frames), sim.scene().name.c_str(), sim.scene().model.size(), options.width,
      options.height, renderer_name.c_str(), physics_ms, draw_ms, frame_ms, 1e3 / frame_ms);
  if (recording && recording->finished) {
    if (hash != recording->hash) {
      std::printf(
          "ressort-playground: replay of %s ends in state %016llx, the recording in %016llx\n",
          options.replay.string().c_str(), static_cast<unsigned long long>(hash),
          static_cast<unsigned long long>(recording->hash));
      return exit_failure;
    }
    std::printf("ressort-playground: replay of %s ends in the recorded state %016llx\n",
                options.replay.string().c_str(), static_cast<unsigned long long>(hash));
  }
  return exit_ok;
}

}  // namespace ressort::playground
