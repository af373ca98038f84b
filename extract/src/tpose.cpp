#include "keyscope/extract/tpose.hpp"

#include <algorithm>
#include <cmath>

namespace keyscope::extract {

bool first_frame_is_tpose(const Eigen::Ref<const ChannelMatrix>& channels, const std::vector<int>& rotation_columns) {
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

  // And it does not belong to the motion: the step into frame 1 dwarfs every later one.
  const auto step = [&](Eigen::Index from) {
    double sum = 0.0;
    for (Eigen::Index column : columns)
      sum += std::abs(std::remainder(channels(from + 1, column) - channels(from, column), 360.0));
    return sum / static_cast<double>(columns.size());
  };
  double largest_later_step = 0.0;
  for (Eigen::Index frame = 1; frame + 1 < frames; ++frame) largest_later_step = std::max(largest_later_step, step(frame));
  return step(0) > 2.0 * largest_later_step;
}

int leading_tpose_frames(const MotionData& motion) {
  return first_frame_is_tpose(motion.channels, motion.rotation_columns()) ? 1 : 0;
}

}  // namespace keyscope::extract
