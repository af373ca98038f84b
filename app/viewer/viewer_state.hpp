#pragma once
// The viewer's state model: everything the window shows, as plain data and pure logic (no GL, no
// ImGui). The window, `keyscope render` and the UI-state tests drive the same object; what the
// panels draw is read from here, and every user action is a method here.
//
// Loading and extraction come in as functions (ClipLoader, Extractor) so that this file does not
// depend on the reader's or the extraction library's types; viewer/library_bridge.cpp supplies
// the real ones (keyscope::motion's reader + FK, keyscope::extract's methods).

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/glitches.hpp"
#include "playback.hpp"

namespace keyscope::viewer {

// World positions of every drawn point (joints and end sites), frames x (3 * points), row-major so
// one frame is contiguous: what the skeleton renderer draws for a frame.
// (The same layout keyscope::motion's forward kinematics and extract's position_error use.)
using PositionMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A clip as the viewer holds it: the channels, the skeleton's drawable points and their forward
// kinematics cached for every frame (computed once at load, never per UI frame).
struct ViewerClip {
  std::string path;
  std::string name;                     // file name, for titles
  base::MotionData motion;              // the extraction library's input
  std::vector<std::string> warnings;    // the reader's warnings, shown in the window
  std::vector<std::string> point_names; // joints and end sites, depth-first
  std::vector<int> point_parents;       // -1 for a root
  std::vector<int> point_joint;         // index into motion.joints, -1 for an end site
  PositionMatrix positions;             // FK of motion.channels
  double units_to_cm = 1.0;             // from the reader's units guess
  // Marker glitches (extract/glitches.hpp), found at load: marked on the timeline, and their
  // steps kept out of Eq. 2 as `keyscope extract --glitches auto` keeps them.
  std::vector<extract::Glitch> glitches;
  // The box of every point over every frame, when the loader has measured it (scene.hpp's
  // clip_bounds uses it instead of a pass over all frames per UI frame).
  bool bounds_known = false;
  Eigen::Vector3f bounds_min = Eigen::Vector3f::Zero();
  Eigen::Vector3f bounds_max = Eigen::Vector3f::Zero();
  // FK of any channel matrix of this skeleton (the reconstruction's), same layout as positions.
  std::function<PositionMatrix(const base::ChannelMatrix&)> forward_kinematics;
  // The extractor's own data of this clip (the library bridge keeps the commands' PreparedClip
  // there, for the export, the error budget and the comparison); null for test doubles.
  std::shared_ptr<void> library_clip;

  int frame_count() const { return motion.frame_count(); }
  int point_count() const { return static_cast<int>(point_names.size()); }
};

struct LoadResult {
  std::shared_ptr<const ViewerClip> clip;  // null on failure
  std::string error;                       // file, line, what was expected
};
using ClipLoader = std::function<LoadResult(const std::string& path)>;

enum class Interpolation { Linear, Slerp };
// Eq. 1's per-joint term (`keyscope extract --distance euler|rotation`).
enum class DistanceReading { Euler, Rotation };
enum class WeightPreset { Hierarchy, Equal, NoFingersAndThumbs, Custom };

// What the method panel sets. The method names are the extraction library's (Extractor::methods).
struct ExtractionRequest {
  std::string method = "isodata";
  int keys = 0;  // key count for the fixed-count methods; 0 = the count ISODATA finds
  // Error budget (issue 5): > 0 replaces method and count by the fewest keys whose largest joint
  // position error (cm) or largest rotation channel error (degrees) stays within it, as
  // `keyscope batch/reduce --max-error 1cm|2deg` chooses them.
  double max_error = 0.0;
  bool max_error_degrees = false;
  // Which preset the weights come from (Custom: the values below are the user's). The library
  // is asked for the preset itself, so a preset's keys are exactly `keyscope extract --weights`'s.
  WeightPreset weight_preset = WeightPreset::Hierarchy;
  Interpolation interpolation = Interpolation::Linear;
  bool wrap_angles = true;           // the Euler reading's angle differences
  DistanceReading distance = DistanceReading::Euler;
  bool pose_space_clusters = false;  // paper-notes.md section 6: runs (default) or pose space
  std::vector<double> joint_weights; // one per motion.joints entry
};

struct ClusterRow {
  int first = 0;
  int last = 0;
  int size = 0;
  int key_frame = -1;
  double dispersion = 0.0;
};

// Everything the panels show of one extraction, in the viewer's own terms.
struct ExtractionView {
  std::string method;
  base::KeySet keys;
  std::vector<int> cluster_of_frame;  // empty for methods without clusters
  std::vector<ClusterRow> clusters;
  std::vector<double> dispersion_curve;  // Eq. 2 over T; empty for methods without it
  int threshold_T = -1;
  double threshold_D_T = 0.0;
  double eq7 = 0.0;               // Eq. 7 over the rotation channels
  double position_mean_cm = 0.0;  // world joint position error of the reconstruction
  double position_max_cm = 0.0;
  std::vector<double> frame_error_cm;  // mean joint position error per frame (the timeline curve)
  PositionMatrix reconstruction;      // FK of the reconstructed channels
  Interpolation interpolation = Interpolation::Linear;  // how `reconstruction` was made
  double time_ms = 0.0;               // the extraction alone
  double follow_up_ms = 0.0;          // reconstruction, its FK and the error measures
  std::string error;                  // non-empty when the method refused the input
  // The extractor's own record of the run (the bridge: the commands' MethodRun, which the
  // export writes); null for test doubles.
  std::shared_ptr<const void> library_run;
};

// One row of the comparison panel: a method of the library at the current key count.
struct MethodComparison {
  std::string method;
  int keys = 0;                   // ISODATA finds its own count; the others take the asked one
  double eq7 = 0.0;               // Eq. 7 over the rotation channels
  double sum_squared = 0.0;       // Eq. 7's total squared error (what the optimum minimises)
  double position_mean_cm = 0.0;
  double position_max_cm = 0.0;
  double ratio_to_optimal = 0.0;  // sum_squared / the optimum's at the same count (0: unknown)
  double time_ms = 0.0;
  std::string error;              // the method refused the input
};

struct Extractor {
  std::vector<std::string> methods;  // every method the library has, first is the default
  // `previous` is the result shown until now (nullptr for a new clip): what does not change
  // between the two (the reconstruction of a segment whose two keys stay) may be reused.
  std::function<ExtractionView(const ViewerClip&, const ExtractionRequest&, const ExtractionView* previous)> run;
  std::function<std::vector<double>(const ViewerClip&, WeightPreset)> preset_weights;
  // Every method at `key_count` keys (with the request's settings), in the library's order.
  std::function<std::vector<MethodComparison>(const ViewerClip&, const ExtractionRequest&, int key_count)> compare;
  // The key-frames of a run as `keyscope extract --json` writes them.
  std::function<std::string(const ViewerClip&, const ExtractionRequest&, const ExtractionView&)> export_json;
};

class ViewerState {
 public:
  ViewerState(ClipLoader loader, Extractor extractor);

