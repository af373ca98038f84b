#include "keyscope/extract/distance.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace keyscope::extract {
namespace {

void normalise(std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  if (total > 0.0)
    for (double& w : weights) w /= total;
}

}  // namespace

std::vector<double> hierarchy_weights(const MotionData& motion) {
  const std::size_t n = motion.joints.size();
  std::vector<double> subtree(n, 1.0);
  // Joints are in depth-first file order, so every child comes after its parent: one backward
  // pass adds each subtree into its parent.
  for (std::size_t j = n; j-- > 0;) {
    const int parent = motion.joints[j].parent;
    if (parent >= 0 && static_cast<std::size_t>(parent) < j)
      subtree[static_cast<std::size_t>(parent)] += subtree[j];
  }
  for (std::size_t j = 0; j < n; ++j)
    if (!motion.joints[j].has_rotation()) subtree[j] = 0.0;
  normalise(subtree);
  return subtree;
}

std::vector<double> equal_weights(const MotionData& motion) {
  std::vector<double> weights(motion.joints.size(), 0.0);
  for (std::size_t j = 0; j < weights.size(); ++j)
    if (motion.joints[j].has_rotation()) weights[j] = 1.0;
  normalise(weights);
  return weights;
}

std::vector<double> joint_weights(const MotionData& motion, const Settings& settings) {
  switch (settings.weights) {
    case WeightScheme::Hierarchy: return hierarchy_weights(motion);
    case WeightScheme::Equal: return equal_weights(motion);
    case WeightScheme::Custom: break;
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) index.emplace(motion.joints[j].name, j);
  std::vector<double> weights(motion.joints.size(), settings.unnamed_weight);
  if (!settings.joint_weight_values.empty()) {
    if (settings.joint_weight_values.size() != motion.joints.size())
      throw std::invalid_argument("got " + std::to_string(settings.joint_weight_values.size()) +
                                  " joint weights for a clip of " + std::to_string(motion.joints.size()) +
                                  " joints");
    weights = settings.joint_weight_values;
  }
  for (const auto& [name, weight] : settings.custom_weights) {
    const auto found = index.find(name);
    if (found == index.end())
      throw std::invalid_argument("weight given for joint '" + name + "', which the clip does not have");
    weights[found->second] = weight;
  }
  for (std::size_t j = 0; j < weights.size(); ++j)
    if (!motion.joints[j].has_rotation()) weights[j] = 0.0;
  normalise(weights);
  return weights;
}

double wrap_degrees_slow(double difference) {
  if (!std::isfinite(difference)) return difference;
  double wrapped = std::fmod(difference, 360.0);  // (-360, 360)
  if (wrapped > 180.0) wrapped -= 360.0;
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped;
}

