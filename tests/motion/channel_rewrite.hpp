#pragma once
// Clips rewritten with other CHANNELS lines that describe the same motion, for the tests of the
// motion model (tests/motion) and the renderer (tests/render): every joint's rotation in another
// Euler order, or position channels on every joint holding its OFFSET. Each is written by the
// project's writer and read back, so the reader sees real BVH text.
#include <Eigen/Geometry>

#include <array>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"
#include "keyscope/motion/clip.hpp"

namespace keyscope::motion::testing {

// `clip` with each joint's channels replaced: channels_of(joint index, joint) gives the new list,
// value_of(joint index, joint, frame, new channel) its value. Columns renumbered in file order.
template <typename ChannelsOf, typename ValueOf>
Clip with_channels(const Clip& clip, ChannelsOf channels_of, ValueOf value_of) {
  Clip out = clip;
  out.channel_count = 0;
  for (std::size_t j = 0; j < out.joints.size(); ++j) {
    Joint& joint = out.joints[j];
    if (joint.is_end_site) continue;
    joint.channels = channels_of(j, clip.joints[j]);
    joint.first_column = out.channel_count;
    out.channel_count += static_cast<int>(joint.channels.size());
  }
  out.values.assign(static_cast<std::size_t>(out.frame_count) * static_cast<std::size_t>(out.channel_count), 0.0);
  for (int f = 0; f < out.frame_count; ++f)
    for (std::size_t j = 0; j < out.joints.size(); ++j) {
      const Joint& joint = out.joints[j];
      for (std::size_t c = 0; c < joint.channels.size(); ++c)
        out.frame(f)[static_cast<std::size_t>(joint.first_column) + c] = value_of(j, clip.joints[j], f, joint.channels[c]);
    }
  return out;
}

// What the writer makes of `clip`, read back (the test fails on a reader error).
inline Clip written_and_read_back(const Clip& clip) {
  BvhReadResult read = read_bvh(write_bvh(clip), clip.source_name + " (rewritten)");
  if (!read.ok()) throw std::runtime_error(read.error->to_string("error"));
  return std::move(*read.clip);
}

inline Eigen::Matrix3d axis_rotation(base::Axis axis, double degrees) {
  return Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::Unit(static_cast<int>(axis)))
      .toRotationMatrix();
}

// Each joint's rotation (three rotation channels, any order) as the Euler angles of `order`
// ("XYZ", "YXZ", ...: the CHANNELS order, R = R(order[0]) R(order[1]) R(order[2])): the same
// rotation matrix, up to rounding. Position channels come first, as they were.
inline Clip with_rotation_order(const Clip& clip, std::string_view order) {
  const auto axis_of = [](char letter) { return static_cast<base::Axis>(letter - 'X'); };
  const std::array<base::Axis, 3> axes{axis_of(order[0]), axis_of(order[1]), axis_of(order[2])};
  const auto channels_of = [&](std::size_t, const Joint& joint) {
    std::vector<ChannelType> channels;
    int rotations = 0;
    for (const ChannelType type : joint.channels) {
      if (is_position(type)) channels.push_back(type);
      rotations += is_rotation(type) ? 1 : 0;
    }
    if (rotations != 3) throw std::invalid_argument(joint.name + ": not three rotation channels");
    for (const base::Axis axis : axes) channels.push_back(static_cast<ChannelType>(3 + static_cast<int>(axis)));
    return channels;
  };
  // The new angles of one joint at one frame, from its rotation matrix (Eigen: R = R(a0) R(a1) R(a2)).
  const auto angles_of = [&](const Joint& joint, int frame) {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (is_rotation(joint.channels[c]))
        rotation *= axis_rotation(channel_axis(joint.channels[c]), clip.value(frame, joint.first_column + static_cast<int>(c)));
    const Eigen::Vector3d radians = rotation.eulerAngles(static_cast<Eigen::Index>(axes[0]), static_cast<Eigen::Index>(axes[1]),
                                                         static_cast<Eigen::Index>(axes[2]));
    return Eigen::Vector3d(radians * (180.0 / std::numbers::pi));
  };
  const auto value_of = [&](std::size_t, const Joint& joint, int frame, ChannelType type) {
    if (is_position(type)) {
      for (std::size_t c = 0; c < joint.channels.size(); ++c)
        if (joint.channels[c] == type) return clip.value(frame, joint.first_column + static_cast<int>(c));
    }
    const Eigen::Vector3d angles = angles_of(joint, frame);
    for (int k = 0; k < 3; ++k)
      if (axes[static_cast<std::size_t>(k)] == channel_axis(type)) return angles[k];
    return 0.0;
  };
  return written_and_read_back(with_channels(clip, channels_of, value_of));
}

// Xposition Yposition Zposition on every joint, each frame holding the joint's OFFSET (as the
// Bandai Namco and Mixamo-style exporters write them), then the joint's own channels; a joint
// that has position channels already (the CMU root) keeps its channels and values.
inline Clip with_position_channels_everywhere(const Clip& clip) {
  const auto has_position = [](const Joint& joint) {
    for (const ChannelType type : joint.channels)
      if (is_position(type)) return true;
    return false;
  };
  const auto channels_of = [&](std::size_t, const Joint& joint) {
    if (has_position(joint)) return joint.channels;
    std::vector<ChannelType> channels{ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    channels.insert(channels.end(), joint.channels.begin(), joint.channels.end());
    return channels;
  };
  const auto value_of = [&](std::size_t, const Joint& joint, int frame, ChannelType type) {
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (joint.channels[c] == type) return clip.value(frame, joint.first_column + static_cast<int>(c));
    return joint.offset[static_cast<int>(channel_axis(type))];  // a new position channel
  };
  return written_and_read_back(with_channels(clip, channels_of, value_of));
}

}  // namespace keyscope::motion::testing
