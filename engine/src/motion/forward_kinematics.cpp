#include "keyscope/motion/forward_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace keyscope::motion {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// rotation = rotation * R(axis, degrees), done on the two columns R(axis) mixes: for axis k
// with a = k+1, b = k+2 (mod 3), R has c at (a,a) and (b,b), -s at (a,b) and s at (b,a).
void multiply_axis_rotation(Eigen::Matrix3d& rotation, base::Axis axis, double degrees) {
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

Eigen::Vector3d kept_offset(const Joint& joint, PositionChannels reading) {
  Eigen::Vector3d offset = joint.offset;
  if (reading == PositionChannels::Replace)
    for (const ChannelType type : joint.channels)
      if (is_position(type)) offset[static_cast<int>(channel_axis(type))] = 0.0;
  return offset;
}

Eigen::Vector3d local_translation(const Joint& joint, std::span<const double> frame_values, PositionChannels reading) {
  Eigen::Vector3d translation = kept_offset(joint, reading);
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
    local.translation() = local_translation(joint, frame_values, clip.position_channels);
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
  // No rotation anywhere: each point is its parent's plus its OFFSET (parents come first).
  std::vector<Eigen::Vector3d> positions(clip.joints.size());
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const Joint& joint = clip.joints[i];
    positions[i] = joint.parent >= 0 ? Eigen::Vector3d(positions[static_cast<std::size_t>(joint.parent)] + joint.offset)
                                     : joint.offset;
  }
  return positions;
}

namespace {

// What world_positions_all_frames needs of a joint, looked up once instead of per frame.
struct JointPlan {
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // kept_offset under the clip's reading
  std::vector<std::pair<base::Axis, int>> rotations;  // (axis, column), CHANNELS order
  std::vector<std::pair<int, int>> positions;            // (axis index, column)
  bool has_children = false;
};

std::vector<JointPlan> plan_joints(const Clip& clip) {
  std::vector<JointPlan> plan(clip.joints.size());
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const Joint& joint = clip.joints[i];
    JointPlan& p = plan[i];
    p.parent = joint.parent;
    p.offset = kept_offset(joint, clip.position_channels);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const ChannelType type = joint.channels[c];
      const int column = joint.first_column + static_cast<int>(c);
      if (is_rotation(type)) p.rotations.emplace_back(channel_axis(type), column);
      if (is_position(type)) p.positions.emplace_back(static_cast<int>(channel_axis(type)), column);
    }
    if (joint.parent >= 0) plan[static_cast<std::size_t>(joint.parent)].has_children = true;
  }
  return plan;
}

// Frames rows[begin .. end) (or frames begin .. end when rows is null) of `all_values` (frames
// of `stride` channels each, row-major) into the same rows of `positions`: the same products as
// pose() (local rotation, then the parent's rotation times the local translation plus the
// parent's translation), without the 4x4 transforms, and a childless point's rotation is not
// formed (nothing uses it).
void positions_of_rows(const std::vector<JointPlan>& plan, const double* all_values, std::size_t stride,
                       const int* rows, std::size_t begin, std::size_t end, PositionMatrix& positions) {
  const std::size_t points = plan.size();
  std::vector<Eigen::Matrix3d> rotation(points);
  std::vector<Eigen::Vector3d> translation(points);
  for (std::size_t r = begin; r < end; ++r) {
    const Eigen::Index frame = rows != nullptr ? rows[r] : static_cast<Eigen::Index>(r);
    const double* values = all_values + static_cast<std::size_t>(frame) * stride;
    for (std::size_t i = 0; i < points; ++i) {
      const JointPlan& joint = plan[i];
      Eigen::Vector3d local = joint.offset;
      for (const auto& [axis, column] : joint.positions) local[axis] += values[column];
      if (joint.parent < 0) {
        translation[i] = local;
      } else {
        const auto parent = static_cast<std::size_t>(joint.parent);
        translation[i] = rotation[parent] * local + translation[parent];
      }
      if (joint.has_children) {
        Eigen::Matrix3d local_rotation = Eigen::Matrix3d::Identity();
        for (const auto& [axis, column] : joint.rotations) multiply_axis_rotation(local_rotation, axis, values[column]);
        rotation[i] = joint.parent < 0 ? local_rotation
                                       : Eigen::Matrix3d(rotation[static_cast<std::size_t>(joint.parent)] * local_rotation);
      }
      positions.block<1, 3>(frame, 3 * static_cast<Eigen::Index>(i)) = translation[i].transpose();
    }
  }
}

