#include "keyscope/extract/tpose.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace keyscope::extract {

bool first_frame_is_tpose(const Eigen::Ref<const base::ChannelMatrix>& channels,
                          const std::vector<int>& rotation_columns) {
  const Eigen::Index frames = channels.rows();
  if (frames < 3) return false;
  std::vector<Eigen::Index> columns;
  for (int column : rotation_columns)
    if (column >= 0 && column < channels.cols()) columns.push_back(column);
  if (columns.empty()) return false;

  // The added pose is written by hand: whole degrees, mostly zero.
  std::size_t zeros = 0;
  for (Eigen::Index column : columns) {
    const double value = channels(0, column);
    if (!std::isfinite(value) || value != std::round(value)) return false;
    zeros += value == 0.0 ? 1 : 0;
  }
  if (2 * zeros < columns.size()) return false;

  // And it does not belong to the motion: the step into frame 1 is more than twice any later
  // step. A step is the mean change over the rotation channels (each modulo 360, so that an
  // Euler angle wrapping from 179 to -179 counts as 2 degrees), the largest tenth of the changes
  // left out (rounded down: none below 10 channels; 9 of the CMU skeleton's 93, three joints'
  // triples). The change from the T-pose moves the whole body, so trimming barely lowers it; a
  // later marker glitch (one joint turning 164 degrees in one frame and back) or a fast kick (one
  // leg) is trimmed away instead of outgrowing half of it.
  const std::size_t kept = columns.size() - columns.size() / 10;
  std::vector<double> changes(columns.size());
  const auto step = [&](Eigen::Index from) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      changes[c] = std::abs(std::remainder(channels(from + 1, columns[c]) - channels(from, columns[c]), 360.0));
    std::nth_element(changes.begin(), changes.begin() + static_cast<std::ptrdiff_t>(kept - 1), changes.end());
    double sum = 0.0;
    for (std::size_t c = 0; c < kept; ++c) sum += changes[c];
    return sum / static_cast<double>(kept);
  };
  const double first_step = step(0);
  for (Eigen::Index frame = 1; frame + 1 < frames; ++frame)
    if (!(first_step > 2.0 * step(frame))) return false;
  return true;
}

int leading_tpose_frames(const base::MotionData& motion) {
  return first_frame_is_tpose(motion.channels, motion.rotation_columns()) ? 1 : 0;
}

template <>
std::span<const std::string_view> words<LeadingTPose>() {
  static constexpr std::string_view list[] = {"auto", "keep", "skip"};
  return list;
}

std::string_view to_string(LeadingTPose v) { return word_of(v); }

int leading_frames_to_skip(const base::MotionData& motion, LeadingTPose handling) {
  switch (handling) {
    case LeadingTPose::Auto: return leading_tpose_frames(motion);
    case LeadingTPose::Keep: return 0;
    case LeadingTPose::Skip: return motion.frame_count() > 1 ? 1 : 0;
  }
  return 0;
}

}  // namespace keyscope::extract
