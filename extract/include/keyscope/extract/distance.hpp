#pragma once
// Eq. 1, the weighted frame distance, and the per-joint weights it uses.

#include <cmath>
#include <vector>

#include "keyscope/extract/motion_data.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {

// Eq. 1's default weights (§1, "parent joints are more important"): each joint with rotation
// channels weighs the number of joints in its subtree (itself included, counting joints of the
// MotionData, not end sites), normalised so the weights sum to 1. Joints without rotation
// channels weigh 0. The root of a 31-joint CMU skeleton weighs 31/sum, a finger tip 1/sum.
std::vector<double> hierarchy_weights(const MotionData& motion);
std::vector<double> equal_weights(const MotionData& motion);

// The weights `settings` asks for, one per joint (MotionData::joints order), summing to 1 over
// the joints with rotation channels (all 0 if every weight is 0). Throws std::invalid_argument
// naming a custom-weight joint that the clip does not have.
std::vector<double> joint_weights(const MotionData& motion, const Settings& settings);

// Wrap an angle difference (degrees) to (-180, 180]. Inline: every Eq. 1 term goes through it.
double wrap_degrees_slow(double difference);
inline double wrap_degrees(double difference) {
  return (difference > -180.0 && difference <= 180.0) ? difference : wrap_degrees_slow(difference);
}

// The rotation channels of a clip as one compact matrix (frames x R, R = rotation channel count,
// grouped joint by joint; with wrapped differences unwrapped along time, see the constructor), and Eq. 1 on rows of it. Every distance of the
// pipeline (Dif, distances to class centres, Eq. 4 and Eq. 5) goes through this one class.
class FrameDistance {
 public:
  FrameDistance(const MotionData& motion, std::vector<double> weights, AngleDifference difference);

  const ChannelMatrix& features() const { return features_; }
  const std::vector<int>& columns() const { return columns_; }  // channel column of each feature
  int dimension() const { return static_cast<int>(columns_.size()); }
  const std::vector<double>& weights() const { return weights_; }

  // Eq. 1: sum over joints t of w_t * || F_a,t - F_b,t || (Euclidean norm of the joint's Euler
  // triple difference, "sqrt((F_i,t - F_j,t)^2)"), differences wrapped or raw per the setting.
  double operator()(const double* a, const double* b) const { return sum(a, b, true); }
  // Eq. 4 reading: the same sum with every w_t = 1 ("the absolute value of difference of the
  // various joints between the two frames", no weights in the formula).
  double unweighted(const double* a, const double* b) const { return sum(a, b, false); }
  // One feature difference a - b, wrapped or raw per the setting.
  double difference(double a, double b) const {
    return wrap_ ? wrap_degrees(a - b) : a - b;
  }
  const double* row(int frame) const { return features_.row(frame).data(); }
  // w_t of the joint each feature belongs to (for weighted sums of squares, e.g. the run split).
  const std::vector<double>& feature_weights() const { return feature_weights_; }

  // Dif = {D_1 .. D_N-1}, D_i = sim(F_i, F_i+1) (step 1), 0-based: dif[i] = sim(frame i, frame i+1).
  std::vector<double> adjacent_differences() const;

 private:
  struct Group {
    int offset;       // first feature of the joint
    int count;        // its rotation channels (1..3)
    double weight;    // w_t
  };
  double sum(const double* a, const double* b, bool weighted) const {
    double total = 0.0;
    for (const Group& group : groups_) {
      if (weighted && group.weight == 0.0) continue;
      double squared = 0.0;
      for (int k = group.offset; k < group.offset + group.count; ++k) {
        const double d = difference(a[k], b[k]);
        squared += d * d;
      }
      total += (weighted ? group.weight : 1.0) * std::sqrt(squared);
    }
    return total;
  }

  ChannelMatrix features_;
  std::vector<int> columns_;
  std::vector<Group> groups_;
  std::vector<double> weights_;  // per joint, as given
  std::vector<double> feature_weights_;
  bool wrap_ = true;
};

}  // namespace keyscope::extract
