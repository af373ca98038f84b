// ISODATA as the paper runs it (§4, §5): the iteration loop, the split rule (1) and the merge
// rule (2), the band step after the loop, the key-frames (§7), and the pipeline around them
// (Eq. 1-6, validation, skipped frames). The mechanism they run on, a cluster's statistics,
// their row pool, step 3's initial classes and pose space's window, is in isodata_detail.hpp.
// Over 600 lines on purpose: the loop and the rules are the methods of one class that share its
// state (the clusters, O_s and O_c, the scratch rows), and the pipeline is what calls it.
#include "keyscope/extract/isodata.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "isodata_detail.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"

namespace keyscope::extract {
namespace {

using detail::Cluster;
using detail::ClusterStatistics;
using detail::PoseReassignment;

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
        window_frames_(detail::pose_window_frames(result.frame_count, result.frame_time, settings)),
        statistics_(distance, result.frame_count) {}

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

  const double* centre(const Cluster& cluster, double* scratch) const { return statistics_.centre(cluster, scratch); }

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
        statistics_.place(cluster);
        stale.push_back(&cluster);
        cluster.stale = false;
      }
    on_each(stale, [&](Cluster& cluster, double* scratch) { statistics_.recompute(cluster, scratch); });
  }

  // visit(cluster, scratch) for each of `clusters` on any thread, each with a scratch row of 3R
  // values of its thread's: a visit touches its cluster only (ClusterStatistics).
  template <typename Visit>
  void on_each(const std::vector<Cluster*>& clusters, const Visit& visit) {
    base::for_each_block(workers_, clusters.size(), 8, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(static_cast<std::size_t>(3 * dims_));
      for (std::size_t i = begin; i < end; ++i) visit(*clusters[i], scratch.data());
    });
  }

  // The dispersion of every cluster that has none (mean_distance), one cluster at a time.
  void compute_dispersions() {
    std::vector<Cluster*> todo;
    for (Cluster& cluster : clusters_)
      if (!cluster.dispersion_valid) todo.push_back(&cluster);
    on_each(todo, [&](Cluster& cluster, double* scratch) {
      cluster.dispersion = statistics_.mean_distance(cluster, scratch);
      cluster.dispersion_valid = true;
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
                                      : detail::nearest_centre_in_window(distance_, label, centres, window_frames_);
    std::vector<std::vector<int>> members(clusters_.size());
    for (int f = 0; f < frames_; ++f) members[static_cast<std::size_t>(next[static_cast<std::size_t>(f)])].push_back(f);
    for (Cluster& cluster : clusters_) statistics_.release(cluster);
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
    const double* row = statistics_.stats(cluster, scratch_a_.data());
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
    // Above K/2 (and outside the band) rule (1) also asks for a large cluster: when no cluster
    // with the spread is large, none is wanted whatever the dispersions are, and their N
    // distances are skipped as well (finish computes them, the same sums in the same order).
    // The spreads are computed here (ensure_spread), of the clusters the rule could split only.
    const bool few = static_cast<double>(count()) <= result_.K / 2.0;
    const auto large = [&](const Cluster& cluster) {
      return static_cast<double>(cluster.size()) > 2.0 * (result_.O_N + 1.0);
    };
    const bool needs_large = !band && !few;
    const auto splittable = [&](const Cluster& cluster) {
      return cluster.size() >= 2 && (!needs_large || large(cluster));
    };
    std::vector<Cluster*> asked;
    for (Cluster& cluster : clusters_)
      if (splittable(cluster)) asked.push_back(&cluster);
    on_each(asked, [&](Cluster& cluster, double* scratch) { statistics_.ensure_spread(cluster, scratch); });
    const auto spread_enough = [&](const Cluster& cluster) {
      return splittable(cluster) && cluster.max_std > (band ? 0.0 : O_s_);
    };
    if (std::none_of(clusters_.begin(), clusters_.end(), spread_enough)) return 0;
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
      statistics_.release(clusters_[c]);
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

  // Cluster `from` joins `into` (which comes first in frame order): members, sums and centre (its
  // spread is computed when a split step asks, ensure_spread).
  void absorb(Cluster& into, Cluster& from) {
    const int size = into.size() + from.size();
    statistics_.merge(into, from, size, scratch_b_.data());
    into.add_members(from);
    statistics_.release(from);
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
  ClusterStatistics statistics_;
  std::vector<Cluster> clusters_;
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

int paper_key_count(int frames, double frame_time, const Settings& settings) {
  if (frames <= 0) return 0;
  return std::min(frames, expected_cluster_count(frames, frame_time, settings) + 2);
}

namespace {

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

  // Step 3: initial classes by one scan in frame order (§3).
  result.initial_class = detail::initial_classes(distance, result.dif, D_T, settings.initial_classes, workers);
  result.initial_class_count = result.initial_class.back() + 1;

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
                                 std::shared_ptr<const FrameFeatures> features, base::WorkerPool* workers) {
  return extract(motion, settings, std::move(features), nullptr, workers);
}

namespace detail {

ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings,
                                 const PoseReassignment& reassignment) {
  return extract(motion, settings, nullptr, reassignment ? &reassignment : nullptr, nullptr);
}

}  // namespace detail
}  // namespace keyscope::extract
