#include "keyscope/motion/forward_kinematics.hpp"

#include <algorithm>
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
// The same with the angle's cosine and sine given.
void multiply_axis_rotation(Eigen::Matrix3d& rotation, extract::Axis axis, double c, double s) {
  const int a = (static_cast<int>(axis) + 1) % 3;
  const int b = (static_cast<int>(axis) + 2) % 3;
  const Eigen::Vector3d column_a = rotation.col(a);
  const Eigen::Vector3d column_b = rotation.col(b);
  rotation.col(a) = c * column_a + s * column_b;
  rotation.col(b) = c * column_b - s * column_a;
}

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

namespace {

// What world_positions_all_frames needs of a joint, looked up once instead of per frame.
struct JointPlan {
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::pair<extract::Axis, int>> rotations;  // (axis, column), CHANNELS order
  std::vector<std::pair<int, int>> positions;            // (axis index, column)
  bool has_children = false;
};

std::vector<JointPlan> plan_joints(const Clip& clip) {
  std::vector<JointPlan> plan(clip.joints.size());
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const Joint& joint = clip.joints[i];
    JointPlan& p = plan[i];
    p.parent = joint.parent;
    p.offset = joint.offset;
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

void world_positions_of_frames(const Clip& skeleton, const extract::ChannelMatrix& values, std::span<const int> frames,
                               PositionMatrix& positions, extract::WorkerPool* workers) {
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
  extract::for_each_block(workers, frames.size(), 64, [&](std::size_t begin, std::size_t end) {
    positions_of_rows(plan, values.data(), static_cast<std::size_t>(values.cols()), frames.data(), begin, end,
                      positions);
  });
}

namespace {

// One rotation channel inside a segment: the cosine and sine at the current frame and of the
// step from frame to frame (angle-addition recurrence), or `zero` when the channel is 0 at both
// keys (0 all along: no rotation, as multiply_axis_rotation skips exact zeros).
struct ChannelTrig {
  double c = 1.0, s = 0.0;
  double step_c = 1.0, step_s = 0.0;
  bool zero = false;
};

// Frames a + 1 .. b - 1 of the linear reconstruction between keys a and b, the products of
// positions_of_rows with each rotation channel's cosine and sine from the recurrence.
// `trig` and `rotation`, `translation`: scratch of the caller.
void positions_of_segment(const std::vector<JointPlan>& plan, const extract::ChannelMatrix& original, int a, int b,
                          std::vector<ChannelTrig>& trig, std::vector<Eigen::Matrix3d>& rotation,
                          std::vector<Eigen::Vector3d>& translation, PositionMatrix& positions) {
  const double* first = original.row(a).data();
  const double* last = original.row(b).data();
  const auto length = static_cast<double>(b - a);
  // The reconstruction's value of a column at frame f, as extract::reconstruct computes it.
  const auto value_at = [&](int column, int f) {
    const double t = static_cast<double>(f - a) / length;
    return first[column] + t * (last[column] - first[column]);
  };
  // Each channel's cosine and sine at frame f straight from its value (the direct path's
  // numbers), and the step of its angle per frame.
  const auto seed = [&](int f) {
    std::size_t k = 0;
    for (const JointPlan& joint : plan) {
      if (!joint.has_children) continue;
      for (const auto& [axis, column] : joint.rotations) {
        ChannelTrig& channel = trig[k++];
        channel.zero = first[column] == 0.0 && last[column] == 0.0;
        if (channel.zero) continue;
        const double angle = value_at(column, f) * kRadiansPerDegree;
        channel.c = std::cos(angle);
        channel.s = std::sin(angle);
        const double step = (last[column] - first[column]) / length * kRadiansPerDegree;
        channel.step_c = std::cos(step);
        channel.step_s = std::sin(step);
      }
    }
  };
  const std::size_t points = plan.size();
  for (int f = a + 1; f < b; ++f) {
    if ((f - a - 1) % kTrigReseed == 0) seed(f);
    std::size_t k = 0;
    for (std::size_t i = 0; i < points; ++i) {
      const JointPlan& joint = plan[i];
      Eigen::Vector3d local = joint.offset;
      for (const auto& [axis, column] : joint.positions) local[axis] += value_at(column, f);
      if (joint.parent < 0) {
        translation[i] = local;
      } else {
        const auto parent = static_cast<std::size_t>(joint.parent);
        translation[i] = rotation[parent] * local + translation[parent];
      }
      if (joint.has_children) {
        Eigen::Matrix3d local_rotation = Eigen::Matrix3d::Identity();
        for (const auto& rotation_channel : joint.rotations) {
          ChannelTrig& channel = trig[k++];
          if (channel.zero) continue;
          multiply_axis_rotation(local_rotation, rotation_channel.first, channel.c, channel.s);
          // cos/sin of (angle + step), for the next frame.
          const double c = channel.c * channel.step_c - channel.s * channel.step_s;
          channel.s = channel.s * channel.step_c + channel.c * channel.step_s;
          channel.c = c;
        }
        rotation[i] = joint.parent < 0 ? local_rotation
                                       : Eigen::Matrix3d(rotation[static_cast<std::size_t>(joint.parent)] * local_rotation);
      }
      positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(i)) = translation[i].transpose();
    }
  }
}

}  // namespace

void linear_reconstruction_positions(const Clip& skeleton, const extract::ChannelMatrix& original,
                                     const extract::KeySet& keys, std::span<const int> segments,
                                     PositionMatrix& positions, extract::WorkerPool* workers) {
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
  const std::vector<JointPlan> plan = plan_joints(skeleton);
  std::size_t channels = 0;
  for (const JointPlan& joint : plan)
    if (joint.has_children) channels += joint.rotations.size();
  // Each segment's rows are its own: segments on any thread give the same numbers.
  extract::for_each_block(workers, segments.size(), 4, [&](std::size_t begin, std::size_t end) {
    std::vector<ChannelTrig> trig(channels);
    std::vector<Eigen::Matrix3d> rotation(plan.size());
    std::vector<Eigen::Vector3d> translation(plan.size());
    for (std::size_t i = begin; i < end; ++i) {
      const auto s = static_cast<std::size_t>(segments[i]);
      positions_of_segment(plan, original, keys[s], keys[s + 1], trig, rotation, translation, positions);
    }
  });
}

}  // namespace keyscope::motion
