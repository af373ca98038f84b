#include "playback.hpp"

#include <algorithm>
#include <cmath>

namespace keyscope::viewer {

void Playback::reset(int frame_count, double frame_time) {
  frame_count_ = std::max(frame_count, 0);
  frame_time_ = frame_time > 0.0 && std::isfinite(frame_time) ? frame_time : 1.0 / 120.0;
  time_ = 0.0;
  frame_ = 0;
  playing_ = false;
}

void Playback::set_playing(bool playing) {
  // Pressing play on the last frame of a non-looping clip starts over, as players do.
  if (playing && !loop_ && frame_count_ > 0 && frame_ == frame_count_ - 1) seek(0);
  playing_ = playing && frame_count_ > 1;
}

void Playback::set_speed(double speed) {
  if (!std::isfinite(speed)) return;
  speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
}

void Playback::seek(int frame) {
  frame_ = frame_count_ > 0 ? std::clamp(frame, 0, frame_count_ - 1) : 0;
  time_ = frame_ * frame_time_;
}

bool Playback::advance(double dt_seconds) {
  if (!playing_ || frame_count_ <= 1 || !(dt_seconds > 0.0)) return false;
  const int before = frame_;
  const double duration = frame_count_ * frame_time_;
  time_ += dt_seconds * speed_;
  if (time_ >= duration) {
    if (loop_) {
      time_ = std::fmod(time_, duration);
    } else {
      time_ = (frame_count_ - 1) * frame_time_;
      playing_ = false;
    }
  }
  update_frame_from_time();
  return frame_ != before;
}

void Playback::update_frame_from_time() {
  // A small epsilon so that a time computed as frame * frame_time lands on that frame.
  const int frame = static_cast<int>(std::floor(time_ / frame_time_ + 1e-9));
  frame_ = std::clamp(frame, 0, frame_count_ - 1);
}

}  // namespace keyscope::viewer