void positions_of_frames(const Clip& clip, const std::vector<JointPlan>& plan, int first, int last,
                         PositionMatrix& positions) {
  positions_of_rows(plan, clip.values.data(), static_cast<std::size_t>(clip.channel_count), nullptr,
                    static_cast<std::size_t>(first), static_cast<std::size_t>(last), positions);
}

}  // namespace

PositionMatrix world_positions_all_frames(const Clip& clip, int threads) {
  const auto points = static_cast<Eigen::Index>(clip.joints.size());
  PositionMatrix positions(clip.frame_count, 3 * points);
  const std::vector<JointPlan> plan = plan_joints(clip);
  // Frames are independent: contiguous blocks, one per thread, each writing its own rows. The
  // numbers do not depend on the split.
  const int blocks = std::clamp(threads, 1, std::max(clip.frame_count / 256, 1));
  std::vector<std::thread> workers;
  for (int b = 1; b < blocks; ++b)
    workers.emplace_back(positions_of_frames, std::cref(clip), std::cref(plan),
                         static_cast<int>(static_cast<long long>(clip.frame_count) * b / blocks),
                         static_cast<int>(static_cast<long long>(clip.frame_count) * (b + 1) / blocks),
                         std::ref(positions));
  positions_of_frames(clip, plan, 0, static_cast<int>(clip.frame_count / blocks), positions);
  for (std::thread& worker : workers) worker.join();
  return positions;
}

void world_positions_of_frames(const Clip& skeleton, const base::ChannelMatrix& values, std::span<const int> frames,
                               PositionMatrix& positions, base::WorkerPool* workers) {
  const auto points = static_cast<Eigen::Index>(skeleton.joints.size());
  if (values.cols() != skeleton.channel_count)
    throw std::invalid_argument("world_positions_of_frames: " + std::to_string(values.cols()) +
                                " channel columns for a skeleton of " + std::to_string(skeleton.channel_count));
  if (positions.rows() != values.rows() || positions.cols() != 3 * points)
    throw std::invalid_argument("world_positions_of_frames: the positions matrix is not frames x (3 * points)");
  for (const int frame : frames)
    if (frame < 0 || frame >= values.rows())
      throw std::invalid_argument("world_positions_of_frames: frame " + std::to_string(frame) + " out of range");
  const std::vector<JointPlan> plan = plan_joints(skeleton);
  // Each frame's row is its own: chunks of frames on any thread give the same numbers.
  base::for_each_block(workers, frames.size(), 64, [&](std::size_t begin, std::size_t end) {
    positions_of_rows(plan, values.data(), static_cast<std::size_t>(values.cols()), frames.data(), begin, end,
                      positions);
  });
}

namespace {

// What linear_reconstruction_positions needs of the skeleton, flat: per point its parent, kept
// offset (plan_joints') and ranges into the rotation and position channel lists; per rotation channel its column and
// the two columns of the rotation matrix it mixes (for axis k: k + 1 and k + 2, mod 3).
struct SegmentPlan {
  struct Point {
    int parent = -1;
    std::array<double, 3> offset{};
    int rotations_begin = 0, rotations_end = 0;
    int positions_begin = 0, positions_end = 0;
    bool has_children = false;
  };
  struct Rotation {
    int column, a, b;
  };
  struct Position {
    int axis, column;
  };
  std::vector<Point> points;
  std::vector<Rotation> rotations;  // only those of points with children (the others' are unused)
  std::vector<Position> positions;
};

SegmentPlan plan_segments(const std::vector<JointPlan>& plan) {
  SegmentPlan flat;
  for (const JointPlan& joint : plan) {
    SegmentPlan::Point point;
    point.parent = joint.parent;
    point.offset = {joint.offset.x(), joint.offset.y(), joint.offset.z()};
    point.has_children = joint.has_children;
    point.rotations_begin = static_cast<int>(flat.rotations.size());
    if (joint.has_children)
      for (const auto& [axis, column] : joint.rotations)
        flat.rotations.push_back({column, (static_cast<int>(axis) + 1) % 3, (static_cast<int>(axis) + 2) % 3});
    point.rotations_end = static_cast<int>(flat.rotations.size());
    point.positions_begin = static_cast<int>(flat.positions.size());
    for (const auto& [axis, column] : joint.positions) flat.positions.push_back({axis, column});
    point.positions_end = static_cast<int>(flat.positions.size());
    flat.points.push_back(point);
  }
  return flat;
}

// Frames are taken two at a time, one in each lane of a vector of two doubles (GCC/Clang vector
// extension; SSE2 on x86-64, which every x86-64 has): every product below is the same for each
// frame, so a pair costs the instructions of one. Each lane's arithmetic is the scalar IEEE one.
constexpr int kLanes = 2;
static_assert(kTrigReseed % kLanes == 0, "a reseed falls on the first lane of a block");
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));

