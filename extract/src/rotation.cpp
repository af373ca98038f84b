#include "keyscope/extract/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace keyscope::extract {

Eigen::Quaterniond euler_quaternion(const std::array<base::Axis, 3>& order, int count, const double* degrees) {
  // q = q * (c + s e_a) for each axis a in turn, written out: with (i, j, a) a cyclic order of
  // the axes, w' = c w - s v_a, v_a' = c v_a + s w, v_i' = c v_i + s v_j, v_j' = c v_j - s v_i.
  // The same product as Eigen's quaternion multiplication by the axis rotation, without its
  // zero terms (Eq. 1's rotation reading composes every joint of every frame).
  double w = 1.0;
  double v[3] = {0.0, 0.0, 0.0};
  const int axes = std::clamp(count, 0, 3);
  for (int k = 0; k < axes; ++k) {
    const double half = 0.5 * degrees[k] * (std::numbers::pi / 180.0);
    const double c = std::cos(half), s = std::sin(half);
    const int a = static_cast<int>(order[static_cast<std::size_t>(k)]);
    const int i = (a + 1) % 3, j = (a + 2) % 3;
    const double w0 = w, va = v[a], vi = v[i], vj = v[j];
    w = c * w0 - s * va;
    v[a] = c * va + s * w0;
    v[i] = c * vi + s * vj;
    v[j] = c * vj - s * vi;
  }
  return Eigen::Quaterniond(w, v[0], v[1], v[2]);
}

Eigen::Quaterniond joint_quaternion(const base::JointChannels& joint, const double* frame_row) {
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
