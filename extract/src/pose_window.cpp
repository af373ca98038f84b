// Pose space's reassignment (§6 reading): every frame to its nearest centre among the clusters
// of its temporal window, and that window in frames (isodata_detail.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "isodata_detail.hpp"

namespace keyscope::extract::detail {

int pose_window_frames(int frames, double frame_time, const Settings& settings) {
  if (frames <= 0) return 1;
  const double seconds_per_frame = (std::isfinite(frame_time) && frame_time > 0.0)
                                       ? frame_time
                                       : 1.0 / settings.reference_rate_hz;
  const double window = std::round(settings.pose_window_seconds / seconds_per_frame);
  if (!(window < static_cast<double>(frames))) return frames;  // also +inf (and NaN)
  return std::max(1, static_cast<int>(window));
}

// §6 reading (paper-notes.md §6, docs/paper-readings.md §6): classic ISODATA gives every frame to
// its nearest centre over all clusters, N x clusters distances per iteration, and the count
// (~K = N/25) grows with N. Here frame f chooses only among the clusters that have a member in
// frames f-W .. f+W (its own cluster is always one): at most 2W + 1 candidates, found by sliding
// the window along the frames with a member count per cluster and the list of clusters whose
// count is > 0. Ties: the lower cluster index, as in the exhaustive scan, so with W >= N - 1 the
// result is exactly the exhaustive one. Poses repeated further apart than W stay in separate
// clusters (the merge rule joins only clusters adjacent in frame order).
std::vector<int> nearest_centre_in_window(const FrameDistance& distance, const std::vector<int>& cluster,
                                          const base::ChannelMatrix& centres, int window_frames) {
  const int n = static_cast<int>(cluster.size());
  const int window = std::clamp(window_frames, 0, std::max(0, n));
  const auto clusters = static_cast<std::size_t>(centres.rows());
  std::vector<int> in_window(clusters, 0);  // members of each cluster among the window's frames
  std::vector<int> position(clusters, -1);  // index in `active`, -1: no member in the window
  std::vector<int> active;                  // clusters with in_window > 0 (unordered)
  const auto enter = [&](int c) {
    const auto i = static_cast<std::size_t>(c);
    if (in_window[i]++ == 0) {
      position[i] = static_cast<int>(active.size());
      active.push_back(c);
    }
  };
  const auto leave = [&](int c) {
    const auto i = static_cast<std::size_t>(c);
    if (--in_window[i] == 0) {
      const int moved = active.back();
      active[static_cast<std::size_t>(position[i])] = moved;
      position[static_cast<std::size_t>(moved)] = position[i];
      active.pop_back();
      position[i] = -1;
    }
  };
  std::vector<int> next(cluster.size());
  int entered = 0;  // frames [0, entered) have entered the window
  int left = 0;     // frames [0, left) have left it
  for (int f = 0; f < n; ++f) {
    while (entered < n && entered - f <= window) enter(cluster[static_cast<std::size_t>(entered++)]);
    while (f - left > window) leave(cluster[static_cast<std::size_t>(left++)]);
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const int c : active) {
      const double d = distance(distance.row(f), centres.row(c).data());
      if (d < best_distance || (d == best_distance && best >= 0 && c < best)) {
        best_distance = d;
        best = c;
      }
    }
    // No finite distance at all (only for non-finite features): the frame stays where it is.
    next[static_cast<std::size_t>(f)] = best >= 0 ? best : cluster[static_cast<std::size_t>(f)];
  }
  return next;
}

}  // namespace keyscope::extract::detail
