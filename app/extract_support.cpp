#include "extract_support.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <span>
#include <sstream>
#include <string_view>

#include "commands.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/tpose.hpp"
#include "keyscope/extract/words.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::cli {
namespace {

// A settings enum's words (the library's list, in its order) as CLI::IsMember takes them.
template <typename Enum>
std::vector<std::string> word_list() {
  const std::span<const std::string_view> words = extract::words<Enum>();
  return {words.begin(), words.end()};
}

std::string trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return std::string(text.substr(begin, end - begin + 1));
}

[[noreturn]] void bad_input(const std::string& message) {
  std::cerr << "error: " << message << '\n';
  throw Exit{2};
}

// A weights file: one "<joint name> <weight>" per line (the weight is the last word, so names
// may hold spaces), '#' starts a comment, blank lines are skipped. Joints it does not name keep
// weight 1; all weights are then normalised to sum 1.
std::vector<std::pair<std::string, double>> read_weights_file(const std::string& path,
                                                              const motion::Clip& clip) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad_input(path + ": cannot open the weights file (expected hierarchy, equal or a file)");
  std::vector<std::pair<std::string, double>> weights;
  std::map<std::string, int> seen;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    std::string text = trim(line.substr(0, line.find('#')));
    if (text.empty()) continue;
    const auto space = text.find_last_of(" \t");
    if (space == std::string::npos)
      bad_input(where + "expected '<joint name> <weight>', found \"" + text + "\"");
    const std::string name = trim(std::string_view(text).substr(0, space));
    const std::string value = text.substr(space + 1);
    double weight = 0.0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), weight);
    if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(weight) || weight < 0.0)
      bad_input(where + "expected a weight >= 0 after the joint name, found \"" + value + "\"");
    if (clip.find_joint(name) < 0)
      bad_input(where + "the clip " + clip.source_name + " has no joint named \"" + name + "\"");
    if (!seen.emplace(name, number).second)
      bad_input(where + "joint \"" + name + "\" already weighted on line " + std::to_string(seen[name]));
    weights.emplace_back(name, weight);
  }
  return weights;
}

