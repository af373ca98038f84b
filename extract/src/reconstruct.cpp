#include "keyscope/extract/reconstruct.hpp"

#include "keyscope/extract/cubic.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace keyscope::extract {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

Eigen::Vector3d unit_axis(base::Axis axis) {
  switch (axis) {
    case base::Axis::X: return Eigen::Vector3d::UnitX();
    case base::Axis::Y: return Eigen::Vector3d::UnitY();
    case base::Axis::Z: return Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::UnitX();
}

int axis_index(base::Axis axis) { return static_cast<int>(axis); }

// A joint whose rotation slerp can handle: three distinct rotation axes, all with a column.
bool slerp_capable(const base::JointChannels& joint) {
  if (joint.rotation_count != 3) return false;
  const auto& order = joint.rotation_order;
  if (order[0] == order[1] || order[1] == order[2] || order[0] == order[2]) return false;
  for (base::Axis axis : order)
    if (joint.rotation_column[static_cast<std::size_t>(axis_index(axis))] < 0) return false;
  return true;
}

// The joint's rotation at one frame, composed in its channel order (BVH: R = R0 * R1 * R2).
Eigen::Quaterniond joint_rotation(const base::JointChannels& joint, const double* row) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (base::Axis axis : joint.rotation_order) {
    const int column = joint.rotation_column[static_cast<std::size_t>(axis_index(axis))];
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(row[column] * kDegToRad, unit_axis(axis)));
  }
  return q;
}

double nearest_equivalent_angle(double angle, double reference) {
  return angle + 360.0 * std::round((reference - angle) / 360.0);
}

// Euler angles (degrees, in the joint's channel order) of q, chosen among the two Tait-Bryan
// solutions (a, b, c) and (a + 180, 180 - b, c + 180), each shifted by whole turns, as the
// triple nearest `reference` (the linear reconstruction). Without this the decomposition's own
// ranges would show up as 360-degree "errors" against the original channels.
std::array<double, 3> euler_nearest(const Eigen::Quaterniond& q, const base::JointChannels& joint,
                                    const std::array<double, 3>& reference) {
  const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(
      axis_index(joint.rotation_order[0]), axis_index(joint.rotation_order[1]),
      axis_index(joint.rotation_order[2]));
  const std::array<std::array<double, 3>, 2> candidates{{
      {e[0] * kRadToDeg, e[1] * kRadToDeg, e[2] * kRadToDeg},
      {e[0] * kRadToDeg + 180.0, 180.0 - e[1] * kRadToDeg, e[2] * kRadToDeg + 180.0},
  }};
  std::array<double, 3> best{};
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& candidate : candidates) {
    std::array<double, 3> shifted{};
    double cost = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      shifted[i] = nearest_equivalent_angle(candidate[i], reference[i]);
      cost += (shifted[i] - reference[i]) * (shifted[i] - reference[i]);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = shifted;
    }
  }
  return best;
}

// Rows a+1 .. b-1 of the cubic reconstruction, over the linear one already in `out`: segment k
// of each joint's curve (cubic.hpp) at every frame, rotations back to Euler angles nearest the
// linear values, position channels as they are.
void evaluate_cubic_segment(const base::MotionData& motion, const std::vector<JointCurve>& curves, std::size_t k, int a,
                            int b, base::ChannelMatrix& out) {
  const auto first = static_cast<Eigen::Index>(k);
  const int length = b - a;
  for (const JointCurve& curve : curves) {
    const base::JointChannels& joint = motion.joints[static_cast<std::size_t>(curve.joint)];
    for (int f = a + 1; f < b; ++f) {
      const std::array<double, 4> h = hermite_basis(static_cast<double>(f - a) / length);
      if (curve.rotation.rows() > 0) {
        const Eigen::RowVector4d q = h[0] * curve.rotation.row(first) + h[1] * length * curve.rotation_out.row(first) +
                                     h[2] * curve.rotation.row(first + 1) + h[3] * length * curve.rotation_in.row(first + 1);
        const Eigen::Quaterniond rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
        std::array<int, 3> columns{};
        std::array<double, 3> reference{};
        for (std::size_t i = 0; i < 3; ++i) {
          columns[i] = joint.rotation_column[static_cast<std::size_t>(axis_index(joint.rotation_order[i]))];
          reference[i] = out(f, columns[i]);
        }
        const std::array<double, 3> angles = euler_nearest(rotation, joint, reference);
        for (std::size_t i = 0; i < 3; ++i) out(f, columns[i]) = angles[i];
      }
      if (curve.translation.rows() > 0)
        for (int axis = 0; axis < 3; ++axis) {
          const int column = joint.position_column[static_cast<std::size_t>(axis)];
          if (column < 0) continue;
          out(f, column) = h[0] * curve.translation(first, axis) + h[1] * length * curve.translation_out(first, axis) +
                           h[2] * curve.translation(first + 1, axis) + h[3] * length * curve.translation_in(first + 1, axis);
        }
    }
  }
}

}  // namespace

