#include "keyscope/extract/isodata.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"

namespace keyscope::extract {
namespace {

// One cluster. Its members are the run [first, last) of consecutive frames (always in
// ClusterSpace::Runs, and in pose space until frames move) or, when `members` is not empty, that
// sorted list (first = its front, last = its back + 1). A run costs no allocation: the synthetic
// hour-long clip starts with about one class per frame, and a frame list per cluster made malloc
// and page faults the bulk of the time there.
struct Cluster {
  int first = 0;
  int last = 0;
  std::vector<int> members;  // empty for a run
  int slot = -1;             // row of the statistics pool (Isodata::pool_); -1: none (one frame)
  double dispersion = 0.0;   // mean Eq. 1 distance of the members to the centre (lazy)
  bool dispersion_valid = false;
  double max_std = 0.0;      // largest per-feature standard deviation ("along each axis")
  int widest = 0;            // the feature of max_std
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
  template <typename Visit>
  void for_each_frame(Visit&& visit) const {
    if (is_run()) {
      for (int f = first; f < last; ++f) visit(f);
    } else {
      for (int f : members) visit(f);
    }
  }
};

// Frame-rate factor of §4: this clip's frames expressed as frames at the reference rate.
double rate_factor(double frame_time, const Settings& settings) {
  if (settings.rate_scaling == RateScaling::PerFrame) return 1.0;
  const double factor = settings.reference_rate_hz * frame_time;
  return (std::isfinite(factor) && factor > 0.0) ? factor : 1.0;
}

class Isodata {
 public:
  Isodata(const FrameDistance& distance, const Settings& settings, ExtractionResult& result,
          const PoseReassignment* reassignment, base::WorkerPool* workers)
      : distance_(distance), settings_(settings), result_(result), reassignment_(reassignment), workers_(workers),
        dims_(distance.dimension()), frames_(result.frame_count),
        window_frames_(pose_window_frames(result.frame_count, result.frame_time, settings)) {}

  void run(const std::vector<int>& initial_class) {
    // The initial classes are runs of frames in order (step 3).
    for (int f = 0; f < frames_; ++f) {
      if (f == 0 || initial_class[static_cast<std::size_t>(f)] != initial_class[static_cast<std::size_t>(f - 1)]) {
        clusters_.emplace_back();
        clusters_.back().first = f;
      }
      clusters_.back().last = f + 1;
    }
    update_all();
    O_s_ = result_.O_s;
    O_c_ = result_.O_c;
    const int K = result_.K;
    int iteration = 0;
    for (iteration = 1; iteration <= result_.I; ++iteration) {
      // "When the expected number of clusters is achieved ... end the cycle" (read as count == K).
      if (count() == K) {
        result_.reached_expected_count = true;
        break;
      }
      // Pose space (§6): reassignment starts once the merges of the runs have brought the
      // count down to 2K (before that, clusters are still runs).
      if (settings_.cluster_space == ClusterSpace::Pose && count() <= 2 * K) reassign();
      IterationRecord record;
      record.iteration = iteration;
      record.count_before = count();
      record.O_s = O_s_;
      record.O_c = O_c_;
      // §5: split below K/2, merge above 2K; in between split on odd, merge on even iterations.
      const double c = static_cast<double>(count());
      bool split;
      if (c < K / 2.0) split = true;
      else if (c > 2.0 * K) split = false;
      else split = (iteration % 2) == 1;
      if (split) {
        record.phase = Phase::Split;
        record.splits = split_step(false, K);
      } else {
        record.phase = Phase::Merge;
        record.merges = merge_step(O_c_, merge_limit(), K);
      }
      record.count_after = count();
      result_.iterations.push_back(record);
      if (record.splits + record.merges > 0) update_thresholds();
    }
    if (count() == K) result_.reached_expected_count = true;
    result_.iterations_run = std::min(iteration, result_.I);
    if (settings_.enforce_count_band) enforce_band(K, iteration);
    finish();
  }

 private:
  int count() const { return static_cast<int>(clusters_.size()); }

  int merge_limit() const {
    // L; 0 reads the paper's "at most half the number of the last classification" (Eq. 6 text).
    return settings_.max_merges_per_iteration > 0 ? settings_.max_merges_per_iteration
                                                  : std::max(1, count() / 2);
  }

  // The statistics of a cluster as one row [sum | sum2 | centre] of R values each: per feature
  // the sum and the sum of squares over the members (so that a merge updates centre and spread in
  // O(R) without a pass over the frames) and the centre. A single frame has no stored row: its
  // row is the accumulation over its one frame, (0 + x) and (0 + x^2), bit for bit what a stored
  // row would hold (fill_row). The others keep theirs in a pool that recycles the rows of merged
  // and split clusters: every stored row belongs to a cluster of two or more frames (one more for
  // a moment inside absorb), so N/2 + 1 rows suffice, one allocation whose pages are touched only
  // as rows are used, instead of three vectors per cluster.
  static constexpr int kImplicitFrames = 1;

