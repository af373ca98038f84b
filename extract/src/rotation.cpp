#include "keyscope/extract/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace keyscope::extract {

Eigen::Quaterniond euler_quaternion(const std::array<Axis, 3>& order, int count, const double* degrees) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < std::clamp(count, 0, 3); ++k) {
    const double half = 0.5 * degrees[k] * (std::numbers::pi / 180.0);
    Eigen::Quaterniond axis_rotation(std::cos(half), 0.0, 0.0, 0.0);
    axis_rotation.vec()[static_cast<int>(order[static_cast<std::size_t>(k)])] = std::sin(half);
    q = q * axis_rotation;
  }
  return q;
}

Eigen::Quaterniond joint_quaternion(const JointChannels& joint, const double* frame_row) {
  std::array<double, 3> angles{};
  for (int k = 0; k < joint.rotation_count; ++k)
    angles[static_cast<std::size_t>(k)] =
        frame_row[joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])]];
  return euler_quaternion(joint.rotation_order, joint.rotation_count, angles.data());
}

double rotation_angle_degrees(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // q and -q are one rotation: take the nearer of b and -b. For unit quaternions at 4-D angle
  // phi <= 90 degrees the rotation angle is 2 phi and |a - b| = 2 sin(phi / 2).
  const Eigen::Vector4d va = a.coeffs().normalized();
  Eigen::Vector4d vb = b.coeffs().normalized();
  if (va.dot(vb) < 0.0) vb = -vb;
  const double chord = std::min((va - vb).norm(), std::sqrt(2.0));
  return 4.0 * std::asin(0.5 * chord) * (180.0 / std::numbers::pi);
}

}  // namespace keyscope::extract
