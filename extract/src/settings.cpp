#include "keyscope/extract/settings.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace keyscope::extract {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::vector<std::string> Settings::validate() const {
  std::vector<std::string> problems;
  auto positive = [&](double value, const char* name, const char* meaning) {
    if (!std::isfinite(value) || value <= 0.0)
      problems.push_back(std::string(name) + " must be a finite number > 0 (" + meaning + "), got " +
                         number(value));
  };
  positive(reference_rate_hz, "reference_rate_hz", "the frame rate Eq. 3 is stated for, Hz");
  positive(frames_per_cluster, "frames_per_cluster", "N / K of Eq. 3, frames");
  positive(min_cluster_frames, "min_cluster_frames", "O_N, frames");
  if (std::isnan(pose_window_seconds) || pose_window_seconds <= 0.0)
    problems.push_back("pose_window_seconds must be a number > 0 (the pose-space candidate window, seconds; "
                       "inf: every cluster), got " + number(pose_window_seconds));
  if (max_merges_per_iteration < 0)
    problems.push_back("max_merges_per_iteration (L) must be >= 0 (0: half the count), got " +
                       std::to_string(max_merges_per_iteration));
  if (skip_leading_frames < 0)
    problems.push_back("skip_leading_frames must be >= 0, got " + std::to_string(skip_leading_frames));
  if (max_iterations < 0)
    problems.push_back("max_iterations (I) must be >= 0 (0: Eq. 6), got " +
                       std::to_string(max_iterations));
  if (weights == WeightScheme::Custom) {
    if (!std::isfinite(unnamed_weight) || unnamed_weight < 0.0)
      problems.push_back("unnamed_weight must be a finite number >= 0, got " + number(unnamed_weight));
    for (std::size_t j = 0; j < joint_weight_values.size(); ++j)
      if (!std::isfinite(joint_weight_values[j]) || joint_weight_values[j] < 0.0)
        problems.push_back("weight of joint #" + std::to_string(j) + " must be a finite number >= 0, got " +
                           number(joint_weight_values[j]));
    std::set<std::string> seen;
    for (const auto& [name, weight] : custom_weights) {
      if (!std::isfinite(weight) || weight < 0.0)
        problems.push_back("weight of joint '" + name + "' must be a finite number >= 0, got " +
                           number(weight));
      if (!seen.insert(name).second) problems.push_back("joint '" + name + "' is weighted twice");
    }
  } else if (!custom_weights.empty() || !joint_weight_values.empty()) {
    problems.push_back("custom weights given but weights is not 'custom'");
  }
  return problems;
}

// In each enum's declaration order (words.hpp).
template <>
std::span<const std::string_view> words<WeightScheme>() {
  static constexpr std::string_view list[] = {"hierarchy", "equal", "custom"};
  return list;
}
template <>
std::span<const std::string_view> words<AngleDifference>() {
  static constexpr std::string_view list[] = {"wrapped", "raw"};
  return list;
}
template <>
std::span<const std::string_view> words<FrameMetric>() {
  static constexpr std::string_view list[] = {"euler", "rotation"};
  return list;
}
template <>
std::span<const std::string_view> words<Dispersion>() {
  static constexpr std::string_view list[] = {"within", "variance", "printed"};
  return list;
}
template <>
std::span<const std::string_view> words<InitialClasses>() {
  static constexpr std::string_view list[] = {"centre", "adjacent"};
  return list;
}
template <>
std::span<const std::string_view> words<ClusterSpace>() {
  static constexpr std::string_view list[] = {"runs", "pose"};
  return list;
}
template <>
std::span<const std::string_view> words<RateScaling>() {
  static constexpr std::string_view list[] = {"per-second", "per-frame"};
  return list;
}
template <>
std::span<const std::string_view> words<ThresholdUpdate>() {
  static constexpr std::string_view list[] = {"static", "dynamic"};
  return list;
}

std::string_view to_string(WeightScheme v) { return word_of(v); }
std::string_view to_string(AngleDifference v) { return word_of(v); }
std::string_view to_string(FrameMetric v) { return word_of(v); }
std::string_view to_string(Dispersion v) { return word_of(v); }
std::string_view to_string(InitialClasses v) { return word_of(v); }
std::string_view to_string(ClusterSpace v) { return word_of(v); }
std::string_view to_string(RateScaling v) { return word_of(v); }
std::string_view to_string(ThresholdUpdate v) { return word_of(v); }

}  // namespace keyscope::extract