  int acquire_slot() {
    if (!free_slots_.empty()) {
      const int slot = free_slots_.back();
      free_slots_.pop_back();
      return slot;
    }
    const auto stride = static_cast<std::size_t>(3 * dims_);
    if (slot_count_ == slot_capacity_) {  // first use (or, defensively, more than the bound)
      const std::size_t capacity = std::max(slot_capacity_ * 2, static_cast<std::size_t>(frames_ / (kImplicitFrames + 1) + 2));
      auto grown = std::make_unique_for_overwrite<double[]>(capacity * stride);
      if (slot_count_ > 0) std::copy_n(pool_.get(), slot_count_ * stride, grown.get());
      pool_ = std::move(grown);
      slot_capacity_ = capacity;
    }
    return static_cast<int>(slot_count_++);
  }
  void release_slot(Cluster& cluster) {
    if (cluster.slot >= 0) free_slots_.push_back(cluster.slot);
    cluster.slot = -1;
  }
  using Vector = Eigen::Map<Eigen::VectorXd>;
  using ConstVector = Eigen::Map<const Eigen::VectorXd>;
  double* slot_data(int slot) const {
    return pool_.get() + static_cast<std::size_t>(slot) * static_cast<std::size_t>(3 * dims_);
  }

  // The statistics of `cluster` from its members, into `row` (3R values).
  void fill_row(const Cluster& cluster, double* row) const {
    Vector s(row, dims_), s2(row + dims_, dims_), mean(row + 2 * dims_, dims_);
    s.setZero();
    s2.setZero();
    cluster.for_each_frame([&](int f) {
      const ConstVector x(distance_.row(f), dims_);
      s += x;
      s2 += x.cwiseAbs2();
    });
    mean = s / static_cast<double>(cluster.size());
  }
  // The row of `cluster`: its pool row, or computed into `scratch` (3R values) when it has none.
  const double* stats(const Cluster& cluster, double* scratch) const {
    if (cluster.slot >= 0) return slot_data(cluster.slot);
    fill_row(cluster, scratch);
    return scratch;
  }
  const double* centre(const Cluster& cluster, double* scratch) const {
    return stats(cluster, scratch) + 2 * dims_;
  }

  // Largest per-feature standard deviation and its feature, from a row. (Eq. 1, rotation
  // reading: per quaternion component, in the features' degree-like scale, FrameFeatures.)
  void spread(Cluster& cluster, const double* row) const {
    const auto n = static_cast<double>(cluster.size());
    cluster.max_std = 0.0;
    cluster.widest = 0;
    // The square root only where the variance grows past the largest seen so far: sqrt is
    // correctly rounded, so monotonic, and a variance no larger than that one cannot have a
    // larger root. The same max_std and widest (first feature of the largest root) as taking
    // every root, with a few roots per cluster instead of R (this runs at every merge).
    double largest_variance = 0.0;
    for (int k = 0; k < dims_; ++k) {
      const double mean = row[2 * dims_ + k];
      const double variance = std::max(0.0, row[dims_ + k] / n - mean * mean);
      if (!(variance > largest_variance)) continue;
      largest_variance = variance;
      const double sd = std::sqrt(variance);
      if (sd > cluster.max_std) {
        cluster.max_std = sd;
        cluster.widest = k;
      }
    }
    cluster.dispersion_valid = false;
  }

  // The mean Eq. 1 distance of the members to the centre; `scratch` (3R values) for a cluster
  // without a stored row. The features are time-unwrapped (FrameDistance), so plain means (the
  // centres, update_all) are right across +-180. (Eq. 1, rotation reading: the features are
  // sign-continuous quaternions and the centre is their plain mean, which the distance reads as
  // the normalised mean: no renormalising here.)
  double mean_distance(const Cluster& cluster, double* scratch) const {
    double total = 0.0;
    const double* c = centre(cluster, scratch);
    cluster.for_each_frame([&](int f) { total += distance_(distance_.row(f), c); });
    return total / static_cast<double>(cluster.size());
  }

  void update_all() {
    // Clusters in order of their first frame. Runs stay in order through merges and splits (a
    // split puts its halves where the cluster was); pose space can leave them out of order.
    const auto by_first = [](const Cluster& a, const Cluster& b) { return a.first < b.first; };
    if (!std::is_sorted(clusters_.begin(), clusters_.end(), by_first))
      std::sort(clusters_.begin(), clusters_.end(), by_first);  // first frames are distinct
    // Only clusters whose members changed: an iteration costs O(frames moved), at most O(N R).
    // Their rows are handed out here, in cluster order; the statistics of each cluster are then
    // its own (any thread, see parallel.hpp).
    std::vector<Cluster*> stale;
    for (Cluster& cluster : clusters_)
      if (cluster.stale) {
        if (cluster.size() <= kImplicitFrames) release_slot(cluster);
        else if (cluster.slot < 0) cluster.slot = acquire_slot();
        stale.push_back(&cluster);
        cluster.stale = false;
      }
    base::for_each_block(workers_, stale.size(), 8, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(static_cast<std::size_t>(3 * dims_));
      for (std::size_t i = begin; i < end; ++i) {
        Cluster& cluster = *stale[i];
        double* row = cluster.slot >= 0 ? slot_data(cluster.slot) : scratch.data();
        fill_row(cluster, row);
        spread(cluster, row);
      }
    });
  }

