#include "library_bridge.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "extract_support.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"
#include "methods_support.hpp"
#include "scene.hpp"

namespace keyscope::viewer {

namespace {

// What the bridge keeps of a clip (ViewerClip::library_clip): the whole clip as the reader gave
// it and the commands' PreparedClip of it, so that the export, the error budget and the
// comparison run the very code of `keyscope extract`, `batch --max-error` and `compare`. The
// settings and interpolation in `prepared` are set from the request before each use (the viewer
// runs these on its UI thread only).
struct BridgeClip {
  motion::Clip clip;
  cli::PreparedClip prepared;
  // `--tpose auto`'s answer for this clip, found once at load: the test reads every rotation
  // channel of every frame (6 ms on 01_03, as long as ISODATA itself), too slow to repeat at each
  // weight change.
  int leading_tpose_frames = 0;
  // Eq. 1's weight-independent features of this clip (extract::isodata_features), kept from one
  // weight change to the next; computed again when the angle-difference setting (Euler reading)
  // or the reading of Eq. 1 (`--distance`) changes.
  std::shared_ptr<const extract::FrameFeatures> features;
  // Threads for the weight change the user waits for (every core; the GL threads idle then):
  // ISODATA's per-cluster pieces, the same keys as on one thread (base/parallel.hpp).
  std::shared_ptr<base::WorkerPool> workers =
      std::make_shared<base::WorkerPool>(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
};

// The clip at `path` read as the motion options say, with the caches the viewer keeps of it.
LoadResult load_clip_file_as(const std::string& path, const cli::MotionOptions& options) {
  motion::BvhReadResult read = motion::read_bvh_file(path);
  if (!read.ok()) {
    return {nullptr, read.error ? read.error->to_string() : path + ": could not be read"};
  }
  try {
    cli::apply_motion_options(*read.clip, options);
  } catch (const std::invalid_argument& error) {
    return {nullptr, path + ": " + error.what()};
  }
  auto clip = std::make_shared<ViewerClip>();
  clip->path = path;
  clip->name = std::filesystem::path(path).filename().string();
  for (const auto& warning : read.warnings) clip->warnings.push_back(warning.to_string());

  auto bridge = std::make_shared<BridgeClip>();
  bridge->clip = *read.clip;
  // The skeleton alone (no frames), kept for the FK of reconstructions.
  auto skeleton = std::make_shared<motion::Clip>(std::move(*read.clip));
  clip->motion = motion::to_motion_data(*skeleton);
  clip->positions = motion::world_positions_all_frames(*skeleton);
  const motion::UnitsGuess units = motion::guess_units(*skeleton);
  clip->units_to_cm = 100.0 * motion::meters_per_unit(units.unit);
  bridge->prepared.clip = &bridge->clip;
  bridge->prepared.motion = clip->motion;
  bridge->prepared.positions = clip->positions;
  bridge->prepared.units_to_cm = clip->units_to_cm;
  bridge->prepared.unit_name = std::string(motion::unit_name(units.unit));
  bridge->leading_tpose_frames = extract::leading_tpose_frames(clip->motion);
  clip->glitches = extract::find_glitches(clip->motion);
  clip->library_clip = bridge;
  measure_clip_bounds(*clip, clip->bounds_min, clip->bounds_max);
  clip->bounds_known = true;
  int joint_index = 0;
  for (const auto& joint : skeleton->joints) {
    clip->point_names.push_back(joint.name.empty() ? "End Site" : joint.name);
    clip->point_parents.push_back(joint.parent);
    clip->point_joint.push_back(joint.is_end_site ? -1 : joint_index++);
  }
  skeleton->values.clear();
  skeleton->values.shrink_to_fit();
  skeleton->frame_count = 0;
  clip->forward_kinematics = [skeleton](const base::ChannelMatrix& channels) {
    motion::Clip frames = *skeleton;
    frames.frame_count = static_cast<int>(channels.rows());
    frames.values.assign(channels.data(), channels.data() + channels.size());
    // The user waits for this in the frame of a weight change: every core takes a share.
    return motion::world_positions_all_frames(frames, static_cast<int>(std::thread::hardware_concurrency()));
  };
  return {std::move(clip), ""};
}

}  // namespace

LoadResult load_clip_file(const std::string& path) { return load_clip_file_as(path, cli::MotionOptions{}); }

ClipLoader clip_file_loader(const cli::MotionOptions& options) {
  return [options](const std::string& path) { return load_clip_file_as(path, options); };
}

bool is_finger_or_thumb(const std::string& joint_name) {
  std::string lower(joint_name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* part : {"finger", "thumb", "index", "middle", "ring", "pinky", "little"})
    if (lower.find(part) != std::string::npos) return true;
  return false;
}

namespace {

// The UI's sliders run 0..1 with the heaviest joint at 1; the library normalises to sum 1.
std::vector<double> scaled_to_max_one(std::vector<double> weights) {
  const double top = weights.empty() ? 0.0 : *std::max_element(weights.begin(), weights.end());
  if (top > 0.0)
    for (double& w : weights) w /= top;
  return weights;
}

std::vector<double> preset_weights(const ViewerClip& clip, WeightPreset preset) {
  switch (preset) {
    case WeightPreset::Equal:
      return scaled_to_max_one(extract::equal_weights(clip.motion));
    case WeightPreset::NoFingersAndThumbs: {
      std::vector<double> weights = extract::hierarchy_weights(clip.motion);
      for (std::size_t j = 0; j < weights.size(); ++j)
        if (is_finger_or_thumb(clip.motion.joints[j].name)) weights[j] = 0.0;
      return scaled_to_max_one(std::move(weights));
    }
    case WeightPreset::Hierarchy:
    case WeightPreset::Custom:
      break;
  }
  return scaled_to_max_one(extract::hierarchy_weights(clip.motion));
}

extract::Settings settings_for(const ViewerClip& clip, const ExtractionRequest& request) {
  extract::Settings settings;
  // A preset is asked of the library by name (the keys of `keyscope extract --weights
  // hierarchy|equal`, bit for bit); anything else by the sliders' values.
  if (request.weight_preset == WeightPreset::Hierarchy) {
    settings.weights = extract::WeightScheme::Hierarchy;
  } else if (request.weight_preset == WeightPreset::Equal) {
    settings.weights = extract::WeightScheme::Equal;
  } else {
    settings.weights = extract::WeightScheme::Custom;
    settings.unnamed_weight = 0.0;
    for (std::size_t j = 0; j < clip.motion.joints.size() && j < request.joint_weights.size(); ++j)
      settings.custom_weights.emplace_back(clip.motion.joints[j].name, request.joint_weights[j]);
  }
  settings.angle_difference =
      request.wrap_angles ? extract::AngleDifference::Wrapped : extract::AngleDifference::Raw;
  settings.distance =
      request.distance == DistanceReading::Rotation ? extract::FrameMetric::Rotation : extract::FrameMetric::Euler;
  settings.cluster_space =
      request.pose_space_clusters ? extract::ClusterSpace::Pose : extract::ClusterSpace::Runs;
  // As `keyscope extract --tpose auto` (its default): the CMU conversion's T-pose frame stays a
  // key but is left out of the clustering, or its step to frame 1 alone decides Eq. 2's threshold.
  const auto* bridge = static_cast<const BridgeClip*>(clip.library_clip.get());
  settings.skip_leading_frames =
      bridge != nullptr ? bridge->leading_tpose_frames : extract::leading_tpose_frames(clip.motion);
  // As `--glitches auto`: marker glitches are bridged, so they do not decide Eq. 2.
  settings.bridged_glitches = clip.glitches;
  return settings;
}

// FK of the reconstruction, computed only where it can differ from what is known already. A
// reconstructed frame depends only on the two keys around it (linear and slerp alike), and at a
// key it equals the original. So: key frames copy the clip's own positions, frames inside a
// segment whose two keys were neighbours in the previous key set too (same interpolation) copy
// the previous reconstruction, and only the rest go through forward kinematics. A weight change
// that moves a few keys re-runs FK on a few segments, not on the whole clip.
PositionMatrix reconstruction_positions(const ViewerClip& clip, const base::ChannelMatrix& rebuilt,
                                        const base::KeySet& keys, Interpolation interpolation,
                                        const ExtractionView* previous) {
  const int frames = static_cast<int>(rebuilt.rows());
  PositionMatrix out(frames, clip.positions.cols());
  std::vector<char> known(static_cast<std::size_t>(frames), 0);
  for (int key : keys) {
    out.row(key) = clip.positions.row(key);
    known[key] = 1;
  }
  const bool reuse = previous != nullptr && previous->interpolation == interpolation &&
                     previous->reconstruction.rows() == frames &&
                     previous->reconstruction.cols() == out.cols();
  if (reuse) {
    const base::KeySet& old_keys = previous->keys;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      const auto it = std::lower_bound(old_keys.begin(), old_keys.end(), keys[i]);
      if (it == old_keys.end() || *it != keys[i] || it + 1 == old_keys.end() || *(it + 1) != keys[i + 1]) continue;
      for (int f = keys[i] + 1; f < keys[i + 1]; ++f) {
        out.row(f) = previous->reconstruction.row(f);
        known[f] = 1;
      }
    }
  }
  const auto* bridge = static_cast<const BridgeClip*>(clip.library_clip.get());
  if (bridge != nullptr && interpolation == Interpolation::Linear && !keys.empty()) {
    // Linear: before the first key and after the last the reconstruction is that key's row (the
    // clip's positions there); inside the segments still unknown, the positions of `keyscope
    // extract` (cli::reconstruction_positions), segment by segment.
    for (int f = 0; f < keys.front(); ++f) out.row(f) = clip.positions.row(keys.front());
    for (int f = keys.back() + 1; f < frames; ++f) out.row(f) = clip.positions.row(keys.back());
    std::vector<int> segments;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
      if (keys[i + 1] - keys[i] > 1 && !known[static_cast<std::size_t>(keys[i] + 1)])
        segments.push_back(static_cast<int>(i));
    motion::linear_reconstruction_positions(bridge->clip, clip.motion.channels, keys, segments, out,
                                            bridge->workers.get());
    return out;
  }
  std::vector<int> todo;
  for (int f = 0; f < frames; ++f)
    if (!known[f]) todo.push_back(f);
  if (todo.empty()) return out;
  if (bridge != nullptr) {
    // Straight into the rows of `out` (no copies of the channels or the positions), the frames
    // shared among the bridge's threads: the numbers of clip.forward_kinematics.
    motion::world_positions_of_frames(bridge->clip, rebuilt, todo, out, bridge->workers.get());
    return out;
  }
  base::ChannelMatrix subset(static_cast<Eigen::Index>(todo.size()), rebuilt.cols());
  for (std::size_t i = 0; i < todo.size(); ++i) subset.row(static_cast<Eigen::Index>(i)) = rebuilt.row(todo[i]);
  const PositionMatrix computed = clip.forward_kinematics(subset);
  for (std::size_t i = 0; i < todo.size(); ++i) out.row(todo[i]) = computed.row(static_cast<Eigen::Index>(i));
  return out;
}

// The bridge's threads for this clip (null for test doubles: the calling thread alone).
base::WorkerPool* workers_of(const ViewerClip& clip) {
  const auto* bridge = static_cast<const BridgeClip*>(clip.library_clip.get());
  return bridge != nullptr ? bridge->workers.get() : nullptr;
}

extract::Interpolation library_interpolation(Interpolation interpolation) {
  return interpolation == Interpolation::Slerp ? extract::Interpolation::Slerp : extract::Interpolation::Linear;
}

// The bridge's PreparedClip of a clip, set to the request's settings (null for clips the bridge
// did not load).
cli::PreparedClip* prepared_for(const ViewerClip& clip, const ExtractionRequest& request) {
  auto* bridge = static_cast<BridgeClip*>(clip.library_clip.get());
  if (bridge == nullptr) return nullptr;
  bridge->prepared.settings = settings_for(clip, request);
  bridge->prepared.interpolation = library_interpolation(request.interpolation);
  return &bridge->prepared;
}

// ISODATA on this clip, on the features the bridge keeps for it (test doubles: none kept).
extract::ExtractionResult isodata_of(const ViewerClip& clip, const extract::Settings& settings) {
  auto* bridge = static_cast<BridgeClip*>(clip.library_clip.get());
  if (bridge == nullptr) return extract::extract_isodata(clip.motion, settings);
  if (!bridge->features ||
      !bridge->features->describes(clip.motion, settings.angle_difference, settings.skip_leading_frames,
                                   settings.distance))
    bridge->features = extract::isodata_features(clip.motion, settings);
  return extract::extract_isodata(clip.motion, settings, bridge->features, bridge->workers.get());
}

ExtractionView run_extraction(const ViewerClip& clip, const ExtractionRequest& request,
                              const ExtractionView* previous) {
  ExtractionView view;
  view.method = request.method;
  auto record = std::make_shared<cli::MethodRun>();
  try {
    const extract::Settings settings = settings_for(clip, request);
    auto start = std::chrono::steady_clock::now();
    if (request.max_error > 0.0) {
      // The error budget, as `keyscope batch/reduce --max-error` chooses it.
      cli::PreparedClip* prepared = prepared_for(clip, request);
      if (prepared == nullptr) throw std::invalid_argument("the error budget needs a clip read by the library");
      cli::Tolerance tolerance;
      tolerance.kind = request.max_error_degrees ? cli::Tolerance::Kind::Channel : cli::Tolerance::Kind::Position;
      tolerance.value = request.max_error;
      view.method = "budget";
      view.keys = cli::budget_keys_for(*prepared, tolerance);
    } else if (request.method == "isodata") {
      record->isodata = isodata_of(clip, settings);
      const extract::ExtractionResult& result = *record->isodata;
      view.keys = result.keys;
      view.cluster_of_frame = result.cluster;
      for (const auto& c : result.clusters)
        view.clusters.push_back({c.first_frame, c.last_frame, c.size, c.key_frame, c.dispersion});
      view.dispersion_curve = result.threshold.curve;
      // curve[T - 1] holds T's value: the panel indexes the curve, so it gets T - 1.
      view.threshold_T = result.threshold.T;
      view.threshold_D_T = result.threshold.D_T;
    } else {
      // The fixed-count methods take the asked count, or the count ISODATA finds (issue 3).
      int count = request.keys;
      if (count <= 0) count = static_cast<int>(isodata_of(clip, settings).keys.size());
      start = std::chrono::steady_clock::now();  // the method alone
      view.keys = extract::select_keys(request.method, clip.motion, settings, count);
    }
    view.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    const auto follow_up_start = std::chrono::steady_clock::now();
    const auto interpolation = library_interpolation(request.interpolation);
    const base::ChannelMatrix rebuilt = extract::reconstruct(clip.motion, view.keys, interpolation, workers_of(clip));
    record->eq7 = extract::rotation_channel_error(clip.motion, rebuilt, workers_of(clip));
    view.eq7 = record->eq7.eq7;
    view.interpolation = request.interpolation;
    if (clip.forward_kinematics) {
      view.reconstruction = reconstruction_positions(clip, rebuilt, view.keys, request.interpolation, previous);
      record->position =
          extract::position_error(clip.positions, view.reconstruction, clip.units_to_cm, workers_of(clip));
      const extract::PositionError& error = record->position;
      view.position_mean_cm = error.mean_cm();
      view.position_max_cm = error.max_cm();
      view.frame_error_cm = error.per_frame_mean;
      for (double& e : view.frame_error_cm) e *= clip.units_to_cm;
    }
    view.follow_up_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                  follow_up_start).count();
    record->method = view.method;
    record->keys = view.keys;
    record->time_ms = view.time_ms;
    view.library_run = std::move(record);
  } catch (const cli::Exit&) {
    view = ExtractionView{};
    view.method = request.method;
    view.error = "the method refused this clip";
  } catch (const std::exception& e) {
    view = ExtractionView{};
    view.method = request.method;
    view.error = e.what();
  }
  return view;
}

std::string export_json(const ViewerClip& clip, const ExtractionRequest& request, const ExtractionView& view) {
  const auto* run = static_cast<const cli::MethodRun*>(view.library_run.get());
  cli::PreparedClip* prepared = prepared_for(clip, request);
  if (run == nullptr || prepared == nullptr) return {};
  return cli::json_text(cli::run_json(*prepared, *run));
}

// Every registry method at one count, measured as `keyscope extract` measures (run_method), and
// each one's total squared error over the optimum's.
std::vector<MethodComparison> compare_methods(const ViewerClip& clip, const ExtractionRequest& request, int key_count) {
  std::vector<MethodComparison> rows;
  cli::PreparedClip* prepared = prepared_for(clip, request);
  if (prepared == nullptr) return rows;
  double optimal = 0.0;
  for (const extract::KeyMethod& method : extract::key_methods()) {
    MethodComparison row;
    row.method = std::string(method.name);
    try {
      const cli::MethodRun run = cli::run_method(*prepared, row.method, key_count);
      row.keys = static_cast<int>(run.keys.size());
      row.eq7 = run.eq7.eq7;
      row.sum_squared = run.eq7.sum_squared;
      row.position_mean_cm = run.position.mean_cm();
      row.position_max_cm = run.position.max_cm();
      row.time_ms = run.time_ms;
      if (row.method == "optimal") optimal = row.sum_squared;
    } catch (const cli::Exit&) {
      row.error = "refused this clip";
    } catch (const std::exception& e) {
      row.error = e.what();
    }
    rows.push_back(std::move(row));
  }
  for (MethodComparison& row : rows)
    if (row.error.empty()) row.ratio_to_optimal = optimal > 0.0 ? row.sum_squared / optimal : (row.sum_squared == 0.0 ? 1.0 : 0.0);
  return rows;
}

}  // namespace

Extractor library_extractor() {
  Extractor extractor;
  // The library's registry, in its order ("isodata" first: the paper's method is the default).
  for (const extract::KeyMethod& method : extract::key_methods()) extractor.methods.emplace_back(method.name);
  extractor.run = run_extraction;
  extractor.preset_weights = preset_weights;
  extractor.compare = compare_methods;
  extractor.export_json = export_json;
  return extractor;
}

}  // namespace keyscope::viewer
