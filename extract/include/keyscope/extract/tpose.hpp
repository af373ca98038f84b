#pragma once
// The T-pose frame that the cgspeed conversion of the CMU database puts before the motion. One
// implementation on plain matrices: the extraction (`--tpose auto`, Settings::skip_leading_frames)
// and the motion layer's clip analysis (`keyscope info`) both ask it.

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/words.hpp"

namespace keyscope::extract {

// True when frame 0 of `channels` (frames x channels) looks like that hand-made T-pose: at least 3
// frames; every rotation value of frame 0 finite and a whole number of degrees, at least half of
// them 0; and the step from frame 0 to frame 1 more than twice any later step between
// neighbouring frames. A step is the mean change over the rotation channels, each taken modulo
// 360 (so that an Euler angle wrapping from 179 to -179 counts as 2 degrees), without the largest
// tenth of the changes: the T-pose step moves the whole body, while a later marker glitch or a
// fast kick moves one limb and must not hide it. The test uses the data alone, not Eq. 1's
// weights: whether frame 0 is a T-pose does not depend on them.
bool first_frame_is_tpose(const Eigen::Ref<const base::ChannelMatrix>& channels,
                          const std::vector<int>& rotation_columns);

// 1 when first_frame_is_tpose holds for the clip's rotation channels, else 0: the value for
// Settings::skip_leading_frames under `--tpose auto`.
int leading_tpose_frames(const base::MotionData& motion);

// What becomes of frame 0 (`--tpose`), as Settings::skip_leading_frames.
enum class LeadingTPose {
  Auto,  // left out of the clustering when first_frame_is_tpose holds (default)
  Keep,  // clustered like every other frame
  Skip,  // left out whatever it is, in a clip of more than one frame
};
template <> std::span<const std::string_view> words<LeadingTPose>();  // words.hpp
std::string_view to_string(LeadingTPose v);

// Settings::skip_leading_frames for the clip under `handling`.
int leading_frames_to_skip(const base::MotionData& motion, LeadingTPose handling);

}  // namespace keyscope::extract