  // The dispersion of every cluster that has none (mean_distance), one cluster at a time.
  void compute_dispersions() {
    std::vector<Cluster*> todo;
    for (Cluster& cluster : clusters_)
      if (!cluster.dispersion_valid) todo.push_back(&cluster);
    base::for_each_block(workers_, todo.size(), 8, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(static_cast<std::size_t>(3 * dims_));
      for (std::size_t i = begin; i < end; ++i) {
        todo[i]->dispersion = mean_distance(*todo[i], scratch.data());
        todo[i]->dispersion_valid = true;
      }
    });
  }

  // Pose space (§6): every frame to its nearest centre among the clusters of its temporal
  // window (nearest_centre_in_window), empty clusters go.
  void reassign() {
    base::ChannelMatrix centres(count(), dims_);
    std::vector<int> label(static_cast<std::size_t>(frames_), 0);
    for (int c = 0; c < count(); ++c) {
      const Cluster& cluster = clusters_[static_cast<std::size_t>(c)];
      const double* values = centre(cluster, scratch_a_.data());
      for (int k = 0; k < dims_; ++k) centres(c, k) = values[k];
      cluster.for_each_frame([&](int f) { label[static_cast<std::size_t>(f)] = c; });
    }
    const std::vector<int> next = reassignment_ != nullptr
                                      ? (*reassignment_)(distance_, label, centres)
                                      : nearest_centre_in_window(distance_, label, centres, window_frames_);
    std::vector<std::vector<int>> members(clusters_.size());
    for (int f = 0; f < frames_; ++f) members[static_cast<std::size_t>(next[static_cast<std::size_t>(f)])].push_back(f);
    for (Cluster& cluster : clusters_) release_slot(cluster);
    clusters_.clear();
    for (std::vector<int>& frames : members)
      if (!frames.empty()) {
        clusters_.emplace_back();
        clusters_.back().assign(std::move(frames));
      }
    update_all();
  }

  // Splits a cluster in two; false when it cannot be split.
  bool split_cluster(const Cluster& cluster, Cluster& first, Cluster& second) {
    const auto n = static_cast<std::size_t>(cluster.size());
    if (n < 2) return false;
    if (settings_.cluster_space == ClusterSpace::Pose) {
      // Classic ISODATA: along the widest axis, members above the centre and the rest. (Eq. 1,
      // rotation reading: the widest quaternion component; difference() is plain for those.)
      const double* c = centre(cluster, scratch_a_.data());
      std::vector<int> below, above;
      cluster.for_each_frame([&](int f) {
        const double d = distance_.difference(distance_.row(f)[cluster.widest], c[cluster.widest]);
        (d > 0.0 ? above : below).push_back(f);
      });
      if (below.empty() || above.empty()) return false;
      first.assign(std::move(below));
      second.assign(std::move(above));
      return true;
    }
    // A run: the cut that leaves the least weighted sum of squared deviations in the two parts
    // (§5 leaves the how open). One pass of running sums: O(n * R). (Eq. 1, rotation reading:
    // of the scaled quaternion components, each weighed by its joint's w_t as an Euler angle is.)
    const std::vector<double>& w = distance_.feature_weights();
    const double* row = stats(cluster, scratch_a_.data());
    const double* total = row;
    const double* total2 = row + dims_;
    Eigen::VectorXd left = Eigen::VectorXd::Zero(dims_), left2 = Eigen::VectorXd::Zero(dims_);
    std::size_t best_cut = n / 2;
    double best_cost = std::numeric_limits<double>::infinity();
    for (std::size_t cut = 1; cut < n; ++cut) {  // first part = the run's first `cut` frames
      const double* x = distance_.row(cluster.first + static_cast<int>(cut) - 1);
      for (int k = 0; k < dims_; ++k) {
        left[k] += x[k];
        left2[k] += x[k] * x[k];
      }
      const auto nl = static_cast<double>(cut);
      const auto nr = static_cast<double>(n - cut);
      double cost = 0.0;
      for (int k = 0; k < dims_; ++k) {
        const double right = total[k] - left[k];
        const double right2 = total2[k] - left2[k];
        cost += w[static_cast<std::size_t>(k)] *
                ((left2[k] - left[k] * left[k] / nl) + (right2 - right * right / nr));
      }
      if (cost < best_cost) {
        best_cost = cost;
        best_cut = cut;
      }
    }
    first.first = cluster.first;
    first.last = second.first = cluster.first + static_cast<int>(best_cut);
    second.last = cluster.last;
    return true;
  }