template <>
std::span<const std::string_view> words<Interpolation>() {
  static constexpr std::string_view list[] = {"linear", "slerp", "cubic"};
  return list;
}

std::string_view to_string(Interpolation interpolation) { return word_of(interpolation); }

bool parse_interpolation(std::string_view text, Interpolation& out) { return parse(text, out); }

void check_key_set(const base::KeySet& keys, int frame_count) {
  if (frame_count > 0 && keys.empty()) throw std::invalid_argument("key set is empty");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] < 0 || keys[i] >= frame_count)
      throw std::invalid_argument("key frame " + std::to_string(keys[i]) + " is outside [0, " +
                                  std::to_string(frame_count) + ")");
    if (i > 0 && keys[i] <= keys[i - 1])
      throw std::invalid_argument("key set is not sorted and unique at position " +
                                  std::to_string(i));
  }
}

base::ChannelMatrix reconstruct(const base::MotionData& motion, const base::KeySet& keys, Interpolation interpolation) {
  return reconstruct(motion, keys, interpolation, nullptr);
}

base::ChannelMatrix reconstruct(const base::MotionData& motion, const base::KeySet& keys, Interpolation interpolation,
                          base::WorkerPool* workers) {
  const int frames = motion.frame_count();
  check_key_set(keys, frames);
  const base::ChannelMatrix& original = motion.channels;
  base::ChannelMatrix out(original.rows(), original.cols());
  if (frames == 0) return out;
  for (int f = 0; f < keys.front(); ++f) out.row(f) = original.row(keys.front());
  for (int f = keys.back(); f < frames; ++f) out.row(f) = original.row(keys.back());
  std::vector<int> every(keys.size() - 1);
  for (std::size_t k = 0; k < every.size(); ++k) every[k] = static_cast<int>(k);
  reconstruct_segments(motion, keys, interpolation, every, out, workers);
  return out;
}

void reconstruct_segments(const base::MotionData& motion, const base::KeySet& keys, Interpolation interpolation,
                          std::span<const int> segments, base::ChannelMatrix& out, base::WorkerPool* workers) {
  const base::ChannelMatrix& original = motion.channels;
  // Linear reconstruction of every channel first; slerp and cubic then replace the channels of
  // the joints they handle and use the linear values as the reference for the Euler branch.
  std::vector<std::array<int, 3>> slerp_joints;  // the columns of each joint slerp handles, in its rotation order
  if (interpolation == Interpolation::Slerp)
    for (const base::JointChannels& joint : motion.joints) {
      if (!slerp_capable(joint)) continue;
      std::array<int, 3> columns{};
      for (std::size_t i = 0; i < 3; ++i)
        columns[i] = joint.rotation_column[static_cast<std::size_t>(axis_index(joint.rotation_order[i]))];
      slerp_joints.push_back(columns);
    }
  std::vector<JointCurve> curves;
  if (interpolation == Interpolation::Cubic) curves = cubic_curves(motion, keys, workers);
  // Segment k (keys k and k + 1) writes rows keys[k] .. keys[k + 1] - 1 only: any thread.
  base::for_each_block(workers, segments.size(), 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      const auto k = static_cast<std::size_t>(segments[s]);
      const int a = keys[k];
      const int b = keys[k + 1];
      out.row(a) = original.row(a);
      for (int f = a + 1; f < b; ++f) {
        const double t = static_cast<double>(f - a) / static_cast<double>(b - a);
        out.row(f) = original.row(a) + t * (original.row(b) - original.row(a));  // exact on constant channels
      }
      if (b - a >= 2 && !curves.empty()) evaluate_cubic_segment(motion, curves, k, a, b, out);
      if (b - a < 2 || slerp_joints.empty()) continue;
      std::size_t j = 0;
      for (const base::JointChannels& joint : motion.joints) {
        if (!slerp_capable(joint)) continue;
        const std::array<int, 3>& columns = slerp_joints[j++];
        const Eigen::Quaterniond qa = joint_rotation(joint, original.row(a).data());
        const Eigen::Quaterniond qb = joint_rotation(joint, original.row(b).data());
        for (int f = a + 1; f < b; ++f) {
          const double t = static_cast<double>(f - a) / static_cast<double>(b - a);
          // Eigen's slerp takes the shorter arc, so Euler flips in the file do not matter.
          const Eigen::Quaterniond q = qa.slerp(t, qb);
          const std::array<double, 3> reference{out(f, columns[0]), out(f, columns[1]), out(f, columns[2])};
          const std::array<double, 3> angles = euler_nearest(q, joint, reference);
          for (std::size_t i = 0; i < 3; ++i) out(f, columns[i]) = angles[i];
        }
      }
    }
  });
}

}  // namespace keyscope::extract