Lanes broadcast(double value) { return Lanes{value, value}; }

// One rotation channel inside a segment: the cosine and sine at each lane's frame and of the step
// of kLanes frames (angle-addition recurrence), or `zero` when the channel is 0 at both keys (0
// all along: no rotation, as multiply_axis_rotation skips exact zeros).
struct ChannelTrig {
  Lanes c{}, s{};
  double step_c = 1.0, step_s = 0.0;
  bool zero = false;
};

// Frames a + 1 .. b - 1 of the linear reconstruction between keys a and b: the kinematics of
// positions_of_rows (each point's translation = parent rotation * local translation + parent
// translation), with each rotation channel's cosine and sine from the recurrence, and each
// point's rotation formed by turning its parent's by its channels in turn (R_parent * R0 * R1 * R2
// in that association, one column pair per channel, no 3x3 product). `trig`, `rotation` (9 per
// point, column-major) and `translation` (3 per point): scratch of the caller.
void positions_of_segment(const SegmentPlan& plan, const base::ChannelMatrix& original, int a, int b,
                          std::vector<ChannelTrig>& trig, std::vector<Lanes>& rotation,
                          std::vector<Lanes>& translation, PositionMatrix& positions) {
  const double* first = original.row(a).data();
  const double* last = original.row(b).data();
  const auto length = static_cast<double>(b - a);
  // At frame f (the first lane of a block): each channel's cosine and sine straight from its
  // value there (the reconstruction's value, as extract::reconstruct computes it: the direct
  // path's numbers), the second lane one step of the angle further, and the step of two frames
  // (the one-frame step doubled).
  const auto seed = [&](int f) {
    const double t = static_cast<double>(f - a) / length;
    for (std::size_t k = 0; k < plan.rotations.size(); ++k) {
      const int column = plan.rotations[k].column;
      ChannelTrig& channel = trig[k];
      channel.zero = first[column] == 0.0 && last[column] == 0.0;
      if (channel.zero) continue;
      const double angle = (first[column] + t * (last[column] - first[column])) * kRadiansPerDegree;
      const double step = (last[column] - first[column]) / length * kRadiansPerDegree;
      const double step_c = std::cos(step);
      const double step_s = std::sin(step);
      const double c = std::cos(angle);
      const double s = std::sin(angle);
      channel.c = Lanes{c, c * step_c - s * step_s};
      channel.s = Lanes{s, s * step_c + c * step_s};
      channel.step_c = step_c * step_c - step_s * step_s;
      channel.step_s = 2.0 * step_s * step_c;
    }
  };
  const std::size_t points = plan.points.size();
  for (int f0 = a + 1; f0 < b; f0 += kLanes) {
    if ((f0 - a - 1) % kTrigReseed == 0) seed(f0);
    const Lanes t{static_cast<double>(f0 - a) / length, static_cast<double>(f0 + 1 - a) / length};
    for (std::size_t i = 0; i < points; ++i) {
      const SegmentPlan::Point& point = plan.points[i];
      Lanes local[3] = {broadcast(point.offset[0]), broadcast(point.offset[1]), broadcast(point.offset[2])};
      for (int k = point.positions_begin; k < point.positions_end; ++k) {
        const SegmentPlan::Position& channel = plan.positions[static_cast<std::size_t>(k)];
        const double from = first[channel.column];
        const double to = last[channel.column];
        // The reconstruction's value (extract::reconstruct's expression), bit for bit.
        local[channel.axis] += from + t * (to - from);
      }
      Lanes* T = translation.data() + 3 * i;
      Lanes* R = rotation.data() + 9 * i;  // this point's rotation; a parent comes before it
      if (point.parent < 0) {
        for (int r = 0; r < 3; ++r) T[r] = local[r];
        if (point.has_children)
          for (int e = 0; e < 9; ++e) R[e] = broadcast((e % 4 == 0) ? 1.0 : 0.0);
      } else {
        const Lanes* P = rotation.data() + 9 * static_cast<std::size_t>(point.parent);
        const Lanes* PT = translation.data() + 3 * static_cast<std::size_t>(point.parent);
        for (int r = 0; r < 3; ++r) T[r] = P[r] * local[0] + P[3 + r] * local[1] + P[6 + r] * local[2] + PT[r];
        if (point.has_children)
          for (int e = 0; e < 9; ++e) R[e] = P[e];
      }
      if (!point.has_children) continue;
      for (int k = point.rotations_begin; k < point.rotations_end; ++k) {
        ChannelTrig& channel = trig[static_cast<std::size_t>(k)];
        if (channel.zero) continue;
        const SegmentPlan::Rotation& axes = plan.rotations[static_cast<std::size_t>(k)];
        const Lanes c = channel.c;
        const Lanes s = channel.s;
        for (int r = 0; r < 3; ++r) {
          const Lanes x = R[3 * axes.a + r];
          const Lanes y = R[3 * axes.b + r];
          R[3 * axes.a + r] = c * x + s * y;
          R[3 * axes.b + r] = c * y - s * x;
        }
        // cos/sin of (angle + kLanes steps), for the next block.
        channel.c = c * channel.step_c - s * channel.step_s;
        channel.s = s * channel.step_c + c * channel.step_s;
      }
    }
    // A lane past the segment's end is computed and dropped.
    const int lanes = std::min(kLanes, b - f0);
    for (int p = 0; p < lanes; ++p) {
      double* out = positions.row(f0 + p).data();
      for (std::size_t i = 0; i < points; ++i)
        for (int r = 0; r < 3; ++r) out[3 * i + static_cast<std::size_t>(r)] = translation[3 * i + static_cast<std::size_t>(r)][p];
    }
  }
}

}  // namespace

