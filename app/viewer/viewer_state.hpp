#pragma once
// The viewer's state model: everything the window shows, as plain data and pure logic (no GL, no
// ImGui). The window, `keyscope render` and the UI-state tests drive the same object; what the
// panels draw is read from here, and every user action is a method here.
//
// Loading and extraction come in as functions (ClipLoader, Extractor), so that the state logic is
// tested against doubles; viewer/library_bridge.cpp supplies the real ones, the analysis core's
// read_clip and run.

#include <Eigen/Core>

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/loaded_clip.hpp"
#include "analysis/request.hpp"
#include "analysis/run.hpp"
#include "playback.hpp"

namespace keyscope::viewer {

// World positions of every drawn point (joints and end sites), frames x (3 * points), row-major so
// one frame is contiguous: what the skeleton renderer draws for a frame.
using PositionMatrix = motion::PositionMatrix;

// The clip the viewer shows is the analysis core's (app/analysis/loaded_clip.hpp): the same
// object `keyscope extract` measures, loaded once.
using analysis::LoadedClip;

struct LoadResult {
  std::shared_ptr<const LoadedClip> clip;  // null on failure
  std::string error;                       // file, line, what was expected
};
using ClipLoader = std::function<LoadResult(const std::string& path)>;

enum class WeightPreset { Hierarchy, Equal, NoFingersAndThumbs, Custom };

// The user's edits of the key set (a click on a key marker, K, Delete). They outlive re-runs of
// the method (a weight change, another method): pinned and added frames are forced keys of every
// run (`keyscope extract --pin`: the optimum and the budget keep them as constraints, the other
// methods add them), removed frames are taken out of every run's keys (an exclusion; the first
// and last frame cannot be removed: every reconstruction needs them).
struct KeyEdits {
  base::KeySet pinned;   // keys the method found that the user pinned
  base::KeySet added;    // frames the user made keys that were none
  base::KeySet removed;  // keys the method found that the user removed
  bool empty() const { return pinned.empty() && added.empty() && removed.empty(); }
  // The forced keys of a run: pinned and added, sorted.
  base::KeySet forced() const;
  bool operator==(const KeyEdits&) const = default;
};

// What the method panel sets. The method names are the extraction library's (Extractor::methods).
struct ExtractionRequest {
  std::string method = "isodata";
  int keys = 0;  // key count for the fixed-count methods; 0 = the count ISODATA finds
  // Error budget: > 0 replaces method and count by the fewest keys whose largest joint position
  // error (cm) or largest rotation channel error (degrees) stays within it, as
  // `keyscope extract --max-error 1cm|2deg` chooses them.
  double max_error = 0.0;
  bool max_error_degrees = false;
  // Which preset the weights come from (Custom: the values below are the user's). The library
  // is asked for the preset itself, so a preset's keys are exactly `keyscope extract --weights`'s.
  WeightPreset weight_preset = WeightPreset::Hierarchy;
  // The settings' words are the library's (`keyscope extract --interp/--angles/--distance/--clusters`).
  extract::Interpolation interpolation = extract::Interpolation::Linear;
  extract::AngleDifference angle_difference = extract::Settings{}.angle_difference;
  extract::FrameMetric distance = extract::Settings{}.distance;  // Eq. 1's per-joint term
  extract::ClusterSpace cluster_space = extract::Settings{}.cluster_space;  // paper-readings.md §6
  std::vector<double> joint_weights; // one per motion.joints entry
  KeyEdits edits;                    // the user's key edits, applied to every run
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
  double time_ms = 0.0;               // the extraction alone
  double follow_up_ms = 0.0;          // reconstruction, its FK and the error measures
  std::string error;                  // non-empty when the method refused the input
  // The analysis core's run the figures above come from: its reconstruction is drawn, its JSON
  // exported. Null for an extraction that failed (and for test doubles that need none).
  std::shared_ptr<const analysis::Run> run;

