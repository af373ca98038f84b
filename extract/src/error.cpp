#include "keyscope/extract/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace keyscope::extract {

namespace {

// Eq. 7 over `columns`; a frame whose reuse flag is set takes previous->per_frame's term.
ChannelError channel_error_reusing(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                                   const std::vector<int>& columns, const ChannelError* previous,
                                   const std::vector<char>* reuse, base::WorkerPool* workers) {
  if (reconstructed.rows() != original.channels.rows() ||
      reconstructed.cols() != original.channels.cols())
    throw std::invalid_argument("reconstruction has " + std::to_string(reconstructed.rows()) + "x" +
                                std::to_string(reconstructed.cols()) + " values, the clip " +
                                std::to_string(original.channels.rows()) + "x" +
                                std::to_string(original.channels.cols()));
  for (int column : columns)
    if (column < 0 || column >= original.channel_count())
      throw std::invalid_argument("channel column " + std::to_string(column) + " out of range");

  ChannelError error;
  error.columns = columns;
  const int frames = original.frame_count();
  error.per_frame.assign(static_cast<std::size_t>(frames), 0.0);
  // Each frame's sum on any thread, then the total in frame order.
  base::for_each_block(workers, static_cast<std::size_t>(frames), 256, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      if (reuse != nullptr && (*reuse)[f]) {
        error.per_frame[f] = previous->per_frame[f];
        continue;
      }
      const double* q = original.channels.row(static_cast<Eigen::Index>(f)).data();
      const double* r = reconstructed.row(static_cast<Eigen::Index>(f)).data();
      double sum = 0.0;
      for (int column : columns) sum += (q[column] - r[column]) * (q[column] - r[column]);
      error.per_frame[f] = sum;
    }
  });
  for (const double sum : error.per_frame) error.sum_squared += sum;
  // Eq. 7. An exact reconstruction (or an empty clip) has no finite logarithm: -infinity.
  error.eq7 = (frames > 0 && error.sum_squared > 0.0)
                  ? std::log10(error.sum_squared / static_cast<double>(frames))
                  : -std::numeric_limits<double>::infinity();
  return error;
}

}  // namespace

ChannelError channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                           const std::vector<int>& columns, base::WorkerPool* workers) {
  return channel_error_reusing(original, reconstructed, columns, nullptr, nullptr, workers);
}

ChannelError rotation_channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                                    const ChannelError& previous, const std::vector<char>& reuse,
                                    base::WorkerPool* workers) {
  const auto frames = static_cast<std::size_t>(original.frame_count());
  if (previous.per_frame.size() != frames || reuse.size() != frames)
    throw std::invalid_argument("the error to reuse covers " + std::to_string(previous.per_frame.size()) +
                                " frames and the reuse flags " + std::to_string(reuse.size()) + ", the clip " +
                                std::to_string(frames));
  return channel_error_reusing(original, reconstructed, original.rotation_columns(), &previous, &reuse, workers);
}

ChannelError rotation_channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                                    base::WorkerPool* workers) {
  return channel_error(original, reconstructed, original.rotation_columns(), workers);
}

PositionError position_error(const base::ChannelMatrix& original_positions,
                             const base::ChannelMatrix& reconstructed_positions, double units_to_cm,
                             base::WorkerPool* workers) {
  if (original_positions.rows() != reconstructed_positions.rows() ||
      original_positions.cols() != reconstructed_positions.cols())
    throw std::invalid_argument("position matrices differ in shape");
  if (original_positions.cols() % 3 != 0)
    throw std::invalid_argument("position matrix has " + std::to_string(original_positions.cols()) +
                                " columns, not a multiple of 3");
  PositionError error;
  error.units_to_cm = units_to_cm;
  const auto frames = static_cast<std::size_t>(original_positions.rows());
  const auto points = static_cast<std::size_t>(original_positions.cols() / 3);
  error.per_frame_mean.assign(frames, 0.0);
  error.per_frame_max.assign(frames, 0.0);
  error.per_joint_mean.assign(points, 0.0);
  error.per_joint_max.assign(points, 0.0);
  if (frames == 0 || points == 0) return error;

  // Every distance and each frame's sum and maximum on any thread (rows of `distances` and
  // `frame_sums` are the frame's own); then the sums over frames, in frame order.
  base::ChannelMatrix distances(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(points));
  std::vector<double> frame_sums(frames, 0.0);
  base::for_each_block(workers, frames, 256, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const double* a = original_positions.row(static_cast<Eigen::Index>(f)).data();
      const double* b = reconstructed_positions.row(static_cast<Eigen::Index>(f)).data();
      double* row = distances.row(static_cast<Eigen::Index>(f)).data();
      for (std::size_t p = 0; p < points; ++p) {
        const double dx = a[3 * p] - b[3 * p];
        const double dy = a[3 * p + 1] - b[3 * p + 1];
        const double dz = a[3 * p + 2] - b[3 * p + 2];
        row[p] = dx * dx + dy * dy + dz * dz;
      }
      // The roots of the whole row at once (Eigen: two per instruction; sqrt is correctly
      // rounded either way, so the same distances as one std::sqrt each).
      Eigen::Map<Eigen::ArrayXd> distance(row, static_cast<Eigen::Index>(points));
      distance = distance.sqrt();
      double frame_sum = 0.0;
      double frame_max = 0.0;
      for (std::size_t p = 0; p < points; ++p) {
        frame_sum += row[p];
        frame_max = std::max(frame_max, row[p]);
      }
      frame_sums[f] = frame_sum;
      error.per_frame_mean[f] = frame_sum / static_cast<double>(points);
      error.per_frame_max[f] = frame_max;
    }
  });
  double total = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    const double* row = distances.row(static_cast<Eigen::Index>(f)).data();
    for (std::size_t p = 0; p < points; ++p) {
      error.per_joint_mean[p] += row[p];
      error.per_joint_max[p] = std::max(error.per_joint_max[p], row[p]);
    }
    error.max = std::max(error.max, error.per_frame_max[f]);
    total += frame_sums[f];
  }
  for (double& m : error.per_joint_mean) m /= static_cast<double>(frames);
  error.mean = total / static_cast<double>(frames * points);
  return error;
}

}  // namespace keyscope::extract