void linear_reconstruction_positions(const Clip& skeleton, const base::ChannelMatrix& original,
                                     const base::KeySet& keys, std::span<const int> segments,
                                     PositionMatrix& positions, base::WorkerPool* workers) {
  const auto points = static_cast<Eigen::Index>(skeleton.joints.size());
  if (original.cols() != skeleton.channel_count)
    throw std::invalid_argument("linear_reconstruction_positions: " + std::to_string(original.cols()) +
                                " channel columns for a skeleton of " + std::to_string(skeleton.channel_count));
  if (positions.rows() != original.rows() || positions.cols() != 3 * points)
    throw std::invalid_argument("linear_reconstruction_positions: the positions matrix is not frames x (3 * points)");
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] < 0 || keys[i] >= original.rows() || (i > 0 && keys[i] <= keys[i - 1]))
      throw std::invalid_argument("linear_reconstruction_positions: keys not sorted, unique and within the frames");
  for (const int segment : segments)
    if (segment < 0 || static_cast<std::size_t>(segment) + 1 >= keys.size())
      throw std::invalid_argument("linear_reconstruction_positions: segment " + std::to_string(segment) +
                                  " out of range");
  const SegmentPlan plan = plan_segments(plan_joints(skeleton));
  // Each segment's rows are its own: segments on any thread give the same numbers.
  base::for_each_block(workers, segments.size(), 4, [&](std::size_t begin, std::size_t end) {
    std::vector<ChannelTrig> trig(plan.rotations.size());
    std::vector<Lanes> rotation(9 * plan.points.size());
    std::vector<Lanes> translation(3 * plan.points.size());
    for (std::size_t i = begin; i < end; ++i) {
      const auto s = static_cast<std::size_t>(segments[i]);
      positions_of_segment(plan, original, keys[s], keys[s + 1], trig, rotation, translation, positions);
    }
  });
}

}  // namespace keyscope::motion