  // §5 rule (1) with the guards of the ISODATA the paper cites (Memarsadeghi et al. 2007): split
  // when the largest standard deviation exceeds O_s and either the cluster is more dispersed than
  // the mean and large enough to give two clusters of O_N, or the count is at most K/2. `band`
  // relaxes this to "any spread at all" for the final band step. Splits stop when the count
  // reaches `target` from below.
  int split_step(bool band, int target) {
    // Every rule asks first for a spread (above O_s, or above 0 in the band): when no cluster
    // of two or more frames has one, nothing splits whatever the dispersions are, and the
    // N distances of the mean dispersion are not needed (finish computes them, the same).
    const auto spread_enough = [&](const Cluster& cluster) {
      return cluster.size() >= 2 && cluster.max_std > (band ? 0.0 : O_s_);
    };
    if (std::none_of(clusters_.begin(), clusters_.end(), spread_enough)) return 0;
    const bool few = static_cast<double>(count()) <= result_.K / 2.0;
    // Above K/2 (and outside the band) rule (1) also asks for a large cluster: when no cluster
    // with the spread is large, none is wanted whatever the dispersions are, and their N
    // distances are skipped as well (finish computes them, the same sums in the same order).
    const auto large = [&](const Cluster& cluster) {
      return static_cast<double>(cluster.size()) > 2.0 * (result_.O_N + 1.0);
    };
    if (!band && !few &&
        std::none_of(clusters_.begin(), clusters_.end(),
                     [&](const Cluster& cluster) { return spread_enough(cluster) && large(cluster); }))
      return 0;
    compute_dispersions();
    double weighted = 0.0;  // in cluster order
    for (const Cluster& cluster : clusters_)
      weighted += cluster.dispersion * static_cast<double>(cluster.size());
    const double mean_dispersion = weighted / static_cast<double>(frames_);
    std::vector<std::size_t> candidates;
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const Cluster& cluster = clusters_[c];
      if (!spread_enough(cluster)) continue;
      bool wanted = true;
      if (!band) wanted = (cluster.dispersion > mean_dispersion && large(cluster)) || few;
      if (wanted) candidates.push_back(c);
    }
    // Most dispersed first (ties: earlier cluster).
    std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
      return clusters_[a].dispersion > clusters_[b].dispersion;  // valid: computed above
    });
    const bool below = count() < target;
    int splits = 0;
    // halves[c]: the two clusters replacing cluster c, in its place.
    std::vector<std::pair<Cluster, Cluster>> halves;
    std::vector<int> split_into(clusters_.size(), -1);
    for (std::size_t c : candidates) {
      if (below && count() + splits >= target) break;
      Cluster first, second;
      if (!split_cluster(clusters_[c], first, second)) continue;
      split_into[c] = static_cast<int>(halves.size());
      halves.emplace_back(std::move(first), std::move(second));
      ++splits;
    }
    if (splits == 0) return 0;
    std::vector<Cluster> next;
    next.reserve(clusters_.size() + static_cast<std::size_t>(splits));
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      if (split_into[c] < 0) {
        next.push_back(std::move(clusters_[c]));
        continue;
      }
      release_slot(clusters_[c]);
      auto& [first, second] = halves[static_cast<std::size_t>(split_into[c])];
      next.push_back(std::move(first));
      next.push_back(std::move(second));
    }
    clusters_ = std::move(next);
    update_all();
    return splits;
  }

  // Pairs of clusters adjacent in frame order (§4 "L": "adjacent frames are dealt with ...
  // according to the order of the frames"): neighbouring runs, or in pose space clusters whose
  // frames follow each other somewhere. At most N - 1 pairs, so no clusters x clusters table.
  std::vector<std::pair<int, int>> adjacent_pairs() const {
    std::vector<std::pair<int, int>> pairs;
    if (settings_.cluster_space == ClusterSpace::Runs) {
      pairs.reserve(clusters_.size());
      for (int c = 0; c + 1 < count(); ++c) pairs.emplace_back(c, c + 1);
      return pairs;
    }
    std::vector<int> label(static_cast<std::size_t>(frames_), 0);
    for (int c = 0; c < count(); ++c)
      clusters_[static_cast<std::size_t>(c)].for_each_frame([&](int f) { label[static_cast<std::size_t>(f)] = c; });
    for (int f = 0; f + 1 < frames_; ++f) {
      const int a = label[static_cast<std::size_t>(f)];
      const int b = label[static_cast<std::size_t>(f + 1)];
      if (a != b) pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }

  // Cluster `from` joins `into` (which comes first in frame order): members, sums, centre, spread.
  void absorb(Cluster& into, Cluster& from) {
    const int size = into.size() + from.size();
    if (size > kImplicitFrames) {
      if (into.slot < 0) {  // its row becomes a stored one
        const int slot = acquire_slot();
        fill_row(into, slot_data(slot));
        into.slot = slot;
      }
      const double* from_row = stats(from, scratch_b_.data());
      double* row = slot_data(into.slot);
      Vector(row, dims_) += ConstVector(from_row, dims_);
      Vector(row + dims_, dims_) += ConstVector(from_row + dims_, dims_);
      Vector(row + 2 * dims_, dims_) = Vector(row, dims_) / static_cast<double>(size);
    }
    if (into.is_run() && from.is_run() && into.last == from.first) {
      into.last = from.last;
    } else {
      std::vector<int> merged;
      merged.reserve(static_cast<std::size_t>(size));
      into.for_each_frame([&](int f) { merged.push_back(f); });
      const std::size_t middle = merged.size();
      from.for_each_frame([&](int f) { merged.push_back(f); });
      std::inplace_merge(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(middle), merged.end());
      into.assign(std::move(merged));
    }
    spread(into, stats(into, scratch_a_.data()));
    release_slot(from);
    from.first = from.last = 0;  // empty: dropped by merge_step
    from.members.clear();
  }

  // §5 rule (2): merge two adjacent clusters whose centres are closer than O_c, or of which one
  // has fewer than O_N frames. Closest pairs first, each cluster in one merge per step, at most
  // `limit` merges, and none once the count is down to `target`.
  int merge_step(double O_c, int limit, int target) {
    struct Candidate {
      double distance;
      int a, b;
    };
    const std::vector<std::pair<int, int>> pairs = adjacent_pairs();
    std::vector<double> gaps(pairs.size());  // each pair's distance, computed on any thread
    base::for_each_block(workers_, pairs.size(), 16, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(static_cast<std::size_t>(6 * dims_));
      for (std::size_t i = begin; i < end; ++i)
        gaps[i] = distance_(centre(clusters_[static_cast<std::size_t>(pairs[i].first)], scratch.data()),
                            centre(clusters_[static_cast<std::size_t>(pairs[i].second)], scratch.data() + 3 * dims_));
    });
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto [a, b] = pairs[i];
      const Cluster& ca = clusters_[static_cast<std::size_t>(a)];
      const Cluster& cb = clusters_[static_cast<std::size_t>(b)];
      const bool small = static_cast<double>(ca.size()) < result_.O_N ||
                         static_cast<double>(cb.size()) < result_.O_N;
      if (gaps[i] < O_c || small) candidates.push_back({gaps[i], a, b});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return std::tie(x.distance, x.a, x.b) < std::tie(y.distance, y.a, y.b);
    });
    const bool above = count() > target;
    std::vector<int> into(clusters_.size());
    std::iota(into.begin(), into.end(), 0);
    std::vector<bool> used(clusters_.size(), false);
    int merges = 0;
    for (const Candidate& candidate : candidates) {
      if (merges >= limit || (above && count() - merges <= target)) break;
      if (used[static_cast<std::size_t>(candidate.a)] || used[static_cast<std::size_t>(candidate.b)]) continue;
      used[static_cast<std::size_t>(candidate.a)] = used[static_cast<std::size_t>(candidate.b)] = true;
      into[static_cast<std::size_t>(candidate.b)] = candidate.a;
      ++merges;
    }
    if (merges == 0) return 0;
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto target_cluster = static_cast<std::size_t>(into[c]);
      if (target_cluster != c) absorb(clusters_[target_cluster], clusters_[c]);
    }
    std::vector<Cluster> next;
    next.reserve(clusters_.size() - static_cast<std::size_t>(merges));
    for (Cluster& cluster : clusters_)
      if (cluster.size() > 0) next.push_back(std::move(cluster));
    clusters_ = std::move(next);
    update_all();
    return merges;
  }

  // §4: O_s and O_c "dynamically set according to the new classification after splitting or
  // merging". Read as: Eq. 2 on the distances of consecutive cluster centres (in frame order)
  // gives the new D_T and its pair; O_c = that D_T (Eq. 5), O_s = Eq. 4 on that pair.
  void update_thresholds() {
    if (settings_.threshold_update != ThresholdUpdate::Dynamic || count() < 3) return;
    std::vector<double> gaps(clusters_.size() - 1);
    for (std::size_t c = 0; c + 1 < clusters_.size(); ++c)
      gaps[c] = distance_(centre(clusters_[c], scratch_a_.data()), centre(clusters_[c + 1], scratch_b_.data()));
    const Threshold threshold = adaptive_threshold(gaps, settings_.dispersion);
    const auto p = static_cast<std::size_t>(threshold.pair_frame);
    O_c_ = threshold.D_T;
    O_s_ = distance_.unweighted(centre(clusters_[p], scratch_a_.data()), centre(clusters_[p + 1], scratch_b_.data()));
  }

  // After the loop: bring the count into [ceil(K/2), 2K] (Settings::enforce_count_band).
  void enforce_band(int K, int iteration) {
    const int high = 2 * K;
    const int low = (K + 1) / 2;
    while (count() > high) {
      IterationRecord record{iteration++, Phase::Band, count(), 0, 0, 0, O_s_, O_c_};
      record.merges = merge_step(std::numeric_limits<double>::infinity(), count() - high, high);
      record.count_after = count();
      result_.iterations.push_back(record);
      if (record.merges == 0) break;
    }
    while (count() < low) {
      IterationRecord record{iteration++, Phase::Band, count(), 0, 0, 0, O_s_, O_c_};
      record.splits = split_step(true, low);
      record.count_after = count();
      result_.iterations.push_back(record);
      if (record.splits == 0) break;
    }
  }

  // Key-frames (§7): the member nearest each centre (ties: earliest), plus first and last frame.
  // Each cluster's summary, centre and frames' labels are its own: any thread.
  void finish() {
    result_.cluster.assign(static_cast<std::size_t>(frames_), 0);
    result_.centres.resize(count(), dims_);
    result_.clusters.assign(clusters_.size(), ClusterSummary{});
    base::for_each_block(workers_, clusters_.size(), 8, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(static_cast<std::size_t>(3 * dims_));
      for (std::size_t c = begin; c < end; ++c) summarise(static_cast<int>(c), scratch.data());
    });
    base::KeySet keys{0, frames_ - 1};
    for (const ClusterSummary& summary : result_.clusters) keys.push_back(summary.key_frame);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    result_.keys = std::move(keys);
  }

  void summarise(int c, double* scratch) {
    {
      Cluster& cluster = clusters_[static_cast<std::size_t>(c)];
      ClusterSummary& summary = result_.clusters[static_cast<std::size_t>(c)];
      summary.first_frame = cluster.first;
      summary.last_frame = cluster.last - 1;
      summary.size = cluster.size();
      const double* centre_values = centre(cluster, scratch);
      // One pass of member-to-centre distances gives both the key and, unless a split step
      // computed it already from the same centre, the dispersion (the same sum, same order).
      double best = std::numeric_limits<double>::infinity();
      double total = 0.0;
      cluster.for_each_frame([&](int f) {
        result_.cluster[static_cast<std::size_t>(f)] = c;
        const double d = distance_(distance_.row(f), centre_values);
        total += d;
        if (d < best) {
          best = d;
          summary.key_frame = f;
        }
      });
      if (!cluster.dispersion_valid) {
        cluster.dispersion = total / static_cast<double>(cluster.size());
        cluster.dispersion_valid = true;
      }
      summary.dispersion = cluster.dispersion;
      if (!(best < std::numeric_limits<double>::infinity())) summary.key_frame = cluster.first;
      // A single frame's centre as its sum of one would give it (0 + x: never -0).
      for (int k = 0; k < dims_; ++k) result_.centres(c, k) = centre_values[k];
    }
  }

  const FrameDistance& distance_;
  const Settings& settings_;
  ExtractionResult& result_;
  const PoseReassignment* reassignment_;  // null: nearest_centre_in_window
  base::WorkerPool* workers_;             // null: the calling thread alone
  const int dims_;
  const int frames_;
  const int window_frames_;  // W of the pose-space window, frames
  std::vector<Cluster> clusters_;
  std::unique_ptr<double[]> pool_;  // statistics rows, see acquire_slot
  std::size_t slot_capacity_ = 0;
  std::size_t slot_count_ = 0;      // rows handed out so far
  std::vector<int> free_slots_;     // rows of merged or split clusters, for reuse
  // Rows of single frames (two at a time: a pair's distance).
  mutable std::vector<double> scratch_a_ = std::vector<double>(static_cast<std::size_t>(3 * dims_));
  mutable std::vector<double> scratch_b_ = std::vector<double>(static_cast<std::size_t>(3 * dims_));
  double O_s_ = 0.0;
  double O_c_ = 0.0;
};

}  // namespace

