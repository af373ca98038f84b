#include "keyscope/motion/forward_kinematics.hpp"

#include <cmath>
#include <numbers>

namespace keyscope::motion {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// rotation = rotation * R(axis, degrees), done on the two columns R(axis) mixes: for axis k
// with a = k+1, b = k+2 (mod 3), R has c at (a,a) and (b,b), -s at (a,b) and s at (b,a).
void multiply_axis_rotation(Eigen::Matrix3d& rotation, extract::Axis axis, double degrees) {
  // Many channels of real clips hold exactly 0 (CMU: fingers, the spine's unused axes).
  if (degrees == 0.0) return;
  const double angle = degrees * kRadiansPerDegree;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const int a = (static_cast<int>(axis) + 1) % 3;
  const int b = (static_cast<int>(axis) + 2) % 3;
  const Eigen::Vector3d column_a = rotation.col(a);
  const Eigen::Vector3d column_b = rotation.col(b);
  rotation.col(a) = c * column_a + s * column_b;
  rotation.col(b) = c * column_b - s * column_a;
}

}  // namespace

Eigen::Matrix3d local_rotation(const Joint& joint, std::span<const double> frame_values) {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const ChannelType type = joint.channels[c];
    if (is_rotation(type))
      multiply_axis_rotation(rotation, channel_axis(type), frame_values[joint.first_column + c]);
  }
  return rotation;
}

Eigen::Vector3d local_translation(const Joint& joint, std::span<const double> frame_values) {
  Eigen::Vector3d translation = joint.offset;
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const ChannelType type = joint.channels[c];
    if (is_position(type))
      translation[static_cast<int>(channel_axis(type))] += frame_values[joint.first_column + c];
  }
  return translation;
}

namespace {

// World transforms of every point for one row of values; parents come before children.
void pose(const Clip& clip, std::span<const double> frame_values, std::vector<Eigen::Isometry3d>& world) {
  world.resize(clip.joints.size());
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const Joint& joint = clip.joints[i];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = local_rotation(joint, frame_values);
    local.translation() = local_translation(joint, frame_values);
    world[i] = joint.parent >= 0 ? world[joint.parent] * local : local;
  }
}

}  // namespace

std::vector<Eigen::Isometry3d> world_transforms(const Clip& clip, int frame) {
  std::vector<Eigen::Isometry3d> world;
  pose(clip, clip.frame(frame), world);
  return world;
}

std::vector<Eigen::Vector3d> world_positions(const Clip& clip, int frame) {
  const std::vector<Eigen::Isometry3d> world = world_transforms(clip, frame);
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(world.size());
  for (const Eigen::Isometry3d& transform : world) positions.push_back(transform.translation());
  return positions;
}

std::vector<Eigen::Vector3d> rest_positions(const Clip& clip) {
  const std::vector<double> zeros(static_cast<std::size_t>(clip.channel_count), 0.0);
  std::vector<Eigen::Isometry3d> world;
  pose(clip, zeros, world);
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(world.size());
  for (const Eigen::Isometry3d& transform : world) positions.push_back(transform.translation());
  return positions;
}

PositionMatrix world_positions_all_frames(const Clip& clip) {
  const auto points = static_cast<Eigen::Index>(clip.joints.size());
  PositionMatrix positions(clip.frame_count, 3 * points);
  std::vector<Eigen::Isometry3d> world;
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    pose(clip, clip.frame(frame), world);
    for (Eigen::Index p = 0; p < points; ++p)
      positions.block<1, 3>(frame, 3 * p) = world[static_cast<std::size_t>(p)].translation().transpose();
  }
  return positions;
}

}  // namespace keyscope::motion
