#include "keyscope/extract/distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace keyscope::extract {
namespace {

void normalise(std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  if (total > 0.0)
    for (double& w : weights) w /= total;
}

}  // namespace

std::vector<double> hierarchy_weights(const base::MotionData& motion) {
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

std::vector<double> equal_weights(const base::MotionData& motion) {
  std::vector<double> weights(motion.joints.size(), 0.0);
  for (std::size_t j = 0; j < weights.size(); ++j)
    if (motion.joints[j].has_rotation()) weights[j] = 1.0;
  normalise(weights);
  return weights;
}

std::vector<double> joint_weights(const base::MotionData& motion, const Settings& settings) {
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

namespace {

// A channel value as the features take it (see FrameFeatures' constructor): a non-finite value
// counts as 0; with `wrap`, one of a turn or more is brought within one turn (fmod: exactly the
// same angle, so the same rotation); raw, clamped to +-1e15 degrees.
double sanitised_angle(double value, bool wrap) {
  double feature = std::isfinite(value) ? value : 0.0;
  // (fmod returns a value within one turn unchanged; skipping the call for those is the
  // same result at a fraction of the cost on long clips.)
  if (wrap) {
    if (!(std::abs(feature) < 360.0)) feature = std::fmod(feature, 360.0);
  } else {
    feature = std::clamp(feature, -1e15, 1e15);
  }
  return feature;
}

// Eq. 1's per-feature differences of two rows, d[k] = a[k] - b[k], wrapped (wrap_degrees) when
// `wrap`: the same values as taking wrap_degrees of each difference, with the range test for all
// of them first (branch-free, so vectorisable) and the wrap's call only for a row that needs one
// (after the time unwrapping, almost none do).
void feature_differences(const double* a, const double* b, std::size_t count, bool wrap, double* d) {
  std::size_t k = 0;
  bool in_range = true;
#if defined(__SSE2__)
  // Two at a time: the same subtractions, and the range test as a mask (a NaN fails it).
  const __m128d low = _mm_set1_pd(-180.0), high = _mm_set1_pd(180.0);
  __m128d all_in = _mm_castsi128_pd(_mm_set1_epi32(-1));
  for (; k + 2 <= count; k += 2) {
    const __m128d difference = _mm_sub_pd(_mm_loadu_pd(a + k), _mm_loadu_pd(b + k));
    _mm_storeu_pd(d + k, difference);
    all_in = _mm_and_pd(all_in, _mm_and_pd(_mm_cmpgt_pd(difference, low), _mm_cmple_pd(difference, high)));
  }
  in_range = _mm_movemask_pd(all_in) == 3;
#endif
  for (; k < count; ++k) {
    d[k] = a[k] - b[k];
    in_range &= (d[k] > -180.0) & (d[k] <= 180.0);
  }
  if (!wrap || in_range) return;
  for (k = 0; k < count; ++k) d[k] = wrap_degrees(d[k]);
}

// || a_t - b_t ||^2 of one joint from its features' differences: joint_squared_norm's products,
// added in the same order.
double squared_norm_of_differences(const double* d, int count) {
  if (count == 3) return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double squared = 0.0;
  for (int k = 0; k < count; ++k) squared += d[k] * d[k];
  return squared;
}

// Differences of up to this many features go on the stack (CMU's skeletons have under 100);
// wider rows take the joint-by-joint norm.
constexpr std::size_t kDifferenceBlock = 512;

}  // namespace

FrameFeatures::FrameFeatures(const base::MotionData& motion, AngleDifference difference, int first_frame,
                             FrameMetric metric)
    : first_frame_(std::clamp(first_frame, 0, motion.frame_count())),
      source_frames_(motion.frame_count()),
      source_channels_(motion.channel_count()),
      source_joints_(motion.joints.size()),
      wrap_(metric == FrameMetric::Euler && difference == AngleDifference::Wrapped),
      metric_(metric) {
  // Features grouped joint by joint (X, Y, Z columns of each joint in turn), so a joint's triple
  // is contiguous.
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const base::JointChannels& joint = motion.joints[j];
    const int offset = static_cast<int>(columns_.size());
    for (int column : joint.rotation_column)
      if (column >= 0 && column < motion.channel_count()) columns_.push_back(column);
    int count = static_cast<int>(columns_.size()) - offset;
    if (count > 0 && metric_ == FrameMetric::Rotation) {
      // Eq. 1, rotation reading: the joint's quaternion (w, x, y, z), 4 features that all name
      // its first rotation column.
      const int first_column = *std::min_element(columns_.begin() + offset, columns_.end());
      columns_.resize(static_cast<std::size_t>(offset));
      columns_.insert(columns_.end(), 4, first_column);
      count = 4;
    }
    if (count > 0) groups_.push_back({static_cast<int>(j), offset, count});
  }
  const Eigen::Index frames = motion.channels.rows() - first_frame_;
  values_.resize(frames, static_cast<Eigen::Index>(columns_.size()));
  adjacent_norms_.resize(std::max<Eigen::Index>(frames - 1, 0), static_cast<Eigen::Index>(groups_.size()));
  // Each joint's norm between frames f - 1 and f, once both rows are final (Euler: the squared
  // norms, then their roots two at a time).
  const auto adjacent_norms_to = [&](Eigen::Index f) {
    double* norms = adjacent_norms_.row(f - 1).data();
    if (metric_ != FrameMetric::Rotation && columns_.size() <= kDifferenceBlock) {
      double differences[kDifferenceBlock];
      feature_differences(values_.row(f - 1).data(), values_.row(f).data(), columns_.size(), wrap_, differences);
      for (std::size_t g = 0; g < groups_.size(); ++g)
        norms[g] = squared_norm_of_differences(differences + groups_[g].offset, groups_[g].count);
      square_roots(norms, groups_.size());
      return;
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const double* a = values_.row(f - 1).data() + groups_[g].offset;
      const double* b = values_.row(f).data() + groups_[g].offset;
      norms[g] = metric_ == FrameMetric::Rotation ? rotation_group_norm(a, b)
                                                   : joint_squared_norm(a, b, groups_[g].count, wrap_);
    }
    if (metric_ != FrameMetric::Rotation) square_roots(norms, groups_.size());
  };
  if (metric_ == FrameMetric::Rotation) {
    // Eq. 1, rotation reading: each joint's rotation composed from its channels as BVH does
    // (euler_quaternion, the values sanitised as the Euler features' are), scaled by
    // kQuaternionFeatureScale so that the per-feature standard deviations of the split rule,
    // O_s (Eq. 4) and the run split's sums of squares stay in degree-like units. Sign-continuous
    // along time (q and -q are one rotation: each frame takes the sign whose dot product with
    // the previous frame's is >= 0; frame 0 the one with w >= 0), so that the plain mean of a
    // run of frames lies near its members' rotations: a centre is that mean, which the group
    // norm reads as its normalised quaternion mean.
    for (Eigen::Index f = 0; f < frames; ++f)
      for (const Group& group : groups_) {
        const base::JointChannels& joint = motion.joints[static_cast<std::size_t>(group.joint)];
        const int axes = std::clamp(joint.rotation_count, 0, 3);
        std::array<double, 3> angles{};
        for (int k = 0; k < axes; ++k) {
          const int column = joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])];
          if (column >= 0 && column < motion.channel_count())
            angles[static_cast<std::size_t>(k)] = sanitised_angle(motion.channels(first_frame_ + f, column), true);
        }
        const Eigen::Quaterniond q = euler_quaternion(joint.rotation_order, axes, angles.data());
        Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
        v *= kQuaternionFeatureScale;
        const double along = f > 0 ? Eigen::Map<const Eigen::Vector4d>(values_.row(f - 1).data() + group.offset).dot(v)
                                   : v[0];
        if (along < 0.0) v = -v;
        Eigen::Map<Eigen::Vector4d> stored(values_.row(f).data() + group.offset);
        stored = v;
      }
    for (Eigen::Index f = 1; f < frames; ++f) adjacent_norms_to(f);
  } else {
    // A non-finite channel value (which a reader should have refused) counts as 0, and huge
    // ones are brought into range (wrapped: the same angle within one turn, exactly, by fmod;
    // raw: clamped to +-1e15 degrees), so that no sum of squares overflows and no NaN reaches
    // the sort of Eq. 2 or the cluster statistics.
    // With wrapped differences, every angle is then unwrapped along time (each step taken as its
    // wrapped value). Every wrapped difference stays the same (the values change by whole turns
    // only), and the mean of a run of frames is then the mean of a continuous curve: cluster
    // centres across a +-180 crossing (CMU's Euler flips) come out between their frames.
    // One pass, frame by frame: a frame's unwrapping and norms read only the previous frame's
    // final row, still in cache (three passes over the clip's features were a fifth of the time
    // of ISODATA on 01_01).
    // Both steps test a whole row first, branch-free, and take the per-value path (fmod, the
    // wrap's call) only for a row that needs it: the same values, without a branch per value.
    const double plain_limit = wrap_ ? 360.0 : 1e15;  // sanitised_angle keeps |value| below it
    const std::size_t width = columns_.size();
    std::vector<double> steps(width);
    for (Eigen::Index f = 0; f < frames; ++f) {
      double* row = values_.row(f).data();
      const double* channels = motion.channels.row(first_frame_ + f).data();
      bool plain = true;
      for (std::size_t c = 0; c < width; ++c) {
        row[c] = channels[columns_[c]];
        plain &= std::abs(row[c]) < plain_limit;  // false for NaN and infinities too
      }
      if (!plain)
        for (std::size_t c = 0; c < width; ++c)
          row[c] = sanitised_angle(motion.channels(first_frame_ + f, columns_[c]), wrap_);
      if (f == 0) continue;
      const double* previous = values_.row(f - 1).data();
      if (wrap_) {
        feature_differences(row, previous, width, true, steps.data());
        for (std::size_t c = 0; c < width; ++c) row[c] = previous[c] + steps[c];
      }
      adjacent_norms_to(f);
    }
  }
}