  // World positions of the reconstruction (FK of the reconstructed channels); empty without a run.
  const PositionMatrix& reconstruction() const;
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

// One run's cancellation and progress, shared by the state and the thread that runs it.
struct RunControl {
  std::atomic<bool> cancelled{false};  // a newer change (or the state's end) superseded the run
  std::atomic<double> progress{0.0};   // share of the run done, 0 to 1
};

struct Extractor {
  std::vector<std::string> methods;  // every method the library has, first is the default
  // `previous` is the result shown until now (nullptr for a new clip): what does not change
  // between the two (the reconstruction of a segment whose two keys stay) may be reused. It holds
  // the shown result's method, keys and run (not its per-frame curves). Called on the state's
  // run thread when the state runs in the background (RunScheduling), so it must not touch
  // anything but its arguments and what it owns.
  std::function<ExtractionView(const LoadedClip&, const ExtractionRequest&, const ExtractionView* previous)> run;
  // The same run, stopping early once control.cancelled is set (its result is dropped anyway)
  // and raising control.progress. Empty: `run` serves, uncancelled.
  std::function<ExtractionView(const LoadedClip&, const ExtractionRequest&, const ExtractionView* previous,
                               RunControl& control)>
      run_controlled;
  std::function<std::vector<double>(const LoadedClip&, WeightPreset)> preset_weights;
  // Every method at `key_count` keys (with the request's settings), in the library's order.
  std::function<std::vector<MethodComparison>(const LoadedClip&, const ExtractionRequest&, int key_count)> compare;
};

// When a change's run happens. Every change starts a run on the state's own run thread (one run
// at a time: the clip's worker pool is not reentrant); the frame of the change then waits for
// it at most wait_ms on a clip under long_clip_frames frames, long_wait_ms on a longer one. A
// run that is not done by then lands in a later frame (poll_runs), and the panels keep the
// result shown until then. Infinite waits (the default: `keyscope render`, the tests on the
// library) run on the calling thread, every result in place when the change returns.
struct RunScheduling {
  int long_clip_frames = 5000;
  double wait_ms = std::numeric_limits<double>::infinity();
  double long_wait_ms = std::numeric_limits<double>::infinity();
  // Once a clip's first result is shown, run the same request again on the run thread and drop
  // its result (never shown, never counted): the thread's buffers (the second result a change
  // builds next to the shown one, its scratch) are then allocated and touched before the first
  // change needs them. Without it the first weight change's run on 01_03 took 14-18 ms, the
  // later ones 5. A newer change supersedes it like any run. The window sets it.
  bool warm_up = false;
  // Run a long clip's runs (long_clip_frames and up, the ones no frame waits for) at a lower
  // priority than the UI (thread_priority.hpp), so that frames stay within 16 ms on a busy
  // machine while they go; a short clip's, which the frame of the change waits for, at the
  // normal one. The window sets it, with clip_file_loader's `background_from_frames` for the
  // clip's worker pool.
  bool background_priority = false;
};

class RunThread;
struct PictureLayouts;    // picture_inputs.hpp
struct PreparedPictures;  // picture_inputs.hpp

class ViewerState {
 public:
  ViewerState(ClipLoader loader, Extractor extractor, RunScheduling scheduling = {});
  ~ViewerState();  // cancels a run still going and waits for its thread
  ViewerState(ViewerState&&) noexcept;  // the run thread goes along (its runs own their inputs)
  ViewerState& operator=(ViewerState&&) noexcept;

  // --- the clip ----------------------------------------------------------------------------
  // Loads a file. On failure the current clip, its extraction and playback stay as they were and
  // the error is kept for the window to show; returns false.
  bool open(const std::string& path);
  // Uses an already loaded clip (tests, drag-and-drop after a background load).
  void set_clip(std::shared_ptr<const LoadedClip> clip);
  const LoadedClip* clip() const { return clip_.get(); }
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
  void set_interpolation(extract::Interpolation interpolation);
  void set_angle_difference(extract::AngleDifference difference);
  void set_distance(extract::FrameMetric distance);
  void set_cluster_space(extract::ClusterSpace space);
  // Clamped to [0, 1]. Each change is one undo step, except that the changes of one slider drag
  // (`continues_drag`, until end_weight_drag) are one together.
  void set_joint_weight(int joint, double weight, bool continues_drag = false);
  void end_weight_drag() { drag_joint_ = -1; }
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

  // The current key-frames as `keyscope extract --json` writes them (analysis::to_json of the
  // run shown: the same bytes but time_ms; "" without a run). With key edits the keys are the
  // edited set: "pinned" lists the forced keys (pinned and added) as `extract --pin` does, so a
  // pin-only edit gives the bytes of `keyscope extract --json --pin ...`; "added" and "removed"
  // say which keys were added and removed by hand (only when there are some).
  std::string export_json() const;
  // The same as a JSON document (null without a run), for exports that add to it.
  nlohmann::json export_document() const;

  // --- key edits and undo -------------------------------------------------------------------
  // The user's edits (KeyEdits: they hold across re-runs). Every edit re-runs the extraction at
  // once, so the reconstruction, the error curve and the figures follow in the same frame.
  const KeyEdits& edits() const { return request_.edits; }
  // A click on the marker of key `frame`: pins a found key, unpins a pinned one, takes back an
  // added one. No effect on a frame that is no key.
  void toggle_pin(int frame);
  // K: a key at the playhead. A removed key comes back; a frame that is no key becomes an added
  // key; a found key becomes pinned.
  void add_key_at_playhead();
  // Delete: the key at the playhead goes. An added key is taken back; a found (or pinned) key is
  // removed (an exclusion). The first and last frame stay.
  void remove_key_at_playhead();
  // Undo and redo of key edits and weight changes (sliders and presets), one step each.
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  void undo();
  void redo();

