#pragma once
// Eq. 1, the weighted frame distance, and the per-joint weights it uses.

#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/rotation.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {

// Eq. 1's default weights (§1, "parent joints are more important"): each joint with rotation
// channels weighs the number of joints in its subtree (itself included, counting joints of the
// MotionData, not end sites), normalised so the weights sum to 1. Joints without rotation
// channels weigh 0. The root of a 31-joint CMU skeleton weighs 31/sum, a finger tip 1/sum.
std::vector<double> hierarchy_weights(const base::MotionData& motion);
std::vector<double> equal_weights(const base::MotionData& motion);

// The weights `settings` asks for, one per joint (MotionData::joints order), summing to 1 over
// the joints with rotation channels (all 0 if every weight is 0). Throws std::invalid_argument
// naming a custom-weight joint that the clip does not have.
std::vector<double> joint_weights(const base::MotionData& motion, const Settings& settings);

// Wrap an angle difference (degrees) to (-180, 180]. Inline: every Eq. 1 term goes through it.
double wrap_degrees_slow(double difference);
inline double wrap_degrees(double difference) {
  return (difference > -180.0 && difference <= 180.0) ? difference : wrap_degrees_slow(difference);
}

// || a_t - b_t ||^2 of one joint's `count` features (1..3), differences wrapped or raw. The Euler
// triple is unrolled (the same sum, in the same order, as the loop): this is ISODATA's inner loop.
inline double joint_squared_norm(const double* a, const double* b, int count, bool wrap) {
  const auto difference = [wrap](double x, double y) { return wrap ? wrap_degrees(x - y) : x - y; };
  if (count == 3) {
    const double d0 = difference(a[0], b[0]);
    const double d1 = difference(a[1], b[1]);
    const double d2 = difference(a[2], b[2]);
    return d0 * d0 + d1 * d1 + d2 * d2;
  }
  double squared = 0.0;
  for (int k = 0; k < count; ++k) {
    const double d = difference(a[k], b[k]);
    squared += d * d;
  }
  return squared;
}

// || a_t - b_t ||: the one norm of Eq. 1, for the kept adjacent norms and for every distance alike.
inline double joint_norm(const double* a, const double* b, int count, bool wrap) {
  return std::sqrt(joint_squared_norm(a, b, count, wrap));
}

// Every value of values[0 .. count) replaced by its square root, two at a time where SSE2 is
// there: the same correctly rounded roots as std::sqrt, at twice the rate (the roots bound
// Eq. 1's throughput).
void square_roots(double* values, std::size_t count);

// Eq. 1, rotation reading: a joint's term, the angle (degrees) of the relative rotation of two
// of its quaternion features (4 values each, any non-zero length: a cluster centre is a plain
// mean of member quaternions and counts as its normalised mean).
inline double rotation_group_norm(const double* a, const double* b) { return quaternion_angle_degrees(a, b); }

// Eq. 1, rotation reading: the scale of the quaternion features. A turn by theta degrees moves a
// unit quaternion's components by about theta/2 radians, i.e. theta * (pi/360); times 360/pi,
// small component differences read as degrees of rotation.
inline constexpr double kQuaternionFeatureScale = 360.0 / std::numbers::pi;

// The part of Eq. 1 that does not depend on the weights, for the frames [first_frame, N) of a
// clip: the features (each joint's rotation channels as one compact frames x R matrix, grouped
// joint by joint; with wrapped differences unwrapped along time, see the constructor; under
// FrameMetric::Rotation each joint's quaternion instead, 4 features) and, for every pair of
// adjacent frames, each joint's norm ||F_i,t - F_i+1,t||. Eq. 1 only weighs those norms, so a
// weight change (the viewer's sliders) re-weights them instead of computing them again: build
// this once per clip and difference setting and share it between FrameDistances.
class FrameFeatures {
 public:
  struct Group {
    int joint;   // index into MotionData::joints
    int offset;  // first feature of the joint
    int count;   // its rotation channels (1..3); 4 under FrameMetric::Rotation
  };

  FrameFeatures(const base::MotionData& motion, AngleDifference difference, int first_frame = 0,
                FrameMetric metric = FrameMetric::Euler);