FrameFeatures::FrameFeatures(const MotionData& motion, AngleDifference difference, int first_frame)
    : first_frame_(std::clamp(first_frame, 0, motion.frame_count())),
      source_frames_(motion.frame_count()),
      source_channels_(motion.channel_count()),
      source_joints_(motion.joints.size()),
      wrap_(difference == AngleDifference::Wrapped) {
  // Features grouped joint by joint (X, Y, Z columns of each joint in turn), so a joint's triple
  // is contiguous.
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const JointChannels& joint = motion.joints[j];
    const int offset = static_cast<int>(columns_.size());
    for (int column : joint.rotation_column)
      if (column >= 0 && column < motion.channel_count()) columns_.push_back(column);
    const int count = static_cast<int>(columns_.size()) - offset;
    if (count > 0) groups_.push_back({static_cast<int>(j), offset, count});
  }
  const Eigen::Index frames = motion.channels.rows() - first_frame_;
  values_.resize(frames, static_cast<Eigen::Index>(columns_.size()));
  for (Eigen::Index f = 0; f < frames; ++f)
    for (std::size_t c = 0; c < columns_.size(); ++c)
    {
      // A non-finite channel value (which a reader should have refused) counts as 0, and huge
      // ones are brought into range (wrapped: the same angle within one turn, exactly, by fmod;
      // raw: clamped to +-1e15 degrees), so that no sum of squares overflows and no NaN reaches
      // the sort of Eq. 2 or the cluster statistics.
      const double value = motion.channels(first_frame_ + f, columns_[c]);
      double feature = std::isfinite(value) ? value : 0.0;
      // (fmod returns a value within one turn unchanged; skipping the call for those is the
      // same result at a fraction of the cost on long clips.)
      if (wrap_) {
        if (!(std::abs(feature) < 360.0)) feature = std::fmod(feature, 360.0);
      } else {
        feature = std::clamp(feature, -1e15, 1e15);
      }
      values_(f, static_cast<Eigen::Index>(c)) = feature;
    }
  // With wrapped differences, unwrap every angle along time (each step taken as its wrapped
  // value). Every wrapped difference stays the same (the values change by whole turns only), and
  // the mean of a run of frames is then the mean of a continuous curve: cluster centres across a
  // +-180 crossing (CMU's Euler flips) come out between their frames.
  if (wrap_)
    for (Eigen::Index f = 1; f < values_.rows(); ++f)
      for (Eigen::Index c = 0; c < values_.cols(); ++c)
        values_(f, c) = values_(f - 1, c) + wrap_degrees(values_(f, c) - values_(f - 1, c));

  adjacent_norms_.resize(std::max<Eigen::Index>(frames - 1, 0), static_cast<Eigen::Index>(groups_.size()));
  for (Eigen::Index f = 0; f + 1 < frames; ++f)
    for (std::size_t g = 0; g < groups_.size(); ++g)
      adjacent_norms_(f, static_cast<Eigen::Index>(g)) =
          joint_norm(values_.row(f).data() + groups_[g].offset, values_.row(f + 1).data() + groups_[g].offset,
                     groups_[g].count, wrap_);
}

bool FrameFeatures::describes(const MotionData& motion, AngleDifference difference, int first_frame) const {
  return difference == angle_difference() && std::clamp(first_frame, 0, motion.frame_count()) == first_frame_ &&
         motion.frame_count() == source_frames_ && motion.channel_count() == source_channels_ &&
         motion.joints.size() == source_joints_;
}

FrameDistance::FrameDistance(const MotionData& motion, std::vector<double> weights, AngleDifference difference)
    : features_(std::make_shared<const FrameFeatures>(motion, difference)), weights_(std::move(weights)) {
  if (weights_.size() != motion.joints.size())
    throw std::invalid_argument("FrameDistance: one weight per joint expected");
  weigh();
}

FrameDistance::FrameDistance(std::shared_ptr<const FrameFeatures> features, std::vector<double> weights)
    : features_(std::move(features)), weights_(std::move(weights)) {
  if (!features_) throw std::invalid_argument("FrameDistance: no features");
  if (weights_.size() != features_->joint_count())
    throw std::invalid_argument("FrameDistance: one weight per joint expected");
  weigh();
}

void FrameDistance::weigh() {
  wrap_ = features_->angle_difference() == AngleDifference::Wrapped;
  for (const FrameFeatures::Group& group : features_->groups()) {
    const double weight = weights_[static_cast<std::size_t>(group.joint)];
    weighted_groups_.push_back({group.offset, group.count, weight});
    for (int k = 0; k < group.count; ++k) feature_weights_.push_back(weight);
  }
}

std::vector<double> FrameDistance::adjacent_differences() const {
  const ChannelMatrix& norms = features_->adjacent_norms();
  std::vector<double> dif(static_cast<std::size_t>(norms.rows()));
  for (Eigen::Index f = 0; f < norms.rows(); ++f) {
    double total = 0.0;
    for (std::size_t g = 0; g < weighted_groups_.size(); ++g)
      if (weighted_groups_[g].weight != 0.0) total += weighted_groups_[g].weight * norms(f, static_cast<Eigen::Index>(g));
    dif[static_cast<std::size_t>(f)] = total;
  }
  return dif;
}

}  // namespace keyscope::extract