bool FrameFeatures::describes(const base::MotionData& motion, AngleDifference difference, int first_frame,
                              FrameMetric metric) const {
  const bool same_difference = metric == FrameMetric::Rotation || difference == angle_difference();
  return metric == metric_ && same_difference && std::clamp(first_frame, 0, motion.frame_count()) == first_frame_ &&
         motion.frame_count() == source_frames_ && motion.channel_count() == source_channels_ &&
         motion.joints.size() == source_joints_;
}

FrameDistance::FrameDistance(const base::MotionData& motion, std::vector<double> weights, AngleDifference difference,
                             FrameMetric metric)
    : features_(std::make_shared<const FrameFeatures>(motion, difference, 0, metric)), weights_(std::move(weights)) {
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
  rotation_ = features_->metric() == FrameMetric::Rotation;
  for (const FrameFeatures::Group& group : features_->groups()) {
    const double weight = weights_[static_cast<std::size_t>(group.joint)];
    weighted_groups_.push_back({group.offset, group.count, weight});
    if (weight != 0.0) nonzero_groups_.push_back({group.offset, group.count, weight});
    for (int k = 0; k < group.count; ++k) feature_weights_.push_back(weight);
  }
}

void square_roots(double* values, std::size_t count) {
  std::size_t k = 0;
#if defined(__SSE2__)
  for (; k + 2 <= count; k += 2) _mm_storeu_pd(values + k, _mm_sqrt_pd(_mm_loadu_pd(values + k)));
#endif
  for (; k < count; ++k) values[k] = std::sqrt(values[k]);
}

