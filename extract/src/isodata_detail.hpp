#pragma once
// ISODATA's mechanism, apart from the iteration loop and the paper's split and merge rules
// (isodata.cpp): step 3's initial classes (initial_classes.cpp), a cluster and its statistics
// (cluster_statistics.cpp) in rows of a recycling pool (row_pool.cpp), and the temporal window
// of pose-space reassignment (pose_window.cpp). Not public: the library's users call
// extract_isodata (isodata.hpp); tests reach this header with extract/src on their include path.

#include <cstddef>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract::detail {

// ---- step 3 (initial_classes.cpp) ---------------------------------------------------------

// Step 3 (§3): the class of every frame, classes numbered in frame order from 0, by one scan in
// frame order. InitialClasses::AdjacentCut: frame f starts a class when dif[f - 1] >= D_T;
// CentreScan: when its distance to the running mean of the current class is >= D_T. Either way
// a distance of 0 never starts a class, so a constant clip (D_T = 0) is one class rather than N.
// `dif` is FrameDistance::adjacent_differences(); the centre scan shares its frames among
// `workers` (centre_scan_starts), the same classes on any number of threads.
std::vector<int> initial_classes(const FrameDistance& distance, const std::vector<double>& dif, double D_T,
                                 InitialClasses rule, base::WorkerPool* workers);
// The centre scan's class starts (1: frame f starts a class; frame 0 always does).
std::vector<char> centre_scan_starts(const FrameDistance& distance, double D_T, base::WorkerPool* workers);

// ---- the statistics pool (row_pool.cpp) ---------------------------------------------------

// Rows of `width` doubles in one allocation that grows by doubling, handed out by index and
// recycled last in, first out once released. The first allocation is `first_capacity` rows;
// its pages are touched only as rows are used. A row's index stays valid until it is released;
// its address until the pool grows.
class RowPool {
 public:
  RowPool(int width, std::size_t first_capacity) : width_(static_cast<std::size_t>(width)), first_capacity_(first_capacity) {}
  int acquire();
  void release(int row);
  double* row(int index) const { return rows_.get() + static_cast<std::size_t>(index) * width_; }
  std::size_t capacity() const { return capacity_; }  // rows allocated
  std::size_t handed_out() const { return count_ - free_.size(); }

 private:
  std::size_t width_;
  std::size_t first_capacity_;
  std::unique_ptr<double[]> rows_;
  std::size_t capacity_ = 0;
  std::size_t count_ = 0;   // rows ever handed out (the used part of the allocation)
  std::vector<int> free_;   // released rows, for reuse
};

// ---- a cluster and its statistics (cluster_statistics.cpp) --------------------------------

// One cluster. Its members are the run [first, last) of consecutive frames (always in
// ClusterSpace::Runs, and in pose space until frames move) or, when `members` is not empty, that
// sorted list (first = its front, last = its back + 1). A run costs no allocation: the synthetic
// hour-long clip starts with about one class per frame, and a frame list per cluster made malloc
// and page faults the bulk of the time there.
struct Cluster {
  int first = 0;
  int last = 0;
  std::vector<int> members;  // empty for a run
  int slot = -1;             // row of ClusterStatistics' pool; -1: none (one frame)
  double dispersion = 0.0;   // mean Eq. 1 distance of the members to the centre (lazy)
  bool dispersion_valid = false;
  double max_std = 0.0;      // largest per-feature standard deviation ("along each axis")
  int widest = 0;            // the feature of max_std
  bool spread_valid = false;  // max_std and widest are of the current row (lazy: only §5 rule (1) reads them)
  bool stale = true;         // statistics to recompute (new or changed members)

  bool is_run() const { return members.empty(); }
  int size() const { return is_run() ? last - first : static_cast<int>(members.size()); }
  // `frames` sorted; stored as a run when they are consecutive.
  void assign(std::vector<int> frames) {
    first = frames.empty() ? 0 : frames.front();
    last = frames.empty() ? 0 : frames.back() + 1;
    if (last - first == static_cast<int>(frames.size())) frames.clear();
    members = std::move(frames);
  }
  // The members of `other` join this cluster's (the two share no frame); `other` keeps its own.
  void add_members(const Cluster& other);
  template <typename Visit>
  void for_each_frame(Visit&& visit) const {
    if (is_run()) {
      for (int f = first; f < last; ++f) visit(f);
    } else {
      for (int f : members) visit(f);
    }
  }
};