  const base::ChannelMatrix& values() const { return values_; }  // frames x R
  // Channel column of each feature (Rotation: a joint's four features all name its first
  // rotation column).
  const std::vector<int>& columns() const { return columns_; }
  const std::vector<Group>& groups() const { return groups_; }  // joints with rotation channels
  // (frames - 1) x groups: row i holds every joint's norm between frames i and i + 1.
  const base::ChannelMatrix& adjacent_norms() const { return adjacent_norms_; }
  // How feature differences are taken (Rotation: Raw, quaternion components are not angles).
  AngleDifference angle_difference() const { return wrap_ ? AngleDifference::Wrapped : AngleDifference::Raw; }
  FrameMetric metric() const { return metric_; }
  int first_frame() const { return first_frame_; }
  std::size_t joint_count() const { return source_joints_; }
  // Whether these are the features of `motion` from `first_frame` under `metric` and (Euler
  // only: the rotation features do not depend on it) `difference` (same shape; the values are
  // the caller's to keep in step).
  bool describes(const base::MotionData& motion, AngleDifference difference, int first_frame, FrameMetric metric) const;

 private:
  base::ChannelMatrix values_;
  std::vector<int> columns_;
  std::vector<Group> groups_;
  base::ChannelMatrix adjacent_norms_;
  int first_frame_ = 0;
  int source_frames_ = 0;
  int source_channels_ = 0;
  std::size_t source_joints_ = 0;
  bool wrap_ = true;
  FrameMetric metric_ = FrameMetric::Euler;
};

// Eq. 1 on rows of a clip's FrameFeatures, with one weight per joint. Every distance of the
// pipeline (Dif, distances to class centres, Eq. 4 and Eq. 5) goes through this one class.
class FrameDistance {
 public:
  FrameDistance(const base::MotionData& motion, std::vector<double> weights, AngleDifference difference,
                FrameMetric metric = FrameMetric::Euler);
  // On features computed before (weights.size() must be the clip's joint count).
  FrameDistance(std::shared_ptr<const FrameFeatures> features, std::vector<double> weights);

  const base::ChannelMatrix& features() const { return features_->values(); }
  const std::vector<int>& columns() const { return features_->columns(); }  // channel column of each feature
  int dimension() const { return static_cast<int>(features_->columns().size()); }
  const std::vector<double>& weights() const { return weights_; }

  // Eq. 1: sum over joints t of w_t * || F_a,t - F_b,t || (Euclidean norm of the joint's Euler
  // triple difference, "sqrt((F_i,t - F_j,t)^2)"), differences wrapped or raw per the setting;
  // under FrameMetric::Rotation the angle of the joint's relative rotation (rotation_group_norm).
  double operator()(const double* a, const double* b) const { return sum(a, b, true); }
  // Eq. 4 reading: the same sum with every w_t = 1 ("the absolute value of difference of the
  // various joints between the two frames", no weights in the formula). Eq. 1, rotation
  // reading: the sum of the joints' relative rotation angles, degrees, as O_s compares them with
  // the per-feature standard deviations of quaternion components in degree-like units.
  double unweighted(const double* a, const double* b) const { return sum(a, b, false); }
  // One feature difference a - b, wrapped or raw per the setting (Rotation: always plain).
  double difference(double a, double b) const { return wrap_ ? wrap_degrees(a - b) : a - b; }
  const double* row(int frame) const { return features_->values().row(frame).data(); }
  // w_t of the joint each feature belongs to (for weighted sums of squares, e.g. the run split).
  const std::vector<double>& feature_weights() const { return feature_weights_; }

  // Dif = {D_1 .. D_N-1}, D_i = sim(F_i, F_i+1) (step 1), 0-based: dif[i] = sim(frame i, frame i+1).
  // From the features' adjacent norms: the same sums, in the same order, as operator().
  std::vector<double> adjacent_differences() const;

 private:
  // A joint's features and its weight side by side: Eq. 1 is most of ISODATA's time, and this
  // loop is its inner one.
  struct WeightedGroup {
    int offset;
    int count;
    double weight;
  };
  void weigh();
  double sum(const double* a, const double* b, bool weighted) const {
    // One predictable branch per distance; both sums out of line (distance.cpp).
    if (rotation_) [[unlikely]] return rotation_sum(a, b, weighted);
    return euler_sum(a, b, weighted);
  }
  // Eq. 1 on Euler features: per joint w_t * || F_a,t - F_b,t ||.
  double euler_sum(const double* a, const double* b, bool weighted) const;
  // Eq. 1, rotation reading: the same weights on each joint's relative rotation angle.
  double rotation_sum(const double* a, const double* b, bool weighted) const;

  std::shared_ptr<const FrameFeatures> features_;
  std::vector<double> weights_;        // per joint, as given
  std::vector<WeightedGroup> weighted_groups_;  // the features' groups with their w_t
  std::vector<WeightedGroup> nonzero_groups_;   // those of w_t != 0, the terms of operator()
  std::vector<double> feature_weights_;
  bool wrap_ = true;  // the features' setting, kept here: the hot loop reads no pointer for it
  bool rotation_ = false;  // FrameMetric::Rotation, likewise
};

}  // namespace keyscope::extract