double FrameDistance::euler_sum(const double* a, const double* b, bool weighted) const {
  // Eq. 1 over the joints that count (weighted: those of w_t != 0) in three passes: their
  // squared norms into a block on the stack, the block's roots two at a time, then the sum of
  // w_t * norm in joint order (the same products added in the same order as one loop). In one
  // loop the roots were one at a time and the running total lived across the rare calls of the
  // norm (a wrap's fmod, sqrt's errno path), which clobber every SSE register, so the compiler
  // kept it in memory: a store and a reload per joint on the sum's chain.
  const std::vector<WeightedGroup>& groups = weighted ? nonzero_groups_ : weighted_groups_;
  constexpr std::size_t kBlock = 64;
  double norms[kBlock];
  double total = 0.0;
  const std::size_t width = feature_weights_.size();
  if (width <= kDifferenceBlock) {
    // Every feature's difference first (feature_differences: no branch per value), then the
    // same three passes over the block's norms.
    double differences[kDifferenceBlock];
    feature_differences(a, b, width, wrap_, differences);
    for (std::size_t begin = 0; begin < groups.size(); begin += kBlock) {
      const std::size_t count = std::min(kBlock, groups.size() - begin);
      const WeightedGroup* block = groups.data() + begin;
      for (std::size_t g = 0; g < count; ++g)
        norms[g] = squared_norm_of_differences(differences + block[g].offset, block[g].count);
      square_roots(norms, count);
      for (std::size_t g = 0; g < count; ++g) total += (weighted ? block[g].weight : 1.0) * norms[g];
    }
    return total;
  }
  for (std::size_t begin = 0; begin < groups.size(); begin += kBlock) {
    const std::size_t count = std::min(kBlock, groups.size() - begin);
    const WeightedGroup* block = groups.data() + begin;
    for (std::size_t g = 0; g < count; ++g)
      norms[g] = joint_squared_norm(a + block[g].offset, b + block[g].offset, block[g].count, wrap_);
    square_roots(norms, count);
    for (std::size_t g = 0; g < count; ++g) total += (weighted ? block[g].weight : 1.0) * norms[g];
  }
  return total;
}

double FrameDistance::rotation_sum(const double* a, const double* b, bool weighted) const {
  double total = 0.0;
  for (const WeightedGroup& group : weighted_groups_) {
    if (weighted && group.weight == 0.0) continue;
    total += (weighted ? group.weight : 1.0) * rotation_group_norm(a + group.offset, b + group.offset);
  }
  return total;
}

std::vector<double> FrameDistance::adjacent_differences() const {
  const base::ChannelMatrix& norms = features_->adjacent_norms();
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
