#include "run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "errors.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/beyond.hpp"
#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/reconstruct.hpp"

namespace keyscope::analysis {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

base::WorkerPool* workers_for(const LoadedClip& clip, const RunOptions& options) {
  return options.use_clip_workers ? clip.workers.get() : nullptr;
}

// Between two stages of a run: stops a cancelled one, reports how far it got (a rough share of
// the run's time on a long clip: the key selection about half, the follow-up the rest).
void checkpoint(const RunOptions& options, double done) {
  if (options.cancelled != nullptr && options.cancelled->load(std::memory_order_relaxed)) throw RunCancelled();
  if (options.progress != nullptr) options.progress->store(done, std::memory_order_relaxed);
}

extract::Settings validated_settings(const LoadedClip& clip, const Request& request) {
  extract::Settings settings = settings_for(clip, request);
  const std::vector<std::string> problems = settings.validate();
  if (!problems.empty()) throw InputError("invalid settings: " + problems.front());
  return settings;
}

// Eq. 1's features for these settings: the previous run's when they describe the same clip
// reading (only the weights moved), else computed afresh.
std::shared_ptr<const extract::FrameFeatures> features_for(const LoadedClip& clip, const extract::Settings& settings,
                                                           const Run* previous) {
  const int skip = std::min(settings.skip_leading_frames, std::max(0, clip.frame_count() - 1));
  // FrameFeatures::describes does not see the bridged glitches: the same clip bridges the same
  // ones or none, so the count tells them apart.
  if (previous != nullptr && previous->features &&
      previous->settings.bridged_glitches.size() == settings.bridged_glitches.size() &&
      previous->features->describes(clip.motion, settings.angle_difference, skip, settings.distance))
    return previous->features;
  return extract::isodata_features(clip.motion, settings);
}

// The segments of `keys` (segment i: keys i and i + 1) whose two keys were neighbours among
// `old_keys` too: a reconstructed frame depends on its two keys alone, so theirs stay.
std::vector<int> segments_kept(const base::KeySet& keys, const base::KeySet& old_keys) {
  std::vector<int> out;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    const auto it = std::lower_bound(old_keys.begin(), old_keys.end(), keys[i]);
    const bool stays = it != old_keys.end() && *it == keys[i] && it + 1 != old_keys.end() && *(it + 1) == keys[i + 1];
    if (stays) out.push_back(static_cast<int>(i));
  }
  return out;
}

// With a previous run of the same clip and reconstruction that kept its reconstruction: per
// frame, whether it lies inside a segment kept from it (then its reconstruction and its Eq. 7
// term are the previous run's). Nothing otherwise: the follow-up is computed in full.
std::optional<std::vector<char>> frames_kept(const LoadedClip& clip, const Run& run, const Run* previous) {
  const int frames = clip.frame_count();
  if (previous == nullptr || previous->interpolation != run.interpolation ||
      previous->reconstruction.rows() != frames || previous->reconstruction.cols() != clip.positions.cols() ||
      previous->eq7.per_frame.size() != static_cast<std::size_t>(frames) ||
      previous->eq7.columns != clip.motion.rotation_columns())
    return std::nullopt;
  extract::check_key_set(run.keys, frames);
  std::vector<char> kept(static_cast<std::size_t>(frames), 0);
  for (const int i : segments_kept(run.keys, previous->keys))
    std::fill(kept.begin() + run.keys[i] + 1, kept.begin() + run.keys[i + 1], 1);
  return kept;
}

// extract::reconstruct's rows at every frame `kept` does not flag: the rows before the first key
// and from the last on (that key's values), the key rows, and the segments not kept.
void rebuilt_around_kept(const LoadedClip& clip, const base::KeySet& keys, const std::vector<char>& kept,
                         extract::Interpolation interpolation, base::ChannelMatrix& rebuilt, base::WorkerPool* workers) {
  const base::ChannelMatrix& original = clip.motion.channels;
  const int frames = clip.frame_count();
  for (int f = 0; f < keys.front(); ++f) rebuilt.row(f) = original.row(keys.front());
  for (int f = keys.back(); f < frames; ++f) rebuilt.row(f) = original.row(keys.back());
  for (const int key : keys) rebuilt.row(key) = original.row(key);
  std::vector<int> todo;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i + 1] - keys[i] > 1 && !kept[static_cast<std::size_t>(keys[i] + 1)]) todo.push_back(static_cast<int>(i));
  extract::reconstruct_segments(clip.motion, keys, interpolation, todo, rebuilt, workers);
}

