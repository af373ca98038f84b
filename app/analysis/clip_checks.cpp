#include "clip_checks.hpp"

#include "keyscope/extract/continuous.hpp"
#include "keyscope/extract/tpose.hpp"

namespace keyscope::analysis {

bool first_frame_is_tpose(const motion::Clip& clip) {
  std::vector<int> rotation_columns;
  for (const motion::Joint& joint : clip.joints)
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (motion::is_rotation(joint.channels[c])) rotation_columns.push_back(joint.first_column + static_cast<int>(c));
  return extract::first_frame_is_tpose(clip.motion(), rotation_columns);
}

base::AngleContinuity make_angles_continuous(motion::Clip& clip) {
  // The joint layout without copying the channels: to_motion_data of a clip with no frames.
  motion::Clip layout;
  layout.joints = clip.joints;
  layout.channel_count = clip.channel_count;
  const base::MotionData motion = motion::to_motion_data(layout);
  Eigen::Map<base::ChannelMatrix> values(clip.values.data(), clip.frame_count, clip.channel_count);
  clip.angle_filter = extract::make_angles_continuous(values, motion.joints);
  return *clip.angle_filter;
}

std::vector<extract::Glitch> find_glitches(const motion::Clip& clip) {
  return extract::find_glitches(motion::to_motion_data(clip));
}

}  // namespace keyscope::analysis
