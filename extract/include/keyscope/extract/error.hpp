#pragma once
// Reconstruction error: the paper's Eq. 7 over channels and the world joint position error.
// Stable API (see reconstruct.hpp).

#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/base/parallel.hpp"

namespace keyscope::extract {

struct ChannelError {
  // Eq. 7: E = log10( sum over frames n and the covered channels c of (Q - Q')^2 / N ), N the
  // frame count. -infinity when the reconstruction is exact (sum 0); NaN never.
  double eq7 = 0.0;
  double sum_squared = 0.0;          // the sum inside the log, in degrees^2 for rotation channels
  std::vector<double> per_frame;     // per frame n: sum over covered channels of (Q - Q')^2
  std::vector<int> columns;          // the channels covered, in column order
};

// Eq. 7 over the rotation channels (MotionData::rotation_columns(): every joint's Euler angle
// channels in degrees; root translation excluded), which is how Table 1's 2.8-3.8 range comes
// out (docs/paper-readings.md §8). The difference is the raw channel difference, as printed.
// With `workers`, the frames are shared among its threads and the sums taken in frame order
// after: the same numbers bit for bit (parallel.hpp); likewise for the other two.
ChannelError rotation_channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                                    base::WorkerPool* workers = nullptr);

// Eq. 7 over any chosen columns (sorted, in range).
ChannelError channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                           const std::vector<int>& columns, base::WorkerPool* workers = nullptr);

// Eq. 7 as rotation_channel_error, with the frames f where reuse[f] is set taken from
// previous.per_frame (an error of the same clip and columns whose reconstruction is this one's
// at those frames; their rows of `reconstructed` are never read). The same numbers bit for bit:
// a frame's term is its own, the sum is taken in frame order either way. Throws
// std::invalid_argument when `previous` or `reuse` does not cover every frame.
ChannelError rotation_channel_error(const base::MotionData& original, const base::ChannelMatrix& reconstructed,
                                    const ChannelError& previous, const std::vector<char>& reuse,
                                    base::WorkerPool* workers = nullptr);

struct PositionError {
  // Euclidean distance between original and reconstructed world position of each point, in the
  // clip's units (the *_cm fields multiply by units_to_cm).
  double mean = 0.0;                      // over all frames and points
  double max = 0.0;                       // over all frames and points
  std::vector<double> per_frame_mean;     // per frame: mean over points
  std::vector<double> per_frame_max;      // per frame: max over points
  std::vector<double> per_joint_mean;     // per point: mean over frames
  std::vector<double> per_joint_max;      // per point: max over frames
  double units_to_cm = 1.0;
  double mean_cm() const { return mean * units_to_cm; }
  double max_cm() const { return max * units_to_cm; }
};

// World joint position error from position matrices (frames x 3*points, x y z of each point in
// turn), as forward kinematics gives them; extract/ does no kinematics itself. Throws
// std::invalid_argument when the shapes differ or the column count is not a multiple of 3.
PositionError position_error(const base::ChannelMatrix& original_positions,
                             const base::ChannelMatrix& reconstructed_positions, double units_to_cm = 1.0,
                             base::WorkerPool* workers = nullptr);

}  // namespace keyscope::extract
