#pragma once
// Joint rotations from Euler channels, as BVH composes them, and the two equivalences between
// Euler triples of one rotation. Shared by the continuous-angle filter, the rotation reading of
// Eq. 1 (`--distance rotation`) and the glitch detector.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

#include "keyscope/extract/motion_data.hpp"

namespace keyscope::extract {

// R = R(order[0], a[0]) * R(order[1], a[1]) * ... for the first `count` axes (0..3), angles in
// degrees: BVH's composition of a joint's rotation channels in the order its CHANNELS line lists.
Eigen::Quaterniond euler_quaternion(const std::array<Axis, 3>& order, int count, const double* degrees);

// The rotation of `joint` in one frame's row of channel values (MotionData::channels layout).
// Identity for a joint without rotation channels.
Eigen::Quaterniond joint_quaternion(const JointChannels& joint, const double* frame_row);

// The angle of the relative rotation a^-1 b, in degrees, in [0, 180]; exact for small angles
// (from the chord of the unit quaternions, not acos of their dot product).
double rotation_angle_degrees(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// For three distinct axes (any of BVH's six orders) the triples (a, b, c) and
// (a + 180, 180 - b, c + 180) give the same rotation; so do triples that differ by whole turns.
inline std::array<double, 3> equivalent_triple(const std::array<double, 3>& t) {
  return {t[0] + 180.0, 180.0 - t[1], t[2] + 180.0};
}

}  // namespace keyscope::extract
