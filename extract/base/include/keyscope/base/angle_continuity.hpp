#pragma once
// What the Euler filter (extract::make_angles_continuous, continuous.hpp) removed from a clip's
// angles: a plain record, here so that a clip (motion::Clip::angle_filter) can keep it without
// the motion model knowing the filter.

namespace keyscope::base {

struct AngleContinuity {
  // (frame, channel) pairs where the channel's value jumped by whole turns from the previous
  // frame (a +-360 wrap), flips aside.
  long long wraps = 0;
  // (frame, joint) pairs where a three-channel joint's triple switched between the two forms
  // of its rotation from the previous frame.
  long long flips = 0;
  long long changed_values = 0;  // channel values the filter rewrote (0: the file was continuous)
};

}  // namespace keyscope::base