// The optimum under cubic reconstruction weighs each joint by the extent of what it moves, so
// that its cost tracks the world position error (extract::subtree_weights).
extract::CubicWeights cubic_weights(const LoadedClip& clip) {
  return extract::subtree_weights(clip.motion, clip.positions, clip.point_parents, clip.point_joint);
}

std::string known_methods() {
  std::string known;
  for (const extract::KeyMethod& m : extract::key_methods()) known += (known.empty() ? "" : ", ") + std::string(m.name);
  return known;
}

// The request's pins, sorted and unique; InputError for a frame outside the clip.
base::KeySet checked_pins(const LoadedClip& clip, const Request& request) {
  const base::KeySet pins = extract::with_pins({}, request.pinned);
  const int frames = clip.frame_count();
  for (const int pin : pins)
    if (pin < 0 || pin >= frames)
      throw InputError(clip.path + ": --pin " + std::to_string(pin) + ": the clip has frames 0 to " +
                       std::to_string(frames - 1));
  return pins;
}

}  // namespace

Run run(const LoadedClip& clip, const Request& request, const Run* previous, const RunOptions& options) {
  const extract::Settings settings = validated_settings(clip, request);
  const base::KeySet pins = checked_pins(clip, request);
  if (request.max_error) {
    const auto start = Clock::now();
    base::KeySet keys = budget_keys(clip, request, *request.max_error);
    checkpoint(options, 0.5);
    Run measured = measure(clip, request, "budget", std::move(keys), ms_since(start), previous, options);
    measured.pinned = pins;
    return measured;
  }
  const extract::KeyMethod* method = extract::find_key_method(request.method);
  if (method == nullptr) throw InputError("unknown method \"" + request.method + "\" (known: " + known_methods() + ")");
  base::WorkerPool* workers = workers_for(clip, options);
  std::optional<extract::ExtractionResult> isodata;
  std::shared_ptr<const extract::FrameFeatures> features;
  base::KeySet keys;
  int asked = 0;
  auto start = Clock::now();
  try {
    if (request.method == "isodata") {
      features = features_for(clip, settings, previous);
      checkpoint(options, 0.2);
      isodata = extract::extract_isodata(clip.motion, settings, features, workers);
      keys = pins.empty() ? isodata->keys : extract::with_pins(isodata->keys, pins);
    } else {
      // A fixed-count method without a count takes the count ISODATA finds with these settings.
      int count = request.keys;
      if (count <= 0 && method->honours_key_count) {
        features = features_for(clip, settings, previous);
        checkpoint(options, 0.1);
        count = static_cast<int>(extract::extract_isodata(clip.motion, settings, features, workers).keys.size());
      }
      start = Clock::now();  // the method alone
      if (request.method == "optimal" && request.interpolation == extract::Interpolation::Cubic)
        keys = extract::optimal_cubic_keys(clip.motion, settings, count, cubic_weights(clip), pins, workers);
      else if (request.method == "optimal")  // the registry's entry, with the run's threads
        keys = extract::optimal_method(clip.motion, settings, count, pins, workers);
      else
        keys = pins.empty() ? extract::select_keys(request.method, clip.motion, settings, count)
                            : extract::select_keys(request.method, clip.motion, settings, count, pins);
      asked = extract::default_key_count(clip.motion, settings, count);
    }
  } catch (const std::invalid_argument& error) {
    throw InputError(clip.path + ": " + error.what());
  }
  checkpoint(options, 0.5);
  Run measured = measure(clip, request, request.method, std::move(keys), ms_since(start), previous, options);
  measured.isodata = std::move(isodata);
  measured.features = std::move(features);
  measured.pinned = pins;
  if (!pins.empty()) measured.key_count_asked = asked;
  return measured;
}

