// The jelly game's logic without any GL (tools/game/game.hpp): the committed recordings (a fling
// and a landing; the whole course to the target) replay to their recorded final states bit for
// bit, the fling gives the whole jelly the aimed velocity, reset is a fresh game and a fall
// starts the jelly again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "game.hpp"
#include "game_log.hpp"
#include "recording.hpp"

namespace {

using ressort::Ray;
using ressort::game::Game;
using ressort::playground::read_recording;
using ressort::playground::Recording;
using ressort::playground::state_hash;

constexpr double frame_dt = 1.0 / 60.0;

/// A ray from the camera's side (+z) straight at (x, y) in the course's plane z = 0.
Ray at(double x, double y) {
  Ray ray;
  ray.origin = Eigen::Vector3d(x, y, 5.0);
  ray.direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  return ray;
}

void play(Game& game, int frames) {
  for (int k = 0; k < frames; ++k) game.frame(frame_dt);
}

/// Plays the whole recording.
void replay(Game& game, const Recording& recording) {
  std::size_t next = 0;
  for (std::int64_t frame = 0; frame < recording.frames; ++frame) {
    next = ressort::game::replay_frame(game, recording, next);
  }
  EXPECT_EQ(next, recording.lines.size());
}

TEST(JellyGame, RecordedFlingAndLandingEndsInTheRecordedStateBitForBit) {
  const Recording recording = read_recording(RESSORT_GAME_REPLAY, ressort::game::game_header);
  ASSERT_TRUE(recording.finished);
  Game game;
  replay(game, recording);
  EXPECT_EQ(state_hash(game.world()), recording.hash)
      << "the engine is deterministic (engine/README.md §11): same inputs, same bits";
  // What the recording shows: one fling from the start, a landing on the rising platform (the
  // course's second), riding on it, no fall and no guard reset.
  EXPECT_EQ(game.score().flings, 1);
  EXPECT_EQ(game.score().falls, 0);
  EXPECT_EQ(game.score().blow_ups, 0);
  EXPECT_TRUE(game.grounded());
  const ressort::Box& rising = game.course().platforms.at(1).box;
  const Eigen::Vector3d centre = game.jelly_centre();
  EXPECT_LT(std::abs(centre.x() - rising.center.x()), rising.half_extents.x());
  EXPECT_GT(centre.y(), rising.center.y() + game.collider_offsets()[1].y());
  // Its speed is the platform's (at most 0.15 m · 2π / 5 s ≈ 0.19 m/s) and a little wobble.
  EXPECT_LT(game.jelly_velocity().norm(), 0.3);
}

TEST(JellyGame, FullRunReachesTheTargetInFourFlings) {
  // The whole course: start, rising platform, through the curtain, the sliding platform, the
  // target (tools/game/course.cpp). About 4 s in release: labelled heavy for the sanitizers.
  const Recording recording = read_recording(RESSORT_GAME_FULL_RUN, ressort::game::game_header);
  ASSERT_TRUE(recording.finished);
  Game game;
  replay(game, recording);
  EXPECT_EQ(state_hash(game.world()), recording.hash);
  const ressort::game::Score& score = game.score();
  EXPECT_TRUE(score.reached);
  EXPECT_EQ(score.flings, 4);
  EXPECT_EQ(score.falls, 0);
  EXPECT_EQ(score.blow_ups, 0);
  EXPECT_GT(game.world().collision_stats().proximity, 0) << "the jelly met the curtain";
  // 1000 − 100 per fling after the first − 10 per whole second (8 s to rest on the target).
  EXPECT_EQ(score.points(), 1000 - 300 - 10 * static_cast<int>(score.time));
  EXPECT_EQ(static_cast<int>(score.time), 8);
}

TEST(JellyGame, FlingGivesTheWholeJellyTheAimedVelocity) {
  Game game;
  play(game, 30);  // settled on the start platform
  ASSERT_TRUE(game.grounded());
  const Eigen::Vector3d centre = game.jelly_centre();
  ASSERT_TRUE(game.press(at(centre.x(), centre.y())));
  game.drag(at(centre.x() - 0.3, centre.y() - 0.2));
  const Eigen::Vector3d dv = game.launch_velocity();
  // Δv = −gain · pull (tools/game/course.hpp), well under the cap.
  const double gain = game.course().sling.gain;
  ASSERT_LT(gain * std::hypot(0.3, 0.2), game.course().sling.max_speed);
  EXPECT_NEAR(dv.x(), gain * 0.3, 1e-9);
  EXPECT_NEAR(dv.y(), gain * 0.2, 1e-9);
  EXPECT_NEAR(dv.z(), 0.0, 1e-12);
  const Eigen::Vector3d before = game.jelly_velocity();
  game.release();
  // The impulses sum to M Δv: the mean velocity changes by Δv to round-off (|v| ~ 3 m/s).
  EXPECT_LT((game.jelly_velocity() - before - dv).norm(), 1e-12);
  EXPECT_EQ(game.score().flings, 1);
  EXPECT_FALSE(game.aim());
}

TEST(JellyGame, PressBesideTheJellyDoesNotAim) {
  Game game;
  play(game, 5);
  EXPECT_FALSE(game.press(at(-2.0, 2.0)));
  game.release();
  EXPECT_EQ(game.score().flings, 0);
}

TEST(JellyGame, ResetIsAFreshGame) {
  Game fresh;
  play(fresh, 10);
  Game game;
  play(game, 20);
  ASSERT_TRUE(game.press(at(game.jelly_centre().x(), game.jelly_centre().y())));
  game.drag(at(game.jelly_centre().x() - 0.2, game.jelly_centre().y()));
  game.release();
  play(game, 20);
  game.reset();
  EXPECT_EQ(game.score().flings, 0);
  play(game, 10);
  EXPECT_EQ(state_hash(game.world()), state_hash(fresh.world()));
}

TEST(JellyGame, AJellyFlungOffTheCourseStartsAgain) {
  Game game;
  play(game, 20);
  const Eigen::Vector3d start = game.jelly_centre();
  ASSERT_TRUE(game.press(at(start.x(), start.y())));
  game.drag(at(start.x() + 0.5, start.y() - 0.2));  // pulled forward: flung backwards, off
  game.release();
  for (int k = 0; k < 180 && game.score().falls == 0; ++k) game.frame(frame_dt);
  EXPECT_EQ(game.score().falls, 1);
  EXPECT_NEAR(game.jelly_centre().x(), game.course().jelly.start.x(), 1e-12);
  EXPECT_NEAR(game.jelly_centre().y(), game.course().jelly.start.y(), 1e-12);
}

}  // namespace