std::string_view to_string(Phase phase) {
  switch (phase) {
    case Phase::Split: return "split";
    case Phase::Merge: return "merge";
    case Phase::Band: return "band";
  }
  return "?";
}

int expected_cluster_count(int frames, double frame_time, const Settings& settings) {
  if (frames <= 0) return 0;
  const double scaled = static_cast<double>(frames) * rate_factor(frame_time, settings);
  // Eq. 3; at least one cluster, so that even a short clip gets its centre frame (§4 K).
  return std::max(1, static_cast<int>(std::floor(scaled / settings.frames_per_cluster)));
}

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

int paper_key_count(int frames, double frame_time, const Settings& settings) {
  if (frames <= 0) return 0;
  return std::min(frames, expected_cluster_count(frames, frame_time, settings) + 2);
}

namespace {

// Step 3's centre scan (§3): a frame starts a class when its distance to the running mean of the
// current class (time-unwrapped features, see FrameDistance, so a class across a +-180 crossing
// keeps its centre between its frames) is >= D_T and > 0.
struct ScanState {
  Eigen::VectorXd sum;
  Eigen::VectorXd centre;
  int members = 0;
};

// A class starting at `frame`: sum x, one member, centre x / 1 (= x, bit for bit).
ScanState class_at(const FrameDistance& distance, int frame) {
  ScanState state;
  state.sum = Eigen::Map<const Eigen::VectorXd>(distance.row(frame), distance.dimension());
  state.members = 1;
  state.centre = state.sum / static_cast<double>(state.members);
  return state;
}

// The scan over frames [begin, end) from `state`, each frame's start (1) or not (0) written to
// `starts`. With `stop_on_agreement`, `starts` holds on entry a scan of these frames from a
// guessed state, and the scan stops at the first frame where both start a class: the state after
// a start is the same whatever came before, so from there on the guess is the scan. Returns that
// frame, or `end`.
int centre_scan(const FrameDistance& distance, double D_T, int begin, int end, ScanState& state,
                std::vector<char>& starts, bool stop_on_agreement) {
  const int dims = distance.dimension();
  for (int f = begin; f < end; ++f) {
    const Eigen::Map<const Eigen::VectorXd> x(distance.row(f), dims);
    const double d = dims > 0 ? distance(x.data(), state.centre.data()) : 0.0;
    const bool start = d >= D_T && d > 0.0;
    if (start) {
      state.sum = x;
      state.members = 1;
    } else {
      state.sum += x;
      ++state.members;
    }
    state.centre = state.sum / static_cast<double>(state.members);
    const bool guessed = starts[static_cast<std::size_t>(f)] != 0;
    starts[static_cast<std::size_t>(f)] = start ? 1 : 0;
    if (stop_on_agreement && start && guessed) return f;
  }
  return end;
}

// Which frames start a class (frame 0 always). The scan is sequential, but a class start resets
// it: with workers, the frames are cut into one block per thread and each block after the first
// is scanned at once from the guess "a class starts at its first frame". The true scan then
// runs on from each block's start only until it and the guess start a class at the same frame
// (usually within a class or two); the guess is the true scan from there. On one thread: the
// plain scan. The same starts either way, bit for bit the same arithmetic.
std::vector<char> centre_scan_starts(const FrameDistance& distance, double D_T, base::WorkerPool* workers) {
  const int n = static_cast<int>(distance.features().rows());
  std::vector<char> starts(static_cast<std::size_t>(n), 0);
  if (n == 0) return starts;
  const int threads = workers != nullptr ? workers->threads() : 1;
  const int blocks = std::clamp(n / 1024, 1, threads);  // short clips: not worth a hand-over
  std::vector<int> block_first(static_cast<std::size_t>(blocks) + 1);
  for (int b = 0; b <= blocks; ++b)
    block_first[static_cast<std::size_t>(b)] = static_cast<int>(static_cast<long long>(n) * b / blocks);
  std::vector<ScanState> block_end(static_cast<std::size_t>(blocks));
  base::for_each_block(workers, static_cast<std::size_t>(blocks), 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      const int begin = block_first[b];
      ScanState state = class_at(distance, begin);
      starts[static_cast<std::size_t>(begin)] = 1;
      centre_scan(distance, D_T, begin + 1, block_first[b + 1], state, starts, false);
      block_end[b] = std::move(state);
    }
  });
  ScanState state = std::move(block_end[0]);  // block 0 started from the true state
  for (int b = 1; b < blocks; ++b) {
    const int end = block_first[static_cast<std::size_t>(b) + 1];
    if (centre_scan(distance, D_T, block_first[static_cast<std::size_t>(b)], end, state, starts, true) < end)
      state = std::move(block_end[static_cast<std::size_t>(b)]);  // agreed: the guess's end is the truth
  }
  return starts;
}

