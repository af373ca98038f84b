#pragma once
// Every setting of the paper's pipeline (Zhang et al., adaptive threshold + ISODATA) with its
// default, unit and source. Section numbers "§n" are those of docs/paper-readings.md, which says
// each reading taken, the option for the other, and measures one against the other.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/words.hpp"

namespace keyscope::extract {

// Eq. 1's per-joint weights w_t.
enum class WeightScheme {
  // w_t proportional to the number of joints in t's subtree (t included), normalised to sum 1:
  // "the parent joint [is] important" (§1) with values taken from the skeleton itself.
  Hierarchy,
  Equal,   // w_t = 1/n for the n joints with rotation channels
  Custom,  // by joint name (Settings::custom_weights), then normalised to sum 1
};

// How Eq. 1 takes the difference of two Euler angles (§1).
enum class AngleDifference {
  Wrapped,  // wrapped to (-180, 180]: a 359-degree step is the 1-degree turn it is (default)
  Raw,      // the plain difference, as printed
};

// Eq. 1's per-joint term ||F_i,t - F_j,t|| (§1, docs/paper-readings.md "Eq. 1: Euler or
// rotation reading"). The paper writes it on the joint's Euler triple; at gimbal lock (a joint
// at X ~ 90 degrees in ZXY order) the triple's outer angles swing by 100+ degrees in a frame in
// which the joint barely turns, and that swing, not the motion, then decides Eq. 2's threshold.
enum class FrameMetric {
  Euler,     // the norm of the Euler-triple difference, as printed (AngleDifference applies) (default)
  Rotation,  // the angle of the joint's relative rotation, degrees, from its quaternions
};

// Eq. 2's class dispersion delta^2, whose printed form lacks a square (§2). Step 2 "takes the
// data in Dif as a set of samples to cluster and divide into two categories".
enum class Dispersion {
  // delta^2 = sum (D_i - mean)^2, the class's sum of squared deviations (T times its variance):
  // the minimum of delta_1^2 + delta_2^2 is then the two-class clustering (2-means) of Dif.
  // Default: the two literal readings below put the minimum at T = 1 on every CMU clip (a class
  // of one value has no dispersion at all), against Picture 1's T = 36 of 417.
  Within,
  Variance,  // delta^2 = 1/T * sum (D_i - mean)^2: the class variance
  Printed,   // delta^2 = 1/T * sqrt(sum (D_i - mean)^2): as printed with the square restored
};

// Step 3: how the initial classes are cut (§3).
enum class InitialClasses {
  CentreScan,    // a frame at distance >= D_T from its class's running mean starts a class (default)
  AdjacentCut,   // a class ends wherever D_i >= D_T: exactly T + 1 classes as in Picture 1
};

// What a cluster is (§6).
enum class ClusterSpace {
  Runs,   // clusters stay runs of consecutive frames; split = a cut inside the run (default)
  Pose,   // ISODATA in pose space: every frame goes to its nearest centre each iteration, among
          // the clusters of its temporal window (pose_window_seconds; inf: classic ISODATA)
};

// How K and O_N, given for 120 Hz (Eq. 3), follow other frame rates (§4).
enum class RateScaling {
  PerSecond,  // K = floor(N * (120 Hz / rate) / 25): the same keys per second as at 120 Hz (default)
  PerFrame,   // K = floor(N / 25) whatever the rate, as printed
};

// Whether O_s and O_c follow the classification after each split or merge step (§4).
enum class ThresholdUpdate {
  Static,   // O_s and O_c stay the values of Eq. 4 and 5 on the first step's D_T pair (default)
  Dynamic,  // re-run Eq. 2 on the distances of adjacent cluster centres, Eq. 4/5 on that pair
};

struct Settings {
  // Eq. 1
  WeightScheme weights = WeightScheme::Hierarchy;
  std::vector<std::pair<std::string, double>> custom_weights;  // joint name -> weight (>= 0)
  // Custom from the API: one weight per MotionData::joints entry (the viewer's sliders); when
  // given, names in custom_weights override entries of it. Empty: every joint starts at
  // unnamed_weight.
  std::vector<double> joint_weight_values;
  double unnamed_weight = 1.0;  // Custom: weight of joints the list does not name (before normalising)
  AngleDifference angle_difference = AngleDifference::Wrapped;  // FrameMetric::Euler only
  FrameMetric distance = FrameMetric::Euler;

