#pragma once
// The key-frame library's checks on a whole motion::Clip, the reader's type: the T-pose frame,
// the Euler filter in place and marker glitches. They live here, not in engine/motion, so that
// the motion model does not depend on the key-frame library.

#include <vector>

#include "keyscope/base/angle_continuity.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/motion/clip.hpp"

namespace keyscope::analysis {

// True when frame 0 looks like the cgspeed conversion's added T-pose: extract::first_frame_is_tpose
// (the one implementation, also behind `--tpose auto`) on the clip's rotation channels. The
// reader keeps the frame (the paper's frame counts include it); callers may skip it.
bool first_frame_is_tpose(const motion::Clip& clip);

// The Euler filter (extract::make_angles_continuous) on the clip's own values, in place: every
// joint's triples continuous in time, the poses the same. The commands and the viewer run it
// right after reading a clip (apply_reading), so that interpolation, Eq. 7, every method,
// `reduce` and the viewer see continuous angles; the report says how many wraps and flips it
// removed, and is kept in clip.angle_filter.
base::AngleContinuity make_angles_continuous(motion::Clip& clip);

// Marker glitches of the clip (extract::find_glitches); Glitch::joint indexes the clip's ROOTs and
// JOINTs without end sites: motion::joint_index_of_motion_joint maps it to Clip::joints.
std::vector<extract::Glitch> find_glitches(const motion::Clip& clip);

}  // namespace keyscope::analysis
