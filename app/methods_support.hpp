#pragma once
// What `keyscope batch` and `keyscope reduce` share: choosing the key-frames of a clip by a
// registry method at a count, or by an error budget (`--max-error 1cm`, `--max-error 2deg`: the
// fewest keys whose reconstruction stays within the tolerance), and measuring them the way
// `keyscope extract` does (extract_support.hpp).

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

#include "extract_support.hpp"

namespace keyscope::cli {

// The defaults are `keyscope extract`'s: ISODATA at its own count; another method at the count
// ISODATA finds for the clip (with the same settings) unless --keys says otherwise.
struct KeyChoice {
  std::string method = "isodata";
  int keys = 0;           // 0: ISODATA's count for the clip
  std::string max_error;  // empty: method and count decide
};

// --method, --keys, --max-error (with --help text and checked values).
void add_key_choice_options(CLI::App& command, KeyChoice& choice);

struct Tolerance {
  enum class Kind { Position, Channel } kind = Kind::Position;
  double value = 0.0;  // cm for Position, degrees for Channel
  std::string text;    // as given
};
// "1cm", "10mm", "0.02m", "2deg" (a number, then a unit). False for anything else.
bool parse_tolerance(std::string_view text, Tolerance& out);

// The budget's keys: the fewest (exact breadth-first search, max_error.hpp) so that the largest
// joint position error (Position) or the largest rotation channel error (Channel) of the
// chord reconstruction stays within the tolerance, then, when the clip's own reconstruction
// (slerp, or forward kinematics of the interpolated channels) still exceeds it somewhere, a key
// added at the worst frame of each such segment until it does not. The result meets the
// tolerance by the measure `extract` reports.
base::KeySet budget_keys_for(const PreparedClip& prepared, const Tolerance& tolerance);

// The keys and their measurement for a choice. Method name in the run: the method, or
// "budget" for --max-error. Unknown method or bad tolerance: message, Exit{2}.
MethodRun run_choice(const PreparedClip& prepared, const KeyChoice& choice);


}  // namespace keyscope::cli
