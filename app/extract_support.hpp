#pragma once
// What `keyscope extract`, `compare` and `table` share: the extraction options (one flag per
// setting of keyscope::extract::Settings), running a key-frame method on a clip and measuring
// its reconstruction (Eq. 7 over the rotation channels, world joint position error by forward
// kinematics), and the JSON of one run.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "keyscope/extract/error.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/settings.hpp"
#include "keyscope/extract/tpose.hpp"
#include "cli_common.hpp"
#include "keyscope/motion/clip.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::cli {

struct ExtractOptions {
  // Each setting's default in the library's words (extract/words.hpp), the words its flag takes.
  std::string weights{extract::to_string(extract::Settings{}.weights)};  // or a weights FILE
  std::string interp{extract::to_string(extract::Interpolation::Linear)};
  std::string angles{extract::to_string(extract::Settings{}.angle_difference)};
  std::string distance{extract::to_string(extract::Settings{}.distance)};  // Eq. 1's per-joint term
  std::string dispersion{extract::to_string(extract::Settings{}.dispersion)};
  std::string initial{extract::to_string(extract::Settings{}.initial_classes)};
  std::string clusters{extract::to_string(extract::Settings{}.cluster_space)};
  std::string rate{extract::to_string(extract::Settings{}.rate_scaling)};
  std::string thresholds{extract::to_string(extract::Settings{}.threshold_update)};
  std::string tpose{extract::to_string(extract::LeadingTPose::Auto)};
  std::string glitches = "auto";       // auto (left out of Eq. 2) | keep
  double pose_window = extract::Settings{}.pose_window_seconds;  // seconds (--clusters pose only)
  int max_merges = 0;                  // L (0: half the count)
  int iterations = 0;                  // I (0: Eq. 6)
  bool no_band = false;
};

// Adds the options above to a command (all with --help text and checked values).
void add_extract_options(CLI::App& command, ExtractOptions& options);

// The clip prepared for extraction: its MotionData, settings from the options (weights file read
// here: bad content is a clear message naming file and line, exit 2), the world positions of
// every point for the position error, and the clip's length unit in cm.
struct PreparedClip {
  const motion::Clip* clip = nullptr;
  base::MotionData motion;
  extract::Settings settings;
  extract::Interpolation interpolation = extract::Interpolation::Linear;
  motion::PositionMatrix positions;
  double units_to_cm = 1.0;
  std::string unit_name;
  // Marker glitches of the clip (extract::find_glitches), found whatever --glitches says; under
  // `auto` the pipeline bridges them (Settings::bridged_glitches).
  std::vector<extract::Glitch> glitches;
};
PreparedClip prepare_clip(const motion::Clip& clip, const ExtractOptions& options);

// One method's run on a prepared clip.
struct MethodRun {
  std::string method;
  base::KeySet keys;
  double time_ms = 0.0;                             // the key selection alone
  std::optional<extract::ExtractionResult> isodata; // the pipeline's full result (isodata only)
  extract::ChannelError eq7;
  extract::PositionError position;
};

// key_count <= 0: the method's own count. Unknown method: message, exit 2.
MethodRun run_method(const PreparedClip& prepared, const std::string& method, int key_count);

// The measurement of given keys (Eq. 7 and position error), of any key set (run_method ends with it).
MethodRun measure_keys(const PreparedClip& prepared, std::string method, base::KeySet keys, double time_ms);

// The world positions of every point for a channel matrix of the clip's layout.
motion::PositionMatrix positions_for(const motion::Clip& clip, const base::ChannelMatrix& channels);

// The world positions of the reconstruction `reconstruction` of the prepared clip from `keys`
// (extract::reconstruct with prepared.interpolation): linear, the keys' rows and those outside
// the keys copied from prepared.positions and every segment by
// motion::linear_reconstruction_positions (no sincos per frame); slerp, positions_for. What
// measure_keys and the viewer measure (the viewer's rows bit for bit these).
motion::PositionMatrix reconstruction_positions(const PreparedClip& prepared, const base::KeySet& keys,
                                                const base::ChannelMatrix& reconstruction,
                                                base::WorkerPool* workers = nullptr);

// The JSON of one run: frames, frame_time, method, keys, clusters, threshold{T, D_T, curve},
// error{eq7, position_mean, position_max, ...}, time_ms, and more (docs/commands.md).
nlohmann::json run_json(const PreparedClip& prepared, const MethodRun& run);

// Reads the BVH file at `path`: warnings on stderr, an error on stderr (file:line:column: what
// was expected) and Exit{2}.
motion::Clip load_clip_or_exit(const std::string& path);
// The same, then the motion options applied (apply_motion_options: the position-channel reading
// and the Euler filter).
motion::Clip load_clip_or_exit(const std::string& path, const MotionOptions& motion_options);

// Writes `bytes` through keyscope::io::write_file_atomic (temporary file + rename); a failure on
// stderr and Exit{1}.
void write_file_or_exit(const std::string& path, std::string_view bytes);

// The text every JSON output of the commands is: json.dump(1) and a newline (the viewer's key
// export writes the same).
std::string json_text(const nlohmann::json& json);

// Writes JSON to `path` atomically, or to stdout for "-".
void write_json(const std::string& path, const nlohmann::json& json);

// "3.4521", "-inf" for an exact reconstruction.
std::string format_eq7(double eq7);

}  // namespace keyscope::cli