// The pipeline on the frames [features->first_frame(), N) of `motion`, with frame indices counted
// from that frame.
ExtractionResult extract_on(const base::MotionData& motion, const Settings& settings,
                            std::shared_ptr<const FrameFeatures> features, const PoseReassignment* reassignment,
                            base::WorkerPool* workers) {
  ExtractionResult result;
  result.frame_count = motion.frame_count() - features->first_frame();
  result.frame_time = motion.frame_time;
  result.joint_weights = joint_weights(motion, settings);
  if (result.frame_count == 0) return result;

  const FrameDistance distance(std::move(features), result.joint_weights);
  result.feature_columns = distance.columns();
  const int n = result.frame_count;

  // Steps 1 and 2: Dif and the adaptive threshold D_T (Eq. 2).
  result.dif = distance.adjacent_differences();
  result.threshold = adaptive_threshold(result.dif, settings.dispersion);
  const double D_T = result.threshold.D_T;

  // Eq. 3-6.
  result.K = expected_cluster_count(n, motion.frame_time, settings);
  result.O_N = settings.min_cluster_frames / rate_factor(motion.frame_time, settings);
  result.L = settings.max_merges_per_iteration;
  result.I = settings.max_iterations > 0 ? settings.max_iterations : std::max(1, n / (2 * result.K));
  result.O_c = D_T;  // Eq. 5
  if (result.threshold.pair_frame >= 0) {
    const int i = result.threshold.pair_frame;  // the D_T pair (F_i, F_i+1)
    result.O_s = distance.unweighted(distance.row(i), distance.row(i + 1));  // Eq. 4
  }

  // Step 3: initial classes by one scan in frame order (§3). A distance of 0 never starts a
  // class, so a constant clip (D_T = 0) is one class rather than N.
  result.initial_class.assign(static_cast<std::size_t>(n), 0);
  int label = 0;
  if (settings.initial_classes == InitialClasses::AdjacentCut) {
    for (int f = 1; f < n; ++f) {
      const double d = result.dif[static_cast<std::size_t>(f - 1)];
      if (d >= D_T && d > 0.0) ++label;
      result.initial_class[static_cast<std::size_t>(f)] = label;
    }
  } else {
    const std::vector<char> starts = centre_scan_starts(distance, D_T, workers);
    for (int f = 1; f < n; ++f) {
      if (starts[static_cast<std::size_t>(f)] != 0) ++label;
      result.initial_class[static_cast<std::size_t>(f)] = label;
    }
  }
  result.initial_class_count = label + 1;

  Isodata isodata(distance, settings, result, reassignment, workers);
  isodata.run(result.initial_class);
  return result;
}