  // --- the extraction result ---------------------------------------------------------------
  const ExtractionView& extraction() const { return extraction_; }
  // Keys present now and absent before the last change, and the reverse (the timeline marks them).
  const base::KeySet& added_keys() const { return added_keys_; }
  const base::KeySet& removed_keys() const { return removed_keys_; }
  // How many extraction results have been shown (each change of settings runs one; a superseded
  // run is never shown).
  int extraction_count() const { return extraction_count_; }

  // --- runs in the background (RunScheduling) -------------------------------------------------
  // Called once a frame, before the panels: swaps in the newest change's result once its run is
  // done, whole (keys, curves, reconstruction together). True when it swapped one in.
  bool poll_runs();
  // Waits for the newest change's run and swaps it in (a comparison, a screenshot, the end of
  // a scripted run need the result of every change made).
  void finish_runs();
  // Whether a change's result is still to come; how far its run is (0 to 1) and for how long.
  bool run_pending() const { return run_pending_; }
  double run_progress() const;
  double run_elapsed_ms() const;
  // The last result swapped in: its run's time from the change to the result in place, in ms.
  double last_run_wall_ms() const { return last_run_wall_ms_; }

  // --- the panels' pictures, rasterized with a background run's result (picture_inputs.hpp) ---
  // The layouts the panels drew their pictures in this frame (draw_ui hands them over): a run
  // that ends on the run thread builds and rasterizes its result's pictures for the latest
  // layouts there, so that the frame that swaps a long clip's result in need not.
  void set_picture_layouts(const PictureLayouts& layouts);
  // The pictures prepared with the result shown now; null when there are none (a result run on
  // this thread, no layouts yet). Immutable: a panel whose input equals the prepared one
  // installs a copy of its picture instead of rasterizing (the same pixels).
  const PreparedPictures* prepared_pictures() const { return prepared_pictures_.get(); }

  // --- selection ---------------------------------------------------------------------------
  int selected_cluster() const { return selected_cluster_; }
  void select_cluster(int cluster);  // -1 clears; out of range clears
  void jump_to_key(int key_index);   // seeks to the key's frame
  // The key-frame nearest the current frame in the given direction (+1 next, -1 previous).
  void jump_to_adjacent_key(int direction);

 private:
  void rerun_extraction();
  // What an undo step restores: the weights and the key edits.
  struct UndoStep {
    std::vector<double> joint_weights;
    WeightPreset preset = WeightPreset::Hierarchy;
    KeyEdits edits;
  };
  UndoStep current_step() const;
  void push_undo();  // before an undoable change
  void restore(const UndoStep& step);
  void set_edits(KeyEdits edits);  // one undo step, then a re-run
  // Shows `next`, marking the keys it adds and removes against the result shown until now.
  void show(ExtractionView next);

  ClipLoader loader_;
  Extractor extractor_;
  RunScheduling scheduling_;
  std::shared_ptr<const LoadedClip> clip_;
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
  std::vector<UndoStep> undo_;
  std::vector<UndoStep> redo_;
  int drag_joint_ = -1;  // the joint whose slider drag is one undo step so far (-1: none)
  int requested_run_ = 0;       // the newest change's run (the only one whose result is shown)
  bool run_pending_ = false;    // its result is not shown yet
  bool shown_of_this_clip_ = false;  // a result of the current clip is shown (else no key diff)
  void warm_up_runs();
  std::shared_ptr<const ExtractionView> lent_previous() const;
  std::chrono::steady_clock::time_point run_started_;
  double last_run_wall_ms_ = 0.0;
  std::shared_ptr<const PictureLayouts> picture_layouts_;      // as handed to the run thread
  std::shared_ptr<const PreparedPictures> prepared_pictures_;  // with the result shown now
  std::unique_ptr<RunThread> runs_;  // last: its thread ends before the rest goes
};

// Sorted set differences (a \ b) of two sorted key sets.
base::KeySet key_difference(const base::KeySet& a, const base::KeySet& b);

// The first joint (file order) whose rotation changes during the clip, -1 if none: the slider
// the benchmarks move (CMU's LHipJoint, joint 1, never turns, so its weight moves no key).
int first_turning_joint(const base::MotionData& motion);

}  // namespace keyscope::viewer