Run measure(const LoadedClip& clip, const Request& request, std::string method, base::KeySet keys, double time_ms,
            const Run* previous, const RunOptions& options) {
  Run run;
  run.method = std::move(method);
  run.keys = std::move(keys);
  run.time_ms = time_ms;
  run.settings = settings_for(clip, request);
  run.interpolation = request.interpolation;
  if (clip.frame_count() == 0) return run;
  const auto start = Clock::now();
  base::WorkerPool* workers = workers_for(clip, options);
  base::ChannelMatrix rebuilt;
  if (const std::optional<std::vector<char>> kept = frames_kept(clip, run, previous)) {
    // A weight change: the segments whose keys stay keep their reconstruction and their terms
    // of Eq. 7; only the others are rebuilt (the rows of the kept ones are never read: their
    // positions are the previous run's too, reconstruction_positions).
    rebuilt.resize(clip.motion.channels.rows(), clip.motion.channels.cols());
    rebuilt_around_kept(clip, run.keys, *kept, run.interpolation, rebuilt, workers);
    checkpoint(options, 0.6);
    run.eq7 = extract::rotation_channel_error(clip.motion, rebuilt, previous->eq7, *kept, workers);
  } else {
    rebuilt = extract::reconstruct(clip.motion, run.keys, run.interpolation, workers);
    checkpoint(options, 0.6);
    run.eq7 = extract::rotation_channel_error(clip.motion, rebuilt, workers);
  }
  checkpoint(options, 0.65);
  motion::PositionMatrix positions =
      reconstruction_positions(clip, run.keys, rebuilt, run.interpolation, previous, workers);
  checkpoint(options, 0.85);
  run.position = extract::position_error(clip.positions, positions, clip.units_to_cm, workers);
  if (options.keep_reconstruction) run.reconstruction = std::move(positions);
  run.follow_up_ms = ms_since(start);
  return run;
}

motion::PositionMatrix reconstruction_positions(const LoadedClip& clip, const base::KeySet& keys,
                                                const base::ChannelMatrix& rebuilt,
                                                extract::Interpolation interpolation, const Run* previous,
                                                base::WorkerPool* workers) {
  const int frames = static_cast<int>(rebuilt.rows());
  const motion::PositionMatrix& original = clip.positions;
  motion::PositionMatrix out(frames, original.cols());
  // A reconstructed frame depends only on the two keys around it (linear and slerp alike), and
  // at a key it is the clip's own frame: key rows are copied, and so is every segment whose two
  // keys were neighbours in the previous run too.
  std::vector<char> known(static_cast<std::size_t>(frames), 0);
  for (const int key : keys) {
    out.row(key) = original.row(key);
    known[static_cast<std::size_t>(key)] = 1;
  }
  const bool reuse = previous != nullptr && previous->interpolation == interpolation &&
                     previous->reconstruction.rows() == frames && previous->reconstruction.cols() == out.cols();
  if (reuse) {
    const base::KeySet& old_keys = previous->keys;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      const auto it = std::lower_bound(old_keys.begin(), old_keys.end(), keys[i]);
      if (it == old_keys.end() || *it != keys[i] || it + 1 == old_keys.end() || *(it + 1) != keys[i + 1]) continue;
      for (int f = keys[i] + 1; f < keys[i + 1]; ++f) {
        out.row(f) = previous->reconstruction.row(f);
        known[static_cast<std::size_t>(f)] = 1;
      }
    }
  }
  if (interpolation == extract::Interpolation::Linear && !keys.empty()) {
    // Before the first key and after the last the reconstruction is that key's frame.
    for (int f = 0; f < keys.front(); ++f) out.row(f) = original.row(keys.front());
    for (int f = keys.back() + 1; f < frames; ++f) out.row(f) = original.row(keys.back());
    std::vector<int> segments;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
      if (keys[i + 1] - keys[i] > 1 && !known[static_cast<std::size_t>(keys[i] + 1)])
        segments.push_back(static_cast<int>(i));
    motion::linear_reconstruction_positions(clip.skeleton, clip.motion.channels, keys, segments, out, workers);
    return out;
  }
  std::vector<int> todo;
  for (int f = 0; f < frames; ++f)
    if (!known[static_cast<std::size_t>(f)]) todo.push_back(f);
  if (!todo.empty()) motion::world_positions_of_frames(clip.skeleton, rebuilt, todo, out, workers);
  return out;
}

