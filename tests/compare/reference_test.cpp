// The references runs are measured against, and the frame schedule they share.
#include <gtest/gtest.h>

#include <cmath>

#include "networks.hpp"
#include "ressort/compare/comparison.hpp"
#include "ressort/compare/frame_schedule.hpp"
#include "ressort/compare/reference.hpp"
#include "ressort/scene/scene_loader.hpp"

namespace ressort::compare {
namespace {

TEST(FrameSchedule, FollowsTheRunRule) {
  const auto steps = frame_steps(2.0, 100.0, 1e-3);  // oscillator.json
  ASSERT_EQ(steps.size(), 201u);
  EXPECT_EQ(steps[1], 10);
  EXPECT_EQ(steps.back(), 2000);
  const auto coarse = frame_steps(1.0, 30.0, 0.1);  // dt > 1 / rate: each step once
  EXPECT_EQ(coarse.size(), 11u);
}

// The oscillator's closed form (engine/README.md §4): x1(t) = 1 + 0.1 cos(10 t) m.
TEST(Reference, OscillatorSceneIsAnalytic) {
  const scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "oscillator.json");
  const auto exact = analytic_solution(scene.model, scene.initial, scene.duration);
  ASSERT_TRUE(exact);
  for (double t : {0.0, 0.3, 1.7}) {
    EXPECT_NEAR(exact->state(t).x(0, 1), 1.0 + 0.1 * std::cos(10.0 * t), 1e-15);
    EXPECT_NEAR(exact->state(t).v(0, 1), -std::sin(10.0 * t), 1e-14);
  }
}

// Damped (ζ = 0.1) and free fall too; a cloth has no closed form.
TEST(Reference, DampedOscillatorAndFreeFallAreAnalyticClothIsNot) {
  const scene::Scene damped =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "damped_oscillator.json");
  const auto d = analytic_solution(damped.model, damped.initial, damped.duration);
  ASSERT_TRUE(d);
  const double z = 0.1, w = 10.0, wd = w * std::sqrt(1 - z * z), t = 0.9;
  EXPECT_NEAR(d->state(t).x(0, 1),
              1.0 + 0.1 * std::exp(-z * w * t) *
                        (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)),
              1e-15);
  const scene::Scene fall =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "free_fall.json");
  const auto f = analytic_solution(fall.model, fall.initial, fall.duration);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->state(1.0).x(1, 0), 10.0 - 4.905, 1e-14);
  const test::Cloth cloth(6);
  EXPECT_FALSE(analytic_solution(cloth.model, cloth.start, 1.0));
}

// rk4 refinement stops once halving its step moves it by less than a tenth of the smallest
// error: against a fake run error of 1e-3 the first pair of steps already qualifies.
TEST(Reference, Rk4IsRefinedUntilHalvingIsBelowATenthOfTheSmallestError) {
  const test::Cloth cloth(8, 100.0);
  WorldSettings settings;
  settings.dt = 1.0 / 60.0;
  const auto steps = frame_steps(0.5, 30.0, settings.dt);
  const ErrorNorm norm = make_error_norm(cloth.model, cloth.start, {});
  const Reference r = rk4_reference(cloth.model, cloth.start, settings, settings.dt, steps, norm,
                                    [](const Trajectory&) { return 1e-3; });
  EXPECT_TRUE(r.converged) << r.description;
  EXPECT_LT(r.halving_change, 1e-4);
  EXPECT_EQ(r.trajectory.x.size(), steps.size());
  EXPECT_NE(r.description.find("rk4 at h = "), std::string::npos);
}

// A comparison asked to stop (ComparisonOptions::stop, a SIGINT in the command) keeps what it
// finished, at each of its stages, on the hanging chain (no closed form: an rk4 reference).
TEST(StoppedComparison, KeepsTheFinishedRunsAndSaysWhereItStopped) {
  scene::Scene scene =
      scene::load_scene(std::filesystem::path(RESSORT_SCENES_DIR) / "hanging_chain.json");
  ComparisonOptions options;
  options.runs = {RunSpec{Engine::ressort, Integrator::semi_implicit_euler},
                  RunSpec{Engine::ressort, Integrator::rk4}};
  options.repeats = 1;
  const std::size_t frames =
      frame_steps(scene.duration, scene.frame_rate, scene.settings.dt).size();

  // During the first run: it ends at the frame where the stop is seen (the 10th poll: one
  // before the run, then one after each frame, so at frame 9), the second is not run, and there
  // is no reference, so no error.
  int polls = 0;
  options.stop = [&] { return ++polls >= 10; };
  const Comparison during_run = run_comparison(scene, options);
  ASSERT_EQ(during_run.runs.size(), 1u);
  const RunResult& cut = during_run.runs[0];
  EXPECT_EQ(cut.status, RunStatus::interrupted);
  EXPECT_EQ(cut.trajectory.x.size(), 10u);  // frames 0 to 9
  EXPECT_EQ(cut.metrics.size(), 10u);
  EXPECT_TRUE(std::isnan(cut.max_rms_error));
  ASSERT_EQ(during_run.not_run.size(), 1u);
  EXPECT_EQ(during_run.not_run[0].integrator, Integrator::rk4);
  EXPECT_EQ(during_run.reference.kind, ReferenceKind::none);
  EXPECT_EQ(
      during_run.stopped.rfind("during the run of ressort:semi-implicit-euler, after step ", 0), 0u)
      << during_run.stopped;

  // After both runs, during the reference (the third poll after them: one before the reference
  // starts, then one per frame of its first rk4 run): both runs whole, no reference.
  bool runs_done = false;
  int after = 0;
  options.progress = [&](const std::string& line) {
    if (line.rfind("ressort:rk4:", 0) == 0) runs_done = true;
  };
  options.stop = [&] { return runs_done && ++after >= 3; };
  const Comparison during_reference = run_comparison(scene, options);
  ASSERT_EQ(during_reference.runs.size(), 2u);
  for (const RunResult& r : during_reference.runs) {
    EXPECT_EQ(r.status, RunStatus::ok);
    EXPECT_EQ(r.trajectory.x.size(), frames);
  }
  EXPECT_EQ(during_reference.reference.kind, ReferenceKind::none);
  EXPECT_EQ(during_reference.stopped, "during the rk4 reference (every run complete)");

  // Never asked: the same runs, bit for bit, and a reference.
  options.stop = {};
  const Comparison whole = run_comparison(scene, options);
  EXPECT_TRUE(whole.stopped.empty());
  EXPECT_EQ(whole.reference.kind, ReferenceKind::rk4);
  ASSERT_EQ(whole.runs.size(), 2u);
  EXPECT_EQ(whole.runs[1].trajectory.x.back(), during_reference.runs[1].trajectory.x.back());
  EXPECT_EQ(whole.runs[0].trajectory.x[9], cut.trajectory.x[9]);
}

}  // namespace
}  // namespace ressort::compare
