#pragma once
// What one analysis run is asked for: a key-frame method and its count, or an error budget, the
// pipeline's settings and the reconstruction. The CLI's flags and the viewer's panels both fill
// one of these; the words of every setting are the library's (extract/words.hpp).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/settings.hpp"
#include "keyscope/extract/tpose.hpp"
#include "keyscope/motion/clip.hpp"

namespace keyscope::analysis {

struct LoadedClip;

// An error budget (`--max-error 1cm|10mm|0.02m|2deg`): the largest joint position error in cm,
// or the largest rotation channel error in degrees.
struct Tolerance {
  enum class Kind { Position, Channel } kind = Kind::Position;
  double value = 0.0;  // cm for Position, degrees for Channel
  std::string text;    // as given
};
// "1cm", "10mm", "0.02m", "2deg" (a positive number, then a unit). False for anything else.
bool parse_tolerance(std::string_view text, Tolerance& out);

struct Request {
  std::string method = "isodata";  // a name of extract::key_methods()
  // The count of the fixed-count methods; 0: the count ISODATA finds with the same settings.
  int keys = 0;
  // When set, replaces method and count: the fewest keys within the budget (method "budget").
  std::optional<Tolerance> max_error;
  // Frames every method keeps as keys (`--pin`; sorted or not, duplicates allowed, each in the
  // clip: run() refuses others). The exact optimum and the budget keep them as forced keys of
  // their search (the fewest / best key sets that hold them); every other method gets them
  // added to its own keys (extract::select_keys).
  base::KeySet pinned;
  // The pipeline's settings. skip_leading_frames and bridged_glitches are not read from here:
  // they follow from `tpose` and `glitches` on the clip (settings_for).
  extract::Settings settings;
  extract::Interpolation interpolation = extract::Interpolation::Linear;
  extract::LeadingTPose tpose = extract::LeadingTPose::Auto;
  extract::GlitchHandling glitches = extract::GlitchHandling::Auto;
};

// The request's settings completed for the clip: the T-pose frames to skip (auto: the clip's
// answer found at load) and its glitches to bridge.
extract::Settings settings_for(const LoadedClip& clip, const Request& request);

// A weights file: one "<joint name> <weight>" per line (the weight is the last word, so names may
// hold spaces), '#' starts a comment, blank lines are skipped; joints it does not name keep
// weight 1 (extract::Settings::unnamed_weight). Throws InputError naming the file and line.
std::vector<std::pair<std::string, double>> read_weights_file(const std::string& path, const motion::Clip& skeleton);

}  // namespace keyscope::analysis
