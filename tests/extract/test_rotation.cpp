// extract/rotation.hpp: BVH's Euler composition as quaternions, the relative rotation angle and
// the equivalent triple, against Eigen's AngleAxis products.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "keyscope/extract/rotation.hpp"

namespace keyscope::extract {
namespace {

Eigen::Matrix3d by_angle_axis(const std::array<base::Axis, 3>& order, const std::array<double, 3>& degrees) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k)
    r = r * Eigen::AngleAxisd(degrees[k] * std::numbers::pi / 180.0,
                              Eigen::Vector3d::Unit(static_cast<int>(order[k])))
                .toRotationMatrix();
  return r;
}

const std::array<std::array<base::Axis, 3>, 6> kOrders{{{base::Axis::X, base::Axis::Y, base::Axis::Z},
                                                  {base::Axis::X, base::Axis::Z, base::Axis::Y},
                                                  {base::Axis::Y, base::Axis::X, base::Axis::Z},
                                                  {base::Axis::Y, base::Axis::Z, base::Axis::X},
                                                  {base::Axis::Z, base::Axis::X, base::Axis::Y},
                                                  {base::Axis::Z, base::Axis::Y, base::Axis::X}}};

TEST(Rotation, EulerQuaternionComposesInChannelOrderForEveryOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-360.0, 360.0);
  for (const auto& order : kOrders)
    for (int trial = 0; trial < 50; ++trial) {
      const std::array<double, 3> t{angle(random), angle(random), angle(random)};
      const Eigen::Matrix3d expected = by_angle_axis(order, t);
      EXPECT_LT((euler_quaternion(order, 3, t.data()).toRotationMatrix() - expected).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(Rotation, EquivalentTripleIsTheSameRotationForEveryOrder) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (const auto& order : kOrders)
    for (int trial = 0; trial < 50; ++trial) {
      const std::array<double, 3> t{angle(random), angle(random), angle(random)};
      const std::array<double, 3> e = equivalent_triple(t);
      EXPECT_LT(rotation_angle_degrees(euler_quaternion(order, 3, t.data()), euler_quaternion(order, 3, e.data())),
                1e-9);
      EXPECT_GT(std::abs(e[1] - t[1]) + std::abs(e[0] - t[0]), 1.0);  // a different triple
    }
}

TEST(Rotation, RelativeAngleIsExactSmallAndLarge) {
  const std::array<base::Axis, 3> zxy{base::Axis::Z, base::Axis::X, base::Axis::Y};
  for (const double degrees : {1e-6, 0.01, 1.0, 90.0, 179.0, 180.0, 270.0}) {
    const std::array<double, 3> a{10.0, 20.0, 30.0};
    const Eigen::Quaterniond qa = euler_quaternion(zxy, 3, a.data());
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d(1, 2, 3).normalized()));
    const double expected = degrees <= 180.0 ? degrees : 360.0 - degrees;
    EXPECT_NEAR(rotation_angle_degrees(qa, qa * turn), expected, 1e-9 * std::max(1.0, expected)) << degrees;
    // q and -q are one rotation.
    EXPECT_NEAR(rotation_angle_degrees(qa, Eigen::Quaterniond(-(qa * turn).coeffs())), expected, 1e-9 * std::max(1.0, expected));
  }
}

// The 4-vector angle behind Eq. 1's rotation reading: any length, either sign, exact when small.
TEST(Rotation, QuaternionAngleOfFourVectorsIgnoresLengthAndSign) {
  const std::array<base::Axis, 3> zxy{base::Axis::Z, base::Axis::X, base::Axis::Y};
  const std::array<double, 3> a{-30.0, 85.0, 120.0};
  const Eigen::Quaterniond qa = euler_quaternion(zxy, 3, a.data());
  for (const double degrees : {1e-7, 1e-3, 0.5, 10.0, 90.0, 170.0, 180.0}) {
    const Eigen::Quaterniond qb =
        qa * Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d(-2, 1, 0.5).normalized()));
    const Eigen::Vector4d va(qa.w(), qa.x(), qa.y(), qa.z());
    const Eigen::Vector4d vb(qb.w(), qb.x(), qb.y(), qb.z());
    const double tolerance = 1e-9 * std::max(1e-3, degrees);
    EXPECT_NEAR(quaternion_angle_degrees(va.data(), vb.data()), degrees, std::max(tolerance, degrees >= 170.0 ? 1e-6 : 0.0));
    const Eigen::Vector4d scaled_a = 114.6 * va, flipped_b = -0.3 * vb;
    EXPECT_NEAR(quaternion_angle_degrees(scaled_a.data(), flipped_b.data()), degrees, std::max(tolerance, degrees >= 170.0 ? 1e-6 : 0.0));
  }
  const std::array<double, 4> zero{0, 0, 0, 0}, unit{1, 0, 0, 0};
  EXPECT_EQ(quaternion_angle_degrees(zero.data(), unit.data()), 180.0);  // no direction: as far as can be
  EXPECT_EQ(quaternion_angle_degrees(unit.data(), unit.data()), 0.0);
}

TEST(Rotation, JointQuaternionReadsTheJointsColumnsInItsOrder) {
  base::JointChannels joint;
  joint.rotation_order = {base::Axis::Y, base::Axis::X, base::Axis::Z};
  joint.rotation_count = 3;
  joint.rotation_column = {4, 3, 5};  // X in column 4, Y in 3, Z in 5
  const std::array<double, 6> row{0, 0, 0, 25.0, -40.0, 70.0};
  const std::array<double, 3> yxz{25.0, -40.0, 70.0};
  const Eigen::Matrix3d expected = by_angle_axis(joint.rotation_order, yxz);
  EXPECT_LT((joint_quaternion(joint, row.data()).toRotationMatrix() - expected).cwiseAbs().maxCoeff(), 1e-12);
  base::JointChannels none;
  EXPECT_EQ(joint_quaternion(none, row.data()).w(), 1.0);
}

}  // namespace
}  // namespace keyscope::extract
