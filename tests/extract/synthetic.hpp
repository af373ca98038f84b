#pragma once
// Synthetic clips with known answers for the extraction tests and the benchmark.

#include <array>
#include <cmath>
#include <vector>

#include "keyscope/base/motion_data.hpp"

namespace keyscope::extract::synthetic {

// A chain skeleton: joint 0 is the root with X/Y/Z position (columns 0-2) and Z X Y rotation
// (columns 3-5); each further joint j has Z X Y rotation at columns 3j+3 .. 3j+5 and parent j-1.
inline base::MotionData chain_skeleton(int joints, int frames, double frame_time = 1.0 / 120.0) {
  base::MotionData motion;
  motion.frame_time = frame_time;
  motion.channels = base::ChannelMatrix::Zero(frames, 3 + 3 * joints);
  for (int j = 0; j < joints; ++j) {
    base::JointChannels joint;
    joint.name = "joint" + std::to_string(j);
    joint.parent = j - 1;
    if (j == 0) joint.position_column = {0, 1, 2};
    const int z_column = 3 + 3 * j;
    // Channel order Z X Y: Z at z_column, X at z_column + 1, Y at z_column + 2.
    joint.rotation_column = {z_column + 1, z_column + 2, z_column};
    joint.rotation_order = {base::Axis::Z, base::Axis::X, base::Axis::Y};
    joint.rotation_count = 3;
    motion.joints.push_back(joint);
  }
  return motion;
}

// One joint with three rotation channels in ZXY order (columns 0, 1, 2 = Z, X, Y as listed).
inline base::MotionData one_joint(int frames, int rotation_count = 3) {
  base::MotionData motion;
  motion.channels = base::ChannelMatrix::Zero(frames, rotation_count);
  base::JointChannels joint;
  joint.name = "joint";
  const std::array<base::Axis, 3> zxy{base::Axis::Z, base::Axis::X, base::Axis::Y};
  for (int k = 0; k < rotation_count; ++k) {
    joint.rotation_order[static_cast<std::size_t>(k)] = zxy[static_cast<std::size_t>(k)];
    joint.rotation_column[static_cast<std::size_t>(zxy[static_cast<std::size_t>(k)])] = k;
  }
  joint.rotation_count = rotation_count;
  motion.joints.push_back(joint);
  return motion;
}

// Pose p (0-based) of the pose clip: every rotation channel at a distinct, well separated angle.
inline double pose_angle(int pose, int channel) {
  return 40.0 * std::sin(1.3 * pose + 0.7 * channel) + 25.0 * pose * ((channel % 3) - 1);
}

struct PoseClip {
  base::MotionData motion;
  std::vector<std::pair<int, int>> holds;  // [first, last] frames of each held pose
};

// M distinct poses, each held `hold` frames, with smooth (cosine-eased) transitions of
// `transition` frames between them. The root also walks forward steadily.
inline PoseClip pose_clip(int poses, int hold, int transition, int joints = 4) {
  const int frames = poses * hold + (poses - 1) * transition;
  PoseClip clip{chain_skeleton(joints, frames), {}};
  base::ChannelMatrix& c = clip.motion.channels;
  int f = 0;
  for (int p = 0; p < poses; ++p) {
    clip.holds.emplace_back(f, f + hold - 1);
    for (int h = 0; h < hold; ++h, ++f)
      for (int k = 3; k < c.cols(); ++k) c(f, k) = pose_angle(p, k);
    if (p + 1 == poses) break;
    for (int t = 1; t <= transition; ++t, ++f) {
      const double s = 0.5 - 0.5 * std::cos(3.14159265358979 * t / (transition + 1));
      for (int k = 3; k < c.cols(); ++k) c(f, k) = (1 - s) * pose_angle(p, k) + s * pose_angle(p + 1, k);
    }
  }
  for (int g = 0; g < frames; ++g) c(g, 2) = 0.5 * g;
  return clip;
}

// A long irregular clip for the benchmark: sums of incommensurate sines per channel.
inline base::MotionData wavy_clip(int frames, int joints = 31) {
  base::MotionData motion = chain_skeleton(joints, frames);
  base::ChannelMatrix& c = motion.channels;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 120.0;
    for (int k = 0; k < c.cols(); ++k)
      c(f, k) = 30.0 * std::sin(t * (0.7 + 0.13 * k) + k) + 12.0 * std::sin(t * (2.9 + 0.07 * k)) +
                5.0 * std::sin(t * (7.1 + 0.05 * k) + 2.0 * k);
  }
  return motion;
}

}  // namespace keyscope::extract::synthetic