// `word` as the enum it names. The flags' checks admit only the library's words, so a word that
// does not parse is a caller's bug.
template <typename Enum>
Enum parsed(const std::string& word) {
  Enum value{};
  if (!extract::parse(word, value)) bad_input("unknown word \"" + word + "\"");
  return value;
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

void add_extract_options(CLI::App& command, ExtractOptions& options) {
  command.add_option("--weights", options.weights,
                     "Eq. 1 joint weights: hierarchy (subtree size, parents weigh more), equal, or a "
                     "FILE of '<joint name> <weight>' lines (unnamed joints weigh 1)")
      ->default_str(options.weights);
  command.add_option("--interp", options.interp, "reconstruction: linear (the paper) or slerp (per-joint quaternions, linear root position)")
      ->check(CLI::IsMember(word_list<extract::Interpolation>()))->default_str(options.interp);
  command.add_option("--angles", options.angles, "Eq. 1 angle differences: wrapped to (-180,180] or raw")
      ->check(CLI::IsMember(word_list<extract::AngleDifference>()))->default_str(options.angles);
  command.add_option("--distance", options.distance,
                     "Eq. 1 per-joint term: euler (norm of the Euler-triple difference, as printed) or rotation "
                     "(angle of the joint's relative rotation, from quaternions: no gimbal-lock swings)")
      ->check(CLI::IsMember(word_list<extract::FrameMetric>()))->default_str(options.distance);
  command.add_option("--dispersion", options.dispersion,
                     "Eq. 2 class dispersion: within (sum of squared deviations, 2-means), variance, or printed (sqrt/size)")
      ->check(CLI::IsMember(word_list<extract::Dispersion>()))->default_str(options.dispersion);
  command.add_option("--initial", options.initial,
                     "step 3 initial classes: centre (distance to the class mean >= D_T) or adjacent (D_i >= D_T)")
      ->check(CLI::IsMember(word_list<extract::InitialClasses>()))->default_str(options.initial);
  command.add_option("--clusters", options.clusters, "ISODATA clusters: runs of consecutive frames or pose (nearest centre)")
      ->check(CLI::IsMember(word_list<extract::ClusterSpace>()))->default_str(options.clusters);
  command.add_option("--pose-window", options.pose_window,
                     "with --clusters pose: a frame may move only to a cluster with a member within this many "
                     "SECONDS of it (> 0; inf: any cluster, classic ISODATA, N x clusters distances)")
      ->type_name("SECONDS")->default_str(number_text(extract::Settings{}.pose_window_seconds));
  command.add_option("--rate-scaling", options.rate, "K and O_N at rates other than 120 Hz: per-second (same keys per second) or per-frame (N/25 as printed)")
      ->check(CLI::IsMember(word_list<extract::RateScaling>()))->default_str(options.rate);
  command.add_option("--thresholds", options.thresholds, "O_s and O_c: static (Eq. 4/5 once) or dynamic (re-derived after each split/merge)")
      ->check(CLI::IsMember(word_list<extract::ThresholdUpdate>()))->default_str(options.thresholds);
  command.add_option("--tpose", options.tpose, "frame 0 as the CMU T-pose: auto (detect), keep, or skip (it stays a key, out of the clustering)")
      ->check(CLI::IsMember(word_list<extract::LeadingTPose>()))->default_str(options.tpose);
  command.add_option("--glitches", options.glitches,
                     "marker glitches (a joint jumping away and back within 3 frames): auto (bridged: the "
                     "pipeline sees the straight line over them, so they do not decide Eq. 2) or keep")
      ->check(CLI::IsMember({"auto", "keep"}))
      ->default_str("auto");
  command.add_option("--max-merges", options.max_merges, "L, merges per iteration (0: half the count)")
      ->check(CLI::NonNegativeNumber)->default_str("0");
  command.add_option("--iterations", options.iterations, "I, iterations (0: Eq. 6, floor(N/2K))")
      ->check(CLI::NonNegativeNumber)->default_str("0");
  command.add_flag("--no-band", options.no_band, "do not bring the final cluster count into [K/2, 2K]");
}

PreparedClip prepare_clip(const motion::Clip& clip, const ExtractOptions& options) {
  PreparedClip prepared;
  prepared.clip = &clip;
  prepared.motion = motion::to_motion_data(clip);
  extract::Settings& s = prepared.settings;
  // "custom" is not a word of --weights: any word but a preset's names a weights file.
  if (!extract::parse(options.weights, s.weights) || s.weights == extract::WeightScheme::Custom) {
    s.weights = extract::WeightScheme::Custom;
    s.custom_weights = read_weights_file(options.weights, clip);
  }
  s.angle_difference = parsed<extract::AngleDifference>(options.angles);
  s.distance = parsed<extract::FrameMetric>(options.distance);
  s.dispersion = parsed<extract::Dispersion>(options.dispersion);
  s.initial_classes = parsed<extract::InitialClasses>(options.initial);
  s.cluster_space = parsed<extract::ClusterSpace>(options.clusters);
  s.rate_scaling = parsed<extract::RateScaling>(options.rate);
  s.threshold_update = parsed<extract::ThresholdUpdate>(options.thresholds);
  s.pose_window_seconds = options.pose_window;
  s.max_merges_per_iteration = options.max_merges;
  s.max_iterations = options.iterations;
  s.enforce_count_band = !options.no_band;
  s.skip_leading_frames =
      extract::leading_frames_to_skip(prepared.motion, parsed<extract::LeadingTPose>(options.tpose));
  prepared.glitches = extract::find_glitches(prepared.motion);
  if (options.glitches == "auto")
    s.bridged_glitches = prepared.glitches;
  prepared.interpolation = parsed<extract::Interpolation>(options.interp);
  const std::vector<std::string> problems = s.validate();
  if (!problems.empty()) bad_input("invalid settings: " + problems.front());

  prepared.positions = motion::world_positions_all_frames(clip);
  const motion::UnitsGuess units = motion::guess_units(clip);
  prepared.units_to_cm = motion::meters_per_unit(units.unit) * 100.0;
  prepared.unit_name = std::string(motion::unit_name(units.unit));
  return prepared;
}

MethodRun run_method(const PreparedClip& prepared, const std::string& method, int key_count) {
  if (extract::find_key_method(method) == nullptr) {
    std::string known;
    for (const extract::KeyMethod& m : extract::key_methods()) known += (known.empty() ? "" : ", ") + std::string(m.name);
    bad_input("unknown method \"" + method + "\" (known: " + known + ")");
  }
  MethodRun run;
  run.method = method;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (method == "isodata") {
      run.isodata = extract::extract_isodata(prepared.motion, prepared.settings);
      run.keys = run.isodata->keys;
    } else {
      run.keys = extract::select_keys(method, prepared.motion, prepared.settings, key_count);
    }
  } catch (const std::invalid_argument& error) {
    bad_input(prepared.clip->source_name + ": " + error.what());
  }
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  MethodRun measured = measure_keys(prepared, method, std::move(run.keys), time_ms);
  measured.isodata = std::move(run.isodata);
  return measured;
}

