#include "extract_support.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <span>
#include <sstream>
#include <string_view>
#include <thread>

#include "analysis/errors.hpp"
#include "analysis/run_json.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/words.hpp"

namespace keyscope::cli {
namespace {

// A settings enum's words (the library's list, in its order) as CLI::IsMember takes them.
template <typename Enum>
std::vector<std::string> word_list() {
  const std::span<const std::string_view> words = extract::words<Enum>();
  return {words.begin(), words.end()};
}

// `word` as the enum it names. The flags' checks admit only the library's words, so a word that
// does not parse is a caller's bug.
template <typename Enum>
Enum parsed(const std::string& word) {
  Enum value{};
  if (!extract::parse(word, value)) throw analysis::InputError("unknown word \"" + word + "\"");
  return value;
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

bool parse_pins(const std::string& text, base::KeySet& out) {
  out.clear();
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    int frame = -1;
    const char* first = text.data() + begin;
    const char* last = text.data() + end;
    const auto [stop, error] = std::from_chars(first, last, frame);
    if (first == last || error != std::errc() || stop != last || frame < 0) return false;
    out.push_back(frame);
    if (end == text.size()) return true;
    begin = end + 1;
  }
}

void add_threads_option(CLI::App& command, int& threads) {
  command
      .add_option("--threads", threads,
                  "threads for the run: 0 (default) for every core, 1 for one; the results are the same for any count")
      ->check(CLI::NonNegativeNumber);
}

analysis::RunOptions threads_for(analysis::LoadedClip& clip, int threads) {
  const int count = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (count > 1) clip.workers = std::make_shared<base::WorkerPool>(count);
  return {.use_clip_workers = count > 1};
}

void add_extract_options(CLI::App& command, ExtractOptions& options) {
  command.add_option("--weights", options.weights,
                     "Eq. 1 joint weights: hierarchy (subtree size, parents weigh more), equal, or a "
                     "FILE of '<joint name> <weight>' lines (unnamed joints weigh 1)")
      ->check([](const std::string& text) {
        // A preset's word, or a file: what is in the file is read, and checked, with the clip.
        extract::WeightScheme preset{};
        if (extract::parse(text, preset) && preset != extract::WeightScheme::Custom) return std::string();
        std::error_code error;
        if (std::filesystem::is_regular_file(text, error)) return std::string();
        return "expected hierarchy, equal or a weights file, found \"" + text + "\" (" +
               (std::filesystem::exists(text, error) ? "not a file" : "no such file") + ")";
      })
      ->default_str(options.weights);
  command.add_option("--interp", options.interp, "reconstruction: linear (the paper), slerp (per-joint quaternions, linear root position) or cubic "
                  "(glTF's CUBICSPLINE: Hermite curves on quaternions and positions, tangents fitted per segment)")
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
      ->type_name("SECONDS")
      ->check([](const std::string& text) {
        char* end = nullptr;
        const double seconds = std::strtod(text.c_str(), &end);
        if (!text.empty() && *end == '\0' && seconds > 0.0) return std::string();  // NaN is not > 0
        return "expected a number of seconds greater than 0, or inf, found \"" + text + "\"";
      })
      ->default_str(number_text(extract::Settings{}.pose_window_seconds));
  command.add_option("--rate-scaling", options.rate, "K and O_N at rates other than 120 Hz: per-second (same keys per second) or per-frame (N/25 as printed)")
      ->check(CLI::IsMember(word_list<extract::RateScaling>()))->default_str(options.rate);
  command.add_option("--thresholds", options.thresholds, "O_s and O_c: static (Eq. 4/5 once) or dynamic (re-derived after each split/merge)")
      ->check(CLI::IsMember(word_list<extract::ThresholdUpdate>()))->default_str(options.thresholds);
  command.add_option("--tpose", options.tpose, "frame 0 as the CMU T-pose: auto (detect), keep, or skip (it stays a key, out of the clustering)")
      ->check(CLI::IsMember(word_list<extract::LeadingTPose>()))->default_str(options.tpose);
  command.add_option("--glitches", options.glitches,
                     "marker glitches (a joint jumping away and back within 3 frames): auto (bridged: the "
                     "pipeline sees the straight line over them, so they do not decide Eq. 2) or keep")
      ->check(CLI::IsMember(word_list<extract::GlitchHandling>()))
      ->default_str(options.glitches);
  command.add_option("--max-merges", options.max_merges, "L, merges per iteration (0: half the count)")
      ->check(CLI::NonNegativeNumber)->default_str("0");
  command.add_option("--iterations", options.iterations, "I, iterations (0: Eq. 6, floor(N/2K))")
      ->check(CLI::NonNegativeNumber)->default_str("0");
  command.add_flag("--no-band", options.no_band, "do not bring the final cluster count into [K/2, 2K]");
  command.add_option("--pin", options.pin,
                     "FRAMES kept as keys by every method, e.g. 0,120,350 (0-based; repeats are merged): the exact "
                     "optimum and --max-error keep them as forced keys of their search (the count includes them), "
                     "the other methods add them to their own keys; the JSON lists them as \"pinned\"")
      ->type_name("FRAMES")
      ->check([](const std::string& text) {
        base::KeySet frames;
        return parse_pins(text, frames) ? std::string()
                                        : "expected frame numbers 0 or more separated by commas (0,120,350), found \"" +
                                              text + "\"";
      });
}

analysis::Request request_from(const ExtractOptions& options, const analysis::LoadedClip& clip) {
  analysis::Request request;
  extract::Settings& s = request.settings;
  // "custom" is not a word of --weights: any word but a preset's names a weights file.
  if (!extract::parse(options.weights, s.weights) || s.weights == extract::WeightScheme::Custom) {
    s.weights = extract::WeightScheme::Custom;
    s.custom_weights = analysis::read_weights_file(options.weights, clip.skeleton);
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
  request.tpose = parsed<extract::LeadingTPose>(options.tpose);
  request.glitches = parsed<extract::GlitchHandling>(options.glitches);
  request.interpolation = parsed<extract::Interpolation>(options.interp);
  // A frame past the clip's end is refused by analysis::run, which knows the frames it runs on.
  if (!options.pin.empty() && !parse_pins(options.pin, request.pinned))
    throw analysis::InputError("--pin " + options.pin + ": expected frame numbers separated by commas");
  return request;
}

void write_json(const std::string& path, const nlohmann::json& json) {
  const std::string text = analysis::json_text(json);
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
