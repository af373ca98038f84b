#pragma once
// Playback of a clip at its Frame Time: pure arithmetic, no clock and no GL, so the window, the
// offscreen render and the tests drive it the same way (the window passes the wall-clock dt).

namespace keyscope::viewer {

class Playback {
 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 4.0;

  // A new clip: back to frame 0, paused, speed and loop kept.
  void reset(int frame_count, double frame_time);

  int frame() const { return frame_; }
  int frame_count() const { return frame_count_; }
  double frame_time() const { return frame_time_; }
  double time() const { return time_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool loop() const { return loop_; }

  void set_playing(bool playing);
  void toggle_playing() { set_playing(!playing_); }
  void set_speed(double speed);  // clamped to [kMinSpeed, kMaxSpeed]
  void set_loop(bool loop) { loop_ = loop; }

  void seek(int frame);  // clamped to the clip; the time snaps to the frame's start
  void step(int delta) { seek(frame_ + delta); }
  void first() { seek(0); }
  void last() { seek(frame_count_ - 1); }

  // Advances the clock by dt wall seconds times the speed while playing. At the end: wraps when
  // looping, else stops on the last frame. Returns true when the frame changed.
  bool advance(double dt_seconds);

 private:
  void update_frame_from_time();

  int frame_count_ = 0;
  double frame_time_ = 1.0 / 120.0;
  double time_ = 0.0;
  int frame_ = 0;
  bool playing_ = false;
  double speed_ = 1.0;
  bool loop_ = true;
};

}  // namespace keyscope::viewer