  // --- the clip ----------------------------------------------------------------------------
  // Loads a file. On failure the current clip, its extraction and playback stay as they were and
  // the error is kept for the window to show; returns false.
  bool open(const std::string& path);
  // Uses an already loaded clip (tests, drag-and-drop after a background load).
  void set_clip(std::shared_ptr<const ViewerClip> clip);
  const ViewerClip* clip() const { return clip_.get(); }
  bool has_clip() const { return clip_ != nullptr; }
  const std::string& load_error() const { return load_error_; }
  const std::string& load_error_path() const { return load_error_path_; }
  void dismiss_load_error() { load_error_.clear(); }

  // --- playback ----------------------------------------------------------------------------
  Playback& playback() { return playback_; }
  const Playback& playback() const { return playback_; }
  int frame() const { return playback_.frame(); }

  // --- method, settings, weights -------------------------------------------------------------
  const std::vector<std::string>& methods() const { return extractor_.methods; }
  const ExtractionRequest& request() const { return request_; }
  void set_method(const std::string& method);
  void set_key_count(int keys);
  void set_interpolation(Interpolation interpolation);
  void set_wrap_angles(bool wrap);
  void set_distance(DistanceReading distance);
  void set_pose_space_clusters(bool pose_space);
  void set_joint_weight(int joint, double weight);  // clamped to [0, 1]
  void apply_weight_preset(WeightPreset preset);
  WeightPreset weight_preset() const { return preset_; }
  // The error budget: value > 0 (cm, or degrees) picks the fewest keys that meet it; 0 goes back
  // to the method and its count.
  void set_error_budget(double value, bool degrees);

  // --- comparison of every method at the current key count (on demand: the optimum alone
  // takes about 200 ms on 01_03, too long for a frame) ----------------------------------------
  void compare_methods();
  const std::vector<MethodComparison>& comparison() const { return comparison_; }
  int comparison_key_count() const { return comparison_keys_; }
  // Whether the comparison was made for the extraction shown now (same settings and count).
  bool comparison_current() const { return comparison_extraction_ == extraction_count_ && !comparison_.empty(); }
  double comparison_ms() const { return comparison_ms_; }

  // The current key-frames as `keyscope extract --json` writes them ("" without a clip).
  std::string export_json() const;

  // --- the extraction result ---------------------------------------------------------------
  const ExtractionView& extraction() const { return extraction_; }
  // Keys present now and absent before the last change, and the reverse (the timeline marks them).
  const base::KeySet& added_keys() const { return added_keys_; }
  const base::KeySet& removed_keys() const { return removed_keys_; }
  // How many extractions have run (each change of settings runs one at once).
  int extraction_count() const { return extraction_count_; }

  // --- selection ---------------------------------------------------------------------------
  int selected_cluster() const { return selected_cluster_; }
  void select_cluster(int cluster);  // -1 clears; out of range clears
  void jump_to_key(int key_index);   // seeks to the key's frame
  // The key-frame nearest the current frame in the given direction (+1 next, -1 previous).
  void jump_to_adjacent_key(int direction);

 private:
  void rerun_extraction();

  ClipLoader loader_;
  Extractor extractor_;
  std::shared_ptr<const ViewerClip> clip_;
  std::string load_error_;
  std::string load_error_path_;
  Playback playback_;
  ExtractionRequest request_;
  WeightPreset preset_ = WeightPreset::Hierarchy;
  ExtractionView extraction_;
  base::KeySet added_keys_;
  base::KeySet removed_keys_;
  int extraction_count_ = 0;
  int selected_cluster_ = -1;
  std::vector<MethodComparison> comparison_;
  int comparison_keys_ = 0;
  int comparison_extraction_ = -1;
  double comparison_ms_ = 0.0;
};

// Sorted set differences (a \ b) of two sorted key sets.
base::KeySet key_difference(const base::KeySet& a, const base::KeySet& b);

// The first joint (file order) whose rotation changes during the clip, -1 if none: the slider
// the benchmarks move (CMU's LHipJoint, joint 1, never turns, so its weight moves no key).
int first_turning_joint(const base::MotionData& motion);

}  // namespace keyscope::viewer