// Settings::skip_leading_frames: the pipeline runs on frames [skip, N) (the features start
// there); the skipped frames are keys, belong to no cluster (-1) and keep their Dif entries,
// which Eq. 2 does not see.
ExtractionResult extract_skipping(const base::MotionData& motion, const Settings& settings, int skip,
                                  std::shared_ptr<const FrameFeatures> features, const PoseReassignment* reassignment,
                                  base::WorkerPool* workers) {
  ExtractionResult result = extract_on(motion, settings, std::move(features), reassignment, workers);

  result.frame_count = motion.frame_count();
  base::MotionData head;  // frames 0 .. skip: enough for the skipped Dif entries
  head.joints = motion.joints;
  head.frame_time = motion.frame_time;
  head.channels = motion.channels.topRows(skip + 1);
  const FrameDistance distance(head, result.joint_weights, settings.angle_difference, settings.distance);
  std::vector<double> dif;
  for (int f = 0; f < skip; ++f) dif.push_back(distance(distance.row(f), distance.row(f + 1)));
  dif.insert(dif.end(), result.dif.begin(), result.dif.end());
  result.dif = std::move(dif);
  for (int& index : result.threshold.order) index += skip;
  if (result.threshold.pair_frame >= 0) result.threshold.pair_frame += skip;
  result.initial_class.insert(result.initial_class.begin(), static_cast<std::size_t>(skip), -1);
  result.cluster.insert(result.cluster.begin(), static_cast<std::size_t>(skip), -1);
  for (ClusterSummary& cluster : result.clusters) {
    cluster.first_frame += skip;
    cluster.last_frame += skip;
    cluster.key_frame += skip;
  }
  base::KeySet keys;
  for (int f = 0; f < skip; ++f) keys.push_back(f);
  for (int key : result.keys) keys.push_back(key + skip);
  result.keys = std::move(keys);
  return result;
}

