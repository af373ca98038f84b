#include <gtest/gtest.h>

#include "viewer/playback.hpp"

using keyscope::viewer::Playback;

namespace {

Playback clip_of(int frames, double frame_time = 1.0 / 120.0) {
  Playback playback;
  playback.reset(frames, frame_time);
  return playback;
}

}  // namespace

TEST(Playback, StartsPausedOnFrameZero) {
  Playback playback = clip_of(100);
  EXPECT_EQ(playback.frame(), 0);
  EXPECT_FALSE(playback.playing());
  EXPECT_FALSE(playback.advance(1.0));  // paused: the clock does not move
  EXPECT_EQ(playback.frame(), 0);
}

TEST(Playback, AdvancesAtTheFrameTimeTimesTheSpeed) {
  Playback playback = clip_of(1000, 0.01);
  playback.set_playing(true);
  EXPECT_TRUE(playback.advance(0.105));
  EXPECT_EQ(playback.frame(), 10);
  playback.set_speed(2.0);
  playback.advance(0.1);
  EXPECT_EQ(playback.frame(), 30);
}

TEST(Playback, SpeedIsClampedToTheRange) {
  Playback playback = clip_of(10);
  playback.set_speed(100.0);
  EXPECT_DOUBLE_EQ(playback.speed(), Playback::kMaxSpeed);
  playback.set_speed(0.0);
  EXPECT_DOUBLE_EQ(playback.speed(), Playback::kMinSpeed);
}

TEST(Playback, LoopWrapsAndNoLoopStopsOnTheLastFrame) {
  Playback looping = clip_of(10, 0.1);
  looping.set_playing(true);
  looping.advance(1.25);  // 12.5 frames into a 10-frame clip
  EXPECT_EQ(looping.frame(), 2);
  EXPECT_TRUE(looping.playing());

  Playback once = clip_of(10, 0.1);
  once.set_loop(false);
  once.set_playing(true);
  once.advance(5.0);
  EXPECT_EQ(once.frame(), 9);
  EXPECT_FALSE(once.playing());
  once.set_playing(true);  // play again from the end starts over
  EXPECT_EQ(once.frame(), 0);
}

TEST(Playback, StepFirstLastAreClamped) {
  Playback playback = clip_of(5);
  playback.step(-1);
  EXPECT_EQ(playback.frame(), 0);
  playback.step(3);
  EXPECT_EQ(playback.frame(), 3);
  playback.step(10);
  EXPECT_EQ(playback.frame(), 4);
  playback.first();
  EXPECT_EQ(playback.frame(), 0);
  playback.last();
  EXPECT_EQ(playback.frame(), 4);
  playback.seek(2);
  EXPECT_DOUBLE_EQ(playback.time(), 2 * playback.frame_time());
}

TEST(Playback, EmptyAndSingleFrameClipsNeverPlay) {
  Playback empty = clip_of(0);
  empty.set_playing(true);
  EXPECT_FALSE(empty.playing());
  empty.last();
  EXPECT_EQ(empty.frame(), 0);
  Playback single = clip_of(1);
  single.set_playing(true);
  EXPECT_FALSE(single.advance(1.0));
}
