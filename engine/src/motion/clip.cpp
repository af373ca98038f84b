#include "keyscope/motion/clip.hpp"

#include <array>

namespace keyscope::motion {

std::string_view channel_type_name(ChannelType type) {
  static constexpr std::array<std::string_view, 6> kNames{
      "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<std::size_t>(type)];
}

bool is_rotation(ChannelType type) { return static_cast<int>(type) >= 3; }
bool is_position(ChannelType type) { return static_cast<int>(type) < 3; }

base::Axis channel_axis(ChannelType type) {
  return static_cast<base::Axis>(static_cast<int>(type) % 3);
}

std::string_view to_string(PositionChannels reading) {
  return reading == PositionChannels::Add ? "add" : "replace";
}

bool parse_position_channels(std::string_view text, PositionChannels& out) {
  if (text == "replace") {
    out = PositionChannels::Replace;
    return true;
  }
  if (text == "add") {
    out = PositionChannels::Add;
    return true;
  }
  return false;
}

int Clip::joint_count() const {
  int count = 0;
  for (const Joint& joint : joints) count += joint.is_end_site ? 0 : 1;
  return count;
}

int Clip::end_site_count() const { return static_cast<int>(joints.size()) - joint_count(); }

std::vector<int> Clip::roots() const {
  std::vector<int> result;
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent < 0) result.push_back(static_cast<int>(i));
  return result;
}

std::vector<int> Clip::children(int joint_index) const {
  std::vector<int> result;
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].parent == joint_index) result.push_back(static_cast<int>(i));
  return result;
}

int Clip::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (!joints[i].is_end_site && joints[i].name == name) return static_cast<int>(i);
  return -1;
}

int Clip::joint_of_column(int column) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& joint = joints[i];
    if (column >= joint.first_column &&
        column < joint.first_column + static_cast<int>(joint.channels.size()))
      return static_cast<int>(i);
  }
  return -1;
}

std::string Clip::column_label(int column) const {
  const int owner = joint_of_column(column);
  if (owner < 0) return "column " + std::to_string(column);
  const Joint& joint = joints[owner];
  std::string label = joint.name;
  label += '.';
  label += channel_type_name(joint.channels[column - joint.first_column]);
  return label;
}

base::MotionData to_motion_data(const Clip& clip) {
  base::MotionData data;
  data.channels = clip.motion();
  data.frame_time = clip.frame_time;
  // End sites are leaves, so a ROOT/JOINT's parent is never an end site; re-index parents to
  // the list without end sites.
  std::vector<int> index_without_end_sites(clip.joints.size(), -1);
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const Joint& joint = clip.joints[i];
    if (joint.is_end_site) continue;
    base::JointChannels channels;
    channels.name = joint.name;
    channels.parent = joint.parent >= 0 ? index_without_end_sites[joint.parent] : -1;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const ChannelType type = joint.channels[c];
      const int column = joint.first_column + static_cast<int>(c);
      const auto axis = static_cast<std::size_t>(channel_axis(type));
      if (is_rotation(type)) {
        channels.rotation_column[axis] = column;
        channels.rotation_order[static_cast<std::size_t>(channels.rotation_count)] = channel_axis(type);
        ++channels.rotation_count;
      } else {
        channels.position_column[axis] = column;
      }
    }
    index_without_end_sites[i] = static_cast<int>(data.joints.size());
    data.joints.push_back(std::move(channels));
  }
  return data;
}

}  // namespace keyscope::motion
