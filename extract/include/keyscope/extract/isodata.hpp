#pragma once
// The paper's pipeline: Eq. 1 distances, Eq. 2 threshold, step 3 initial classes, ISODATA with the
// parameters of Eq. 3-6 and the split/merge rules, key-frames nearest the final centres.

#include <memory>
#include <string_view>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/settings.hpp"
#include "keyscope/extract/threshold.hpp"
#include "keyscope/extract/tpose.hpp"  // leading_tpose_frames, for Settings::skip_leading_frames

namespace keyscope::extract {

enum class Phase { Split, Merge, Band };
std::string_view to_string(Phase phase);

struct IterationRecord {
  int iteration = 0;        // 1-based; band steps after the loop continue the numbering
  Phase phase = Phase::Split;
  int count_before = 0;
  int count_after = 0;
  int splits = 0;
  int merges = 0;
  double O_s = 0.0;         // the thresholds in force during this step
  double O_c = 0.0;
};

struct ClusterSummary {
  int first_frame = 0;
  int last_frame = 0;       // inclusive; in pose space a cluster may have gaps in between
  int size = 0;
  int key_frame = 0;        // the member nearest the centre
  double dispersion = 0.0;  // mean Eq. 1 distance of the members to the centre
};

// Everything the viewer shows of one extraction.
struct ExtractionResult {
  int frame_count = 0;
  double frame_time = 0.0;
  std::vector<double> joint_weights;   // Eq. 1's w_t, per joint
  std::vector<int> feature_columns;    // the channel columns Eq. 1 and the centres cover
  std::vector<double> dif;             // step 1: dif[i] = sim(F_i, F_i+1), 0-based
  Threshold threshold;                 // step 2: order, dispersion curve, T, D_T and its pair
  // Frames skipped by Settings::skip_leading_frames have class and cluster -1 (and are keys).
  std::vector<int> initial_class;      // step 3: class of every frame
  int initial_class_count = 0;
  // Eq. 3-6 as used for this clip.
  int K = 0;
  double O_N = 0.0;
  double O_s = 0.0;                    // initial value, Eq. 4
  double O_c = 0.0;                    // initial value, Eq. 5 (= D_T)
  int L = 0;
  int I = 0;
  std::vector<IterationRecord> iterations;
  int iterations_run = 0;
  bool reached_expected_count = false; // the loop ended because the count reached K
  std::vector<int> cluster;            // final cluster of every frame, clusters ordered by first frame
  std::vector<ClusterSummary> clusters;
  base::ChannelMatrix centres;         // clusters x feature_columns.size()
  base::KeySet keys;                   // nearest frame to each centre, plus first and last frame
};

// Where the final cluster count came from: the split and merge rules (the loop; Rules), or the
// band step after it (Settings::enforce_count_band), which changed the count because the loop
// ended outside [K/2, 2K] (Band: the rules stalled, as when Eq. 2 collapses).
enum class CountSource { Rules, Band };
CountSource count_source(const ExtractionResult& result);
std::string_view to_string(CountSource source);

// Runs the pipeline. Throws std::invalid_argument when the settings do not validate (the message
// lists every problem) or a custom weight names a joint the clip lacks. Deterministic; per
// iteration O(N * R) for runs (R = rotation channels), O(N * R * W) in pose space (W the
// candidate window in frames, Settings::pose_window_seconds).
ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings);
// The same on Eq. 1 features computed before (isodata_features of this clip and these settings;
// others, or null, are computed afresh): a weight change then costs no pass over the channels.
// With `workers`, the per-cluster and per-pair pieces (statistics, dispersions, merge distances,
// key search) are shared among its threads: the same result, bit for bit (parallel.hpp).
ExtractionResult extract_isodata(const base::MotionData& motion, const Settings& settings,
                                 std::shared_ptr<const FrameFeatures> features, base::WorkerPool* workers = nullptr);
// The features extract_isodata uses for a clip under these settings: its angle differences,
// from the first frame after Settings::skip_leading_frames, Settings::bridged_glitches bridged.
// They do not depend on the weights.
std::shared_ptr<const FrameFeatures> isodata_features(const base::MotionData& motion, const Settings& settings);
// The mechanism behind these (a cluster's statistics, step 3's initial classes, pose space's
// window) and the tests' hook for pose space's reassignment: extract/src/isodata_detail.hpp.

// K of Eq. 3 for a clip (>= 1 when frames > 0), with the rate scaling of the settings.
int expected_cluster_count(int frames, double frame_time, const Settings& settings);
// The key count Table 1 shows for ISODATA, K + 2 (docs/paper-readings.md §7); what the baselines take when
// no count is given and ISODATA has not run.
int paper_key_count(int frames, double frame_time, const Settings& settings);

}  // namespace keyscope::extract