namespace {

// Per frame, the largest error of the clip's own reconstruction from `keys`, in the tolerance's
// unit (cm or degrees).
std::vector<double> frame_errors(const LoadedClip& clip, const Request& request, const base::KeySet& keys,
                                 const Tolerance& tolerance) {
  const base::ChannelMatrix reconstruction = extract::reconstruct(clip.motion, keys, request.interpolation);
  const int n = clip.frame_count();
  std::vector<double> worst(static_cast<std::size_t>(n), 0.0);
  if (tolerance.kind == Tolerance::Kind::Position) {
    const extract::PositionError error =
        extract::position_error(clip.positions, positions_of(clip, reconstruction), clip.units_to_cm);
    for (int t = 0; t < n; ++t) worst[t] = error.per_frame_max[t] * clip.units_to_cm;
  } else {
    for (const int column : clip.motion.rotation_columns())
      for (int t = 0; t < n; ++t)
        worst[t] = std::max(worst[t], std::abs(clip.motion.channels(t, column) - reconstruction(t, column)));
  }
  return worst;
}

}  // namespace

base::KeySet budget_keys(const LoadedClip& clip, const Request& request, const Tolerance& tolerance) {
  const base::MotionData& motion = clip.motion;
  const int n = motion.frame_count();
  if (n <= 2) {
    base::KeySet all;
    for (int t = 0; t < n; ++t) all.push_back(t);
    return all;
  }
  base::KeySet keys;
  if (request.interpolation == extract::Interpolation::Cubic) {
    // The fitted Hermite of the world positions (or of the rotation channels), as exact as the
    // chord's budget for that measure; the repair below then holds the clip's own cubic
    // reconstruction to the tolerance.
    if (tolerance.kind == Tolerance::Kind::Position) {
      const extract::CubicCost bounds(clip.positions);
      keys = extract::budget_keys(extract::cubic_point_max_error(clip.positions), bounds,
                                  tolerance.value / clip.units_to_cm, request.pinned);
    } else {
      base::ChannelMatrix rotations(n, static_cast<Eigen::Index>(motion.rotation_columns().size()));
      const std::vector<int> columns = motion.rotation_columns();
      for (std::size_t c = 0; c < columns.size(); ++c)
        rotations.col(static_cast<Eigen::Index>(c)) = motion.channels.col(columns[c]);
      const extract::CubicCost channels(rotations);
      keys = extract::budget_keys(extract::cubic_channel_max_error(channels), channels, tolerance.value,
                                  request.pinned);
    }
  } else if (tolerance.kind == Tolerance::Kind::Position) {
    // In the clip's units: the chord between the keys' world positions.
    const double limit = tolerance.value / clip.units_to_cm;
    const extract::ChordCost bounds(clip.positions);
    keys = extract::budget_keys(extract::point_max_error(clip.positions), bounds, limit, request.pinned);
  } else {
    const extract::ChordCost channels(motion.channels, motion.rotation_columns());
    keys = extract::budget_keys(extract::channel_max_error(channels), channels, tolerance.value, request.pinned);
  }
  // The chord of world positions is not the clip's reconstruction (forward kinematics of
  // interpolated angles bends between keys; slerp differs from linear angles): repair where that
  // reconstruction still breaks the tolerance, at the worst frame of each bad segment.
  for (int round = 0; round < n; ++round) {
    const std::vector<double> worst = frame_errors(clip, request, keys, tolerance);
    base::KeySet added;
    for (std::size_t k = 1; k < keys.size(); ++k) {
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

}  // namespace keyscope::analysis
