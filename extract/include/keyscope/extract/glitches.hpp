#pragma once
// Marker glitches: a joint's rotation that jumps away and comes back within a few frames, far
// faster than the joint moves anywhere else in the clip (a thumb turning 164 degrees in one frame
// and back two frames later). They are not motion: Eq. 2 must not take its threshold from their
// steps (the pipeline leaves them out, Settings::steps_left_out_of_eq2), and users want to see
// them (`keyscope info`, the viewer's timeline).

#include <vector>

#include "keyscope/extract/motion_data.hpp"

namespace keyscope::extract {

// The rule, with its numbers. Rotations are compared as rotations (quaternions of the joint's
// channels), not as Euler numbers, so a wrap, a flip or gimbal lock is never a glitch.
struct GlitchRule {
  int max_frames = 3;             // at most this many frames off the track
  double min_degrees = 30.0;      // every glitch frame at least this far from the frame before
  double return_fraction = 0.25;  // the frame after is back within this fraction of that angle
  // The step into the glitch and the step out of it each at least this many times the joint's
  // 95th-percentile step over the clip (its ordinary fast motion) ...
  double speed_factor = 4.0;
  // ... and each at least this fraction of the glitch's angle: the jump is abrupt both ways, not
  // a fast swing that happens to return (a kick's frames step evenly).
  double abrupt_fraction = 0.5;
};

struct Glitch {
  int joint = 0;             // MotionData::joints index
  int first_frame = 0;       // the first frame off the track
  int frames = 1;            // 1 .. GlitchRule::max_frames
  double size_degrees = 0.0; // the largest angle of a glitch frame from the frame before it
};

// Every glitch of every joint with rotation channels, by joint then frame. O(frames x joints).
// A frame with a non-finite angle of the joint is never part of a glitch.
std::vector<Glitch> find_glitches(const MotionData& motion, const GlitchRule& rule = {});

// The Dif indices (0-based: step i is frame i -> i + 1) that touch a glitch: from the frame
// before it into it, inside it, and out of it to the frame after. Sorted, unique.
std::vector<int> glitch_steps(const std::vector<Glitch>& glitches, int frame_count);

}  // namespace keyscope::extract