motion::PositionMatrix positions_for(const motion::Clip& clip, const base::ChannelMatrix& channels) {
  motion::Clip copy = clip;
  copy.values.assign(channels.data(), channels.data() + channels.size());
  return motion::world_positions_all_frames(copy);
}

motion::PositionMatrix reconstruction_positions(const PreparedClip& prepared, const base::KeySet& keys,
                                                const base::ChannelMatrix& reconstruction,
                                                base::WorkerPool* workers) {
  if (prepared.interpolation != extract::Interpolation::Linear || keys.empty())
    return positions_for(*prepared.clip, reconstruction);
  const motion::PositionMatrix& original = prepared.positions;
  const auto frames = static_cast<int>(original.rows());
  motion::PositionMatrix out(original.rows(), original.cols());
  // At a key, and before the first or after the last one, the reconstruction is a key's row.
  for (int f = 0; f <= keys.front(); ++f) out.row(f) = original.row(keys.front());
  for (int f = keys.back(); f < frames; ++f) out.row(f) = original.row(keys.back());
  for (const int key : keys) out.row(key) = original.row(key);
  std::vector<int> segments;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i + 1] - keys[i] > 1) segments.push_back(static_cast<int>(i));
  motion::linear_reconstruction_positions(*prepared.clip, prepared.motion.channels, keys, segments, out, workers);
  return out;
}

MethodRun measure_keys(const PreparedClip& prepared, std::string method, base::KeySet keys, double time_ms) {
  MethodRun run;
  run.method = std::move(method);
  run.keys = std::move(keys);
  run.time_ms = time_ms;
  if (prepared.motion.frame_count() == 0) return run;
  const base::ChannelMatrix reconstruction =
      extract::reconstruct(prepared.motion, run.keys, prepared.interpolation);
  run.eq7 = extract::rotation_channel_error(prepared.motion, reconstruction);
  run.position = extract::position_error(prepared.positions, reconstruction_positions(prepared, run.keys, reconstruction),
                                         prepared.units_to_cm);
  return run;
}