// Validation, the features (the caller's when they describe this run), the skipped frames.
ExtractionResult extract(const base::MotionData& motion, const Settings& settings,
                         std::shared_ptr<const FrameFeatures> features, const PoseReassignment* reassignment,
                         base::WorkerPool* workers) {
  const std::vector<std::string> problems = settings.validate();
  if (!problems.empty()) {
    std::string message = "invalid extraction settings:";
    for (const std::string& problem : problems) message += "\n  " + problem;
    throw std::invalid_argument(message);
  }
  const int skip = std::min(settings.skip_leading_frames, std::max(0, motion.frame_count() - 1));
  if (!features || !features->describes(motion, settings.angle_difference, skip, settings.distance))
    features = isodata_features(motion, settings);
  if (skip > 0) return extract_skipping(motion, settings, skip, std::move(features), reassignment, workers);
  return extract_on(motion, settings, std::move(features), reassignment, workers);
}

}  // namespace

CountSource count_source(const ExtractionResult& result) {
  for (const IterationRecord& record : result.iterations)
    if (record.phase == Phase::Band && record.count_after != record.count_before) return CountSource::Band;
  return CountSource::Rules;
}

std::string_view to_string(CountSource source) { return source == CountSource::Band ? "band" : "rules"; }

std::shared_ptr<const FrameFeatures> isodata_features(const base::MotionData& motion, const Settings& settings) {
  const int skip = std::clamp(settings.skip_leading_frames, 0, std::max(0, motion.frame_count() - 1));
  if (settings.bridged_glitches.empty())
    return std::make_shared<const FrameFeatures>(motion, settings.angle_difference, skip, settings.distance);
  // Settings::bridged_glitches: the features of a copy whose glitch frames are bridged (a
  // clip's channels once, only for a clip with glitches; the viewer keeps the features).
  base::MotionData bridged;
  bridged.channels = motion.channels;
  bridged.joints = motion.joints;
  bridged.frame_time = motion.frame_time;
  bridge_glitches(bridged.channels, bridged.joints, settings.bridged_glitches);
  return std::make_shared<const FrameFeatures>(bridged, settings.angle_difference, skip, settings.distance);
}

ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings) {
  return extract(motion, settings, nullptr, nullptr, nullptr);
}

ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings,
                                 const PoseReassignment& reassignment) {
  return extract(motion, settings, nullptr, reassignment ? &reassignment : nullptr, nullptr);
}

ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings,
                                 std::shared_ptr<const FrameFeatures> features, base::WorkerPool* workers) {
  return extract(motion, settings, std::move(features), nullptr, workers);
}

}  // namespace keyscope::extract