  // Eq. 2 and step 3
  Dispersion dispersion = Dispersion::Within;
  InitialClasses initial_classes = InitialClasses::CentreScan;

  // Frames at the start that take no part in the clustering and are all keys: 1 for the T-pose
  // that the cgspeed conversion of the CMU database puts before the motion (its step to frame 1
  // dwarfs every other Dif and would be the threshold). The CLI sets it when the motion layer
  // recognises that frame (`--tpose auto`, leading_tpose_frames()).
  int skip_leading_frames = 0;
  // Marker glitches (extract/glitches.hpp) that the pipeline bridges: Eq. 1's features of the
  // glitching joint in those frames are the straight line between the frames around (the CLI and
  // the viewer fill it under `--glitches auto` with find_glitches of the clip). One outlier step
  // must not decide the 2-class split of Dif (Eq. 2), nor start classes or pull centres: bridged,
  // the glitch's steps are ordinary steps of the joint's motion. Eq. 7 and the position errors
  // still compare with the clip as it is.
  std::vector<Glitch> bridged_glitches;

  // ISODATA, Eq. 3-6
  ClusterSpace cluster_space = ClusterSpace::Runs;
  RateScaling rate_scaling = RateScaling::PerSecond;
  double reference_rate_hz = 120.0;      // Hz: the rate Eq. 3 is stated for ("120 Hz")
  double frames_per_cluster = 25.0;      // frames at the reference rate: K = floor(N / 25), Eq. 3
  double min_cluster_frames = 25.0;      // O_N, frames at the reference rate ("O_N = 25")
  // L: most merges per iteration. The paper gives no number; 0 means "half the current count",
  // its own bound ("the classification number after each iteration is at most half the number
  // of the last classification", under Eq. 6).
  int max_merges_per_iteration = 0;
  int max_iterations = 0;                // I; 0 means Eq. 6: I = floor(N / (2K))
  ThresholdUpdate threshold_update = ThresholdUpdate::Static;
  // ClusterSpace::Pose only (§6 reading, docs/paper-readings.md §6): the temporal candidate
  // window W, seconds (frames: W / frame time, rounded, at least 1). A frame may move only to a
  // cluster with a member among frames f-W .. f+W (its own cluster always is one), so the
  // reassignment costs O(N W R) instead of O(N x clusters x R). +infinity (or any W as long as
  // the clip) is the exhaustive reassignment of classic ISODATA. Default chosen by measurement
  // on the three CMU clips (docs/paper-readings.md §6).
  double pose_window_seconds = 0.5;
  // After the last iteration, merge (split) until the count lies in [K/2, 2K], the band the
  // split/merge rules aim at (§5); the paper's loop can end outside it after I iterations.
  bool enforce_count_band = true;

  // Validation: one line per problem, empty when the settings can be used.
  std::vector<std::string> validate() const;
};

// Each enum's words (words.hpp: parse and word_of read them). The CLI's flags take them, except
// WeightScheme::Custom's "custom": --weights takes a file there.
template <> std::span<const std::string_view> words<WeightScheme>();
template <> std::span<const std::string_view> words<AngleDifference>();
template <> std::span<const std::string_view> words<FrameMetric>();
template <> std::span<const std::string_view> words<Dispersion>();
template <> std::span<const std::string_view> words<InitialClasses>();
template <> std::span<const std::string_view> words<ClusterSpace>();
template <> std::span<const std::string_view> words<RateScaling>();
template <> std::span<const std::string_view> words<ThresholdUpdate>();

std::string_view to_string(WeightScheme v);
std::string_view to_string(AngleDifference v);
std::string_view to_string(FrameMetric v);
std::string_view to_string(Dispersion v);
std::string_view to_string(InitialClasses v);
std::string_view to_string(ClusterSpace v);
std::string_view to_string(RateScaling v);
std::string_view to_string(ThresholdUpdate v);

}  // namespace keyscope::extract