nlohmann::json run_json(const PreparedClip& prepared, const MethodRun& run) {
  const extract::Settings& s = prepared.settings;
  nlohmann::json json;
  json["file"] = prepared.clip->source_name;
  json["frames"] = prepared.motion.frame_count();
  json["frame_time"] = prepared.motion.frame_time;
  json["method"] = run.method;
  json["interpolation"] = std::string(extract::to_string(prepared.interpolation));
  // The reading behind the position errors (--position-channels).
  json["position_channels"] = std::string(motion::to_string(prepared.clip->position_channels));
  json["keys"] = run.keys;
  json["key_count"] = run.keys.size();
  json["compression"] = prepared.motion.frame_count() > 0
                            ? static_cast<double>(run.keys.size()) / prepared.motion.frame_count()
                            : 0.0;
  json["time_ms"] = run.time_ms;
  json["error"] = {
      {"eq7", finite_or_null(run.eq7.eq7)},
      {"eq7_channels",
       "rotation channels (every joint's Euler angles made continuous in time, degrees; root translation excluded)"},
      {"eq7_sum_squared", run.eq7.sum_squared},
      {"position_mean", run.position.mean},
      {"position_max", run.position.max},
      {"position_mean_cm", run.position.mean_cm()},
      {"position_max_cm", run.position.max_cm()},
      {"unit", prepared.unit_name},
      {"unit_cm", prepared.units_to_cm},
      {"per_frame_eq7", run.eq7.per_frame},
      {"per_frame_position_mean", run.position.per_frame_mean},
  };
  json["settings"] = {
      {"weights", std::string(extract::to_string(s.weights))},
      {"angles", std::string(extract::to_string(s.angle_difference))},
      {"distance", std::string(extract::to_string(s.distance))},
      {"dispersion", std::string(extract::to_string(s.dispersion))},
      {"initial", std::string(extract::to_string(s.initial_classes))},
      {"clusters", std::string(extract::to_string(s.cluster_space))},
      {"rate_scaling", std::string(extract::to_string(s.rate_scaling))},
      {"thresholds", std::string(extract::to_string(s.threshold_update))},
      {"skip_leading_frames", s.skip_leading_frames},
      {"bridged_glitches", s.bridged_glitches.size()},
      {"pose_window_seconds", finite_or_null(s.pose_window_seconds)},  // null: +inf, every cluster
      {"max_merges", s.max_merges_per_iteration},
      {"iterations", s.max_iterations},
      {"band", s.enforce_count_band},
  };
  nlohmann::json glitches = nlohmann::json::array();
  for (const extract::Glitch& g : prepared.glitches)
    glitches.push_back({{"frame", g.first_frame},
                        {"frames", g.frames},
                        {"joint", prepared.motion.joints[static_cast<std::size_t>(g.joint)].name},
                        {"size_degrees", g.size_degrees}});
  json["glitches"] = glitches;
  const base::AngleContinuity filter = prepared.clip->angle_filter.value_or(base::AngleContinuity{});
  json["continuous_angles"] = {{"filtered", prepared.clip->angle_filter.has_value()},
                               {"wraps_removed", filter.wraps},
                               {"flips_removed", filter.flips},
                               {"values_changed", filter.changed_values}};
  if (!run.isodata) {
    json["clusters"] = nullptr;  // no clusters: a fixed-count method
    json["threshold"] = nullptr;
    return json;
  }
  const extract::ExtractionResult& r = *run.isodata;
  json["clusters"] = r.cluster;
  json["threshold"] = {{"T", r.threshold.T},
                       {"D_T", r.threshold.D_T},
                       {"pair_frame", r.threshold.pair_frame},
                       {"curve", r.threshold.curve}};
  json["count_source"] = std::string(extract::to_string(extract::count_source(r)));
  json["dif"] = r.dif;
  json["parameters"] = {{"K", r.K}, {"O_N", r.O_N}, {"O_s", r.O_s}, {"O_c", r.O_c}, {"L", r.L}, {"I", r.I}};
  json["joint_weights"] = r.joint_weights;
  json["initial_classes"] = {{"count", r.initial_class_count}, {"of_frame", r.initial_class}};
  nlohmann::json iterations = nlohmann::json::array();
  for (const extract::IterationRecord& it : r.iterations)
    iterations.push_back({{"iteration", it.iteration}, {"phase", std::string(extract::to_string(it.phase))},
                          {"count_before", it.count_before}, {"count_after", it.count_after},
                          {"splits", it.splits}, {"merges", it.merges}, {"O_s", it.O_s}, {"O_c", it.O_c}});
  json["iterations"] = iterations;
  json["reached_expected_count"] = r.reached_expected_count;
  nlohmann::json clusters = nlohmann::json::array();
  for (const extract::ClusterSummary& c : r.clusters)
    clusters.push_back({{"first", c.first_frame}, {"last", c.last_frame}, {"size", c.size},
                        {"key_frame", c.key_frame}, {"dispersion", c.dispersion}});
  json["cluster_summary"] = clusters;
  return json;
}

motion::Clip load_clip_or_exit(const std::string& path) {
  motion::BvhReadResult result = motion::read_bvh_file(path);
  for (const motion::BvhWarning& warning : result.warnings) std::cerr << "warning: " << warning.to_string() << '\n';
  if (!result.ok()) {
    std::cerr << "error: " << result.error->to_string() << '\n';
    throw Exit{2};
  }
  return std::move(*result.clip);
}

motion::Clip load_clip_or_exit(const std::string& path, const MotionOptions& motion_options) {
  motion::Clip clip = load_clip_or_exit(path);
  apply_motion_options(clip, motion_options);
  return clip;
}

void write_file_or_exit(const std::string& path, std::string_view bytes) {
  try {
    io::write_file_atomic(path, bytes);
  } catch (const io::FileWriteError& error) {
    std::cerr << "error: " << error.what() << '\n';
    throw Exit{1};
  }
}

std::string json_text(const nlohmann::json& json) { return json.dump(1) + "\n"; }

void write_json(const std::string& path, const nlohmann::json& json) {
  const std::string text = json_text(json);
  if (path == "-") {
    std::cout << text;
    return;
  }
  write_file_or_exit(path, text);
}

std::string format_eq7(double eq7) {
  if (!std::isfinite(eq7)) return eq7 < 0 ? "-inf" : "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", eq7);
  return buffer;
}

}  // namespace keyscope::cli