// The statistics of clusters of a clip's Eq. 1 features, R = distance.dimension() values each:
// per feature the sum and the sum of squares over the members (so that a merge updates centre
// and spread in O(R) without a pass over the frames), and the centre; kept as one row
// [sum | sum2 | centre] of 3R values. A single frame has no stored row: its row is the
// accumulation over its one frame, (0 + x) and (0 + x^2), bit for bit what a stored row would
// hold (fill_row), computed into the caller's `scratch` (3R values) when asked for. The others
// keep theirs in a RowPool that recycles the rows of merged and split clusters: every stored
// row belongs to a cluster of two or more frames (one more for a moment inside merge), so
// N/2 + 1 rows suffice, one allocation instead of three vectors per cluster.
class ClusterStatistics {
 public:
  static constexpr int kImplicitFrames = 1;  // clusters this small keep no row

  ClusterStatistics(const FrameDistance& distance, int frames);

  int dimension() const { return dims_; }
  // The row of `cluster`: its stored row, or computed into `scratch` when it has none.
  const double* stats(const Cluster& cluster, double* scratch) const {
    if (cluster.slot >= 0) return pool_.row(cluster.slot);
    fill_row(cluster, scratch);
    return scratch;
  }
  // The centre of `cluster` (a single frame's into `scratch`, 3R values, without its sums: the
  // gaps of every merge step ask for the centres of the single frames).
  const double* centre(const Cluster& cluster, double* scratch) const {
    if (cluster.slot >= 0) return pool_.row(cluster.slot) + 2 * dims_;
    if (cluster.size() == 1) return single_frame_centre(cluster.first, scratch + 2 * dims_);
    return stats(cluster, scratch) + 2 * dims_;
  }

  // Gives a stale cluster a stored row when it is large enough, takes it back when not. One
  // cluster at a time, in cluster order (rows are handed out in that order).
  void place(Cluster& cluster);
  // The statistics of a placed cluster from its members, into its stored row (or `scratch`), and
  // its spread. Touches only `cluster`: any thread (base/parallel.hpp).
  void recompute(Cluster& cluster, double* scratch) const;
  void release(Cluster& cluster);

  // The statistics of `from` join those of `into` (sums added, centre of the `size` frames the
  // two hold together); `into` gets a stored row when it had none, and its spread and dispersion
  // are invalid. Members are the caller's: ensure_spread reads the merged count from them.
  void merge(Cluster& into, const Cluster& from, int size, double* scratch);

  // The statistics of `cluster` from its members, into `row` (3R values).
  void fill_row(const Cluster& cluster, double* row) const;
  // The centre fill_row gives the single frame `frame`, (0 + x) / 1, into `centre` (R values).
  const double* single_frame_centre(int frame, double* centre) const;
  // max_std and widest from a row (Eq. 1, rotation reading: per quaternion component, in the
  // features' degree-like scale, FrameFeatures).
  void spread(Cluster& cluster, const double* row) const;
  // The spread of `cluster` from its current row unless it is valid already. Touches only
  // `cluster`: any thread.
  void ensure_spread(Cluster& cluster, double* scratch) const;
  // After the members or the row of `cluster` changed: its spread and dispersion are to be
  // computed again when asked for.
  static void invalidate(Cluster& cluster) {
    cluster.spread_valid = false;
    cluster.dispersion_valid = false;
  }
  // The mean Eq. 1 distance of the members to the centre.
  double mean_distance(const Cluster& cluster, double* scratch) const;

 private:
  const FrameDistance& distance_;
  int dims_;
  RowPool pool_;
};

// ---- pose space's reassignment (pose_window.cpp) ------------------------------------------

// Pose space, one reassignment: from the cluster of every frame (0 .. centres.rows() - 1, every
// cluster non-empty) and the centres, the new cluster of every frame.
using PoseReassignment = std::function<std::vector<int>(
    const FrameDistance& distance, const std::vector<int>& cluster, const base::ChannelMatrix& centres)>;

// The reassignment the pipeline uses (§6 reading, docs/paper-readings.md §6): every frame f to
// the nearest centre (Eq. 1; ties: the lower cluster) among the clusters with a member in frames
// f-W .. f+W, found with a sliding window of per-cluster member counts: O(N * W * R) in all.
// `window_frames` >= N - 1 makes every cluster a candidate, the exhaustive reassignment.
std::vector<int> nearest_centre_in_window(const FrameDistance& distance, const std::vector<int>& cluster,
                                          const base::ChannelMatrix& centres, int window_frames);
// W in frames for a clip: Settings::pose_window_seconds / frame_time rounded, in [1, frames]
// (a frame time that is not > 0 counts as the reference rate's).
int pose_window_frames(int frames, double frame_time, const Settings& settings);

// ---- the test hook (isodata.cpp) ----------------------------------------------------------

// The pipeline with `reassignment` in place of nearest_centre_in_window (tests put the
// exhaustive reassignment of classic ISODATA here as the window's oracle).
ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings,
                                 const PoseReassignment& reassignment);

}  // namespace keyscope::extract::detail
