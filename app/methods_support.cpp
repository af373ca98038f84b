#include "methods_support.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"

namespace keyscope::cli {

void add_key_choice_options(CLI::App& command, KeyChoice& choice) {
  std::vector<std::string> names;
  for (const extract::KeyMethod& method : extract::key_methods()) names.emplace_back(method.name);
  command.add_option("--method", choice.method, "key-frame method (the registry's names)")
      ->check(CLI::IsMember(names))
      ->default_str("isodata");
  command.add_option("--keys", choice.keys, "key count for the fixed-count methods (default: the count ISODATA finds)")
      ->check(CLI::PositiveNumber);
  command.add_option("--max-error", choice.max_error,
                     "error budget instead of a count: the fewest keys whose largest joint position "
                     "error (1cm, 10mm, 0.02m) or largest rotation channel error (2deg) is within it")
      ->check([](const std::string& text) {
        Tolerance t;
        return parse_tolerance(text, t) ? std::string() : "expected a positive number and cm, mm, m or deg";
      });
}

bool parse_tolerance(std::string_view text, Tolerance& out) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || !std::isfinite(value) || value <= 0.0) return false;
  const std::string_view unit(end, static_cast<size_t>(text.data() + text.size() - end));
  out.text = std::string(text);
  if (unit == "cm") {
    out = {Tolerance::Kind::Position, value, out.text};
  } else if (unit == "mm") {
    out = {Tolerance::Kind::Position, value / 10.0, out.text};
  } else if (unit == "m") {
    out = {Tolerance::Kind::Position, value * 100.0, out.text};
  } else if (unit == "deg") {
    out = {Tolerance::Kind::Channel, value, out.text};
  } else {
    return false;
  }
  return true;
}

namespace {

// Per frame, the largest error of the clip's own reconstruction from `keys`, in the
// tolerance's unit (cm or degrees).
std::vector<double> frame_errors(const PreparedClip& prepared, const base::KeySet& keys,
                                 const Tolerance& tolerance) {
  const base::ChannelMatrix reconstruction =
      extract::reconstruct(prepared.motion, keys, prepared.interpolation);
  const int n = prepared.motion.frame_count();
  std::vector<double> worst(static_cast<size_t>(n), 0.0);
  if (tolerance.kind == Tolerance::Kind::Position) {
    const extract::PositionError error = extract::position_error(
        prepared.positions, positions_for(*prepared.clip, reconstruction), prepared.units_to_cm);
    for (int t = 0; t < n; ++t) worst[t] = error.per_frame_max[t] * prepared.units_to_cm;
  } else {
    for (int column : prepared.motion.rotation_columns())
      for (int t = 0; t < n; ++t)
        worst[t] = std::max(worst[t], std::abs(prepared.motion.channels(t, column) - reconstruction(t, column)));
  }
  return worst;
}

}  // namespace

base::KeySet budget_keys_for(const PreparedClip& prepared, const Tolerance& tolerance) {
  const base::MotionData& motion = prepared.motion;
  const int n = motion.frame_count();
  if (n <= 2) {
    base::KeySet all;
    for (int t = 0; t < n; ++t) all.push_back(t);
    return all;
  }
  base::KeySet keys;
  if (tolerance.kind == Tolerance::Kind::Position) {
    // In the clip's units: the chord between the keys' world positions.
    const double limit = tolerance.value / prepared.units_to_cm;
    const extract::ChordCost bounds(prepared.positions);
    keys = extract::budget_keys(extract::point_max_error(prepared.positions), bounds, limit);
  } else {
    const extract::ChordCost channels(motion.channels, motion.rotation_columns());
    keys = extract::budget_keys(extract::channel_max_error(channels), channels, tolerance.value);
  }
  // The chord of world positions is not the clip's reconstruction (forward kinematics of
  // interpolated angles bends between keys; slerp differs from linear angles): repair where
  // that reconstruction still breaks the tolerance, at the worst frame of each bad segment.
  for (int round = 0; round < n; ++round) {
    const std::vector<double> worst = frame_errors(prepared, keys, tolerance);
    base::KeySet added;
    for (size_t k = 1; k < keys.size(); ++k) {
      int bad = -1;
      for (int t = keys[k - 1] + 1; t < keys[k]; ++t)
        if (worst[t] > tolerance.value && (bad < 0 || worst[t] > worst[bad])) bad = t;
      if (bad >= 0) added.push_back(bad);
    }
    if (added.empty()) break;
    keys.insert(keys.end(), added.begin(), added.end());
    std::sort(keys.begin(), keys.end());
  }
  return keys;
}

MethodRun run_choice(const PreparedClip& prepared, const KeyChoice& choice) {
  if (choice.max_error.empty()) {
    int count = choice.keys;
    const extract::KeyMethod* method = extract::find_key_method(choice.method);
    if (count <= 0 && method != nullptr && method->honours_key_count && choice.method != "isodata")
      count = static_cast<int>(run_method(prepared, "isodata", 0).keys.size());
    return run_method(prepared, choice.method, count);
  }
  Tolerance tolerance;
  if (!parse_tolerance(choice.max_error, tolerance)) {
    std::cerr << "error: --max-error " << choice.max_error << ": expected a positive number and cm, mm, m or deg\n";
    throw Exit{2};
  }
  const auto start = std::chrono::steady_clock::now();
  base::KeySet keys = budget_keys_for(prepared, tolerance);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return measure_keys(prepared, "budget", std::move(keys), ms);
}

}  // namespace keyscope::cli
