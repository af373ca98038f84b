#pragma once
// What the commands that extract share: the extraction options (one flag per setting of
// keyscope::extract::Settings) and the analysis request they describe (app/analysis runs it).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

#include "analysis/loaded_clip.hpp"
#include "analysis/request.hpp"
#include "analysis/run.hpp"
#include "cli_common.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/settings.hpp"
#include "keyscope/extract/tpose.hpp"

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
  std::string glitches{extract::to_string(extract::GlitchHandling::Auto)};
  double pose_window = extract::Settings{}.pose_window_seconds;  // seconds (--clusters pose only)
  int max_merges = 0;                  // L (0: half the count)
  int iterations = 0;                  // I (0: Eq. 6)
  bool no_band = false;
  std::string pin;  // --pin: frames kept as keys, "0,120,350" (empty: none)
};

// "0,120,350" as frames; false for anything but whole numbers >= 0 separated by commas.
bool parse_pins(const std::string& text, base::KeySet& out);

// Adds the options above to a command (all with --help text and checked values).
void add_extract_options(CLI::App& command, ExtractOptions& options);

// The request the options describe for a clip (a weights FILE is read here, against the clip's
// joints). Throws analysis::InputError for a weights file that does not read.
analysis::Request request_from(const ExtractOptions& options, const analysis::LoadedClip& clip);

// `--threads N` for the commands that make one run (extract, export, reduce): the run's threads,
// 0 (the default) for every core. The results are the same bit for bit for any count.
void add_threads_option(CLI::App& command, int& threads);
// Gives the clip a worker pool of that many threads (none for 1) and the run options that use it.
analysis::RunOptions threads_for(analysis::LoadedClip& clip, int threads);

// Writes JSON (analysis::json_text) to `path` atomically, or to stdout for "-".
void write_json(const std::string& path, const nlohmann::json& json);

// "3.4521", "-inf" for an exact reconstruction.
std::string format_eq7(double eq7);

}  // namespace keyscope::cli
