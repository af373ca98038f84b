#pragma once
// Joint rotations from Euler channels, as BVH composes them, and the two equivalences between
// Euler triples of one rotation. Shared by the continuous-angle filter, the rotation reading of
// Eq. 1 (`--distance rotation`) and the glitch detector.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "keyscope/base/motion_data.hpp"

namespace keyscope::extract {

// R = R(order[0], a[0]) * R(order[1], a[1]) * ... for the first `count` axes (0..3), angles in
// degrees: BVH's composition of a joint's rotation channels in the order its CHANNELS line lists.
Eigen::Quaterniond euler_quaternion(const std::array<base::Axis, 3>& order, int count, const double* degrees);

// The rotation of `joint` in one frame's row of channel values (MotionData::channels layout).
// Identity for a joint without rotation channels.
Eigen::Quaterniond joint_quaternion(const base::JointChannels& joint, const double* frame_row);

// The angle of the relative rotation a^-1 b, in degrees, in [0, 180]; exact for small angles
// (from the chord of the unit quaternions, not acos of their dot product).
double rotation_angle_degrees(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// The angle, in degrees in [0, 180], of the relative rotation of two quaternions given as
// 4-vectors of any non-zero length (each is read as its normalised direction; q and -q are one
// rotation): the rotation reading of Eq. 1's per-joint term, ISODATA's inner loop, so inline and
// with one sqrt and one asin. With phi the angle between the lines of a and b (<= 90 degrees),
// the rotation angle is 2 phi, and Lagrange's identity gives sin phi without cancellation:
// |a|^2 |b|^2 sin^2 phi = sum_{i<j} (a_i b_j - a_j b_i)^2 (acos of the dot product would lose
// half the digits of small angles). A zero vector (a mean of opposite rotations) has no
// direction: 180, as far as two rotations can be.
inline double quaternion_angle_degrees(const double* a, const double* b) {
  const double m01 = a[0] * b[1] - a[1] * b[0];
  const double m02 = a[0] * b[2] - a[2] * b[0];
  const double m03 = a[0] * b[3] - a[3] * b[0];
  const double m12 = a[1] * b[2] - a[2] * b[1];
  const double m13 = a[1] * b[3] - a[3] * b[1];
  const double m23 = a[2] * b[3] - a[3] * b[2];
  const double cross = m01 * m01 + m02 * m02 + m03 * m03 + m12 * m12 + m13 * m13 + m23 * m23;
  const double norms = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]) *
                       (b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
  if (!(norms > 0.0)) return 180.0;
  return (360.0 / std::numbers::pi) * std::asin(std::sqrt(std::min(1.0, cross / norms)));
}

// For three distinct axes (any of BVH's six orders) the triples (a, b, c) and
// (a + 180, 180 - b, c + 180) give the same rotation; so do triples that differ by whole turns.
inline std::array<double, 3> equivalent_triple(const std::array<double, 3>& t) {
  return {t[0] + 180.0, 180.0 - t[1], t[2] + 180.0};
}

}  // namespace keyscope::extract
