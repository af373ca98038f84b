#pragma once
// The motion model: a skeleton (joints and end sites in file order) plus a frames x channels
// matrix of channel values, exactly as a BVH file holds them. Everything else in engine/ and
// app/ (forward kinematics, the writer, `keyscope info`, the viewer) works on a Clip.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "keyscope/base/angle_continuity.hpp"
#include "keyscope/base/motion_data.hpp"

namespace keyscope::motion {

// The six BVH channels. Rotations are in degrees, positions in the file's length unit.
enum class ChannelType : std::uint8_t {
  Xposition = 0,
  Yposition = 1,
  Zposition = 2,
  Xrotation = 3,
  Yrotation = 4,
  Zrotation = 5,
};

// "Xposition", "Zrotation", ... as BVH spells them.
std::string_view channel_type_name(ChannelType type);
bool is_rotation(ChannelType type);
bool is_position(ChannelType type);
// X, Y or Z.
base::Axis channel_axis(ChannelType type);

// How a joint's position channels combine with its OFFSET (docs/motion-model.md). Files differ:
// - Replace (the default, and Blender's reading): a position channel is the joint's whole
//   translation from its parent along its axis and stands in for that component of OFFSET, so a
//   file whose every joint has position channels holding its OFFSET at rest (Bandai Namco,
//   Mixamo-style exports) keeps its bone lengths.
// - Add: a position channel is a displacement added to OFFSET (the older reading; the same as
//   Replace when OFFSET is 0 on the channel's axis, as for the CMU roots).
enum class PositionChannels : std::uint8_t { Replace, Add };

std::string_view to_string(PositionChannels reading);  // "replace", "add"
// "replace" or "add" into `out`; false (out unchanged) for anything else.
bool parse_position_channels(std::string_view text, PositionChannels& out);

struct Joint {
  // As written in the file (ROOT/JOINT name, or the optional name after "End Site", which is
  // empty when the file gives none). May hold spaces, dots, colons, non-ASCII bytes.
  std::string name;
  // Index into Clip::joints of the parent; -1 for a ROOT. Always smaller than the joint's own
  // index (file order is depth-first).
  int parent = -1;
  bool is_end_site = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  // In the order of the CHANNELS line; 0 to 6 entries, no type twice. Empty for an end site.
  std::vector<ChannelType> channels;
  // Column in the motion matrix of channels[0]; a joint's channels are consecutive columns.
  int first_column = 0;
  // 1-based line of the ROOT/JOINT/End Site keyword in the source (0 for a hand-built clip).
  int source_line = 0;
};

struct Clip {
  // The file name (or any label) messages use.
  std::string source_name;
  // Every ROOT, JOINT and End Site in file (depth-first) order. A file with several ROOTs holds
  // several joints with parent -1 (docs/bvh-reader.md, "Decisions").
  std::vector<Joint> joints;
  double frame_time = 1.0 / 120.0;  // seconds per frame (the file's "Frame Time:")
  // How forward kinematics reads the position channels of every joint. Not in the file: the
  // reader leaves the default, the caller (`--position-channels`) may change it.
  PositionChannels position_channels = PositionChannels::Replace;
  int channel_count = 0;            // columns: the sum of every joint's channel count
  int frame_count = 0;              // rows read: the header's Frames: (rows past it are ignored)
  // frame_count x channel_count values, row-major (one frame is contiguous).
  std::vector<double> values;
  // What the Euler filter removed when it ran on these values (motion::make_angles_continuous,
  // which the commands and the viewer run right after reading); empty when it has not run.
  std::optional<base::AngleContinuity> angle_filter;

  std::span<const double> frame(int frame_index) const {
    return {values.data() + static_cast<std::size_t>(frame_index) * channel_count,
            static_cast<std::size_t>(channel_count)};
  }
  std::span<double> frame(int frame_index) {
    return {values.data() + static_cast<std::size_t>(frame_index) * channel_count,
            static_cast<std::size_t>(channel_count)};
  }
  double value(int frame_index, int column) const {
    return values[static_cast<std::size_t>(frame_index) * channel_count + column];
  }
  // The values as a frames x channels matrix view (no copy).
  Eigen::Map<const base::ChannelMatrix> motion() const {
    return {values.data(), frame_count, channel_count};
  }

  double fps() const { return frame_time > 0 ? 1.0 / frame_time : 0.0; }
  // Playback length: frame_count * frame_time.
  double duration() const { return frame_count * frame_time; }

  int joint_count() const;     // ROOTs and JOINTs, end sites excluded
  int end_site_count() const;  // End Sites
  std::vector<int> roots() const;
  std::vector<int> children(int joint_index) const;
  // Index of the first ROOT/JOINT named `name` (end sites are not searched); -1 if none.
  int find_joint(std::string_view name) const;
  // The joint owning motion column `column`, or -1 when out of range.
  int joint_of_column(int column) const;
  // "LeftForeArm.Zrotation": how messages and tables name a column.
  std::string column_label(int column) const;
};

// The extraction input (keyscope::base::MotionData) for a clip: the channel matrix copied,
// one JointChannels per ROOT/JOINT (end sites excluded, parents re-indexed to that list), with
// rotation_column/position_column/rotation_order/rotation_count filled from the channels.
base::MotionData to_motion_data(const Clip& clip);

}  // namespace keyscope::motion
