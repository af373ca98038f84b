#pragma once
// The input every extraction method takes: a plain channel matrix plus the joint layout that
// says which columns belong to which joint. engine/ builds it from a BVH clip
// (keyscope::motion::to_motion_data); tests build it by hand. Nothing here knows about files.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace keyscope::base {

// One row per frame, one column per channel, in the file's channel order. Row-major so that a
// frame is contiguous: Eq. 1 and every per-frame distance walks one row at a time.
using ChannelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Sorted, unique, 0-based frame indices.
using KeySet = std::vector<int>;

enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

struct JointChannels {
  std::string name;
  int parent = -1;  // index into MotionData::joints; -1 for a root
  // Column of the X, Y and Z rotation channel (degrees), -1 where the joint lacks that channel.
  std::array<int, 3> rotation_column{-1, -1, -1};
  // Column of the X, Y and Z position channel (file units), -1 where absent.
  std::array<int, 3> position_column{-1, -1, -1};
  // The rotation axes in the order the CHANNELS line lists them; BVH composes
  // R = R(order[0]) * R(order[1]) * R(order[2]). Only the first rotation_count entries count.
  std::array<Axis, 3> rotation_order{Axis::Z, Axis::X, Axis::Y};
  int rotation_count = 0;

  bool has_rotation() const { return rotation_count > 0; }
};

struct MotionData {
  ChannelMatrix channels;              // frames x channels
  std::vector<JointChannels> joints;   // every joint in file (depth-first) order; no end sites
  double frame_time = 1.0 / 120.0;     // seconds

  int frame_count() const { return static_cast<int>(channels.rows()); }
  int channel_count() const { return static_cast<int>(channels.cols()); }
  // The columns holding rotation channels, in column order: what Eq. 7 sums over.
  std::vector<int> rotation_columns() const;
};

}  // namespace keyscope::base
