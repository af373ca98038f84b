#pragma once
// Marker glitches: a joint's rotation that jumps away and comes back within a few frames, far
// faster than the joint moves anywhere else in the clip (a thumb turning 164 degrees in one frame
// and back two frames later). They are not motion: Eq. 2 must not take its threshold from their
// steps, and nothing else of the pipeline should follow them either (it bridges them,
// Settings::bridged_glitches); users want to see them (`keyscope info`, the viewer's timeline).

#include <span>
#include <string_view>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/words.hpp"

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
std::vector<Glitch> find_glitches(const base::MotionData& motion, const GlitchRule& rule = {});

// Each glitch's frames of its joint's rotation channels replaced by the straight line from the
// frame before it to the frame after it (channels continuous in time, as the Euler filter makes
// them): what the joint would have done without the marker error. Glitches out of range of
// `channels` are ignored.
void bridge_glitches(base::ChannelMatrix& channels, const std::vector<base::JointChannels>& joints,
                     const std::vector<Glitch>& glitches);

// What becomes of a clip's glitches (`--glitches`), as Settings::bridged_glitches.
enum class GlitchHandling {
  Auto,  // bridged: Eq. 1 sees the straight line over them, so they do not decide Eq. 2 (default)
  Keep,  // the frames as the file has them
};
template <> std::span<const std::string_view> words<GlitchHandling>();  // words.hpp
std::string_view to_string(GlitchHandling v);

}  // namespace keyscope::extract
