#include "library_bridge.hpp"

#include <algorithm>
#include <exception>
#include <functional>
#include <thread>

#include "analysis/errors.hpp"
#include "core_sharing.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/methods.hpp"
#include "method_comparison.hpp"
#include "run_view.hpp"
#include "thread_priority.hpp"
#include "weight_presets.hpp"

namespace keyscope::viewer {
namespace {

// The run with the user's removed keys taken out (KeyEdits::removed: an exclusion applied to
// every run's keys, the ends kept) and measured again; the method's own details stay.
analysis::Run without_removed(const LoadedClip& clip, const analysis::Request& request, analysis::Run run,
                              const base::KeySet& removed, const analysis::Run* previous,
                              const analysis::RunOptions& options) {
  base::KeySet keys;
  const int last = clip.frame_count() - 1;
  for (const int key : run.keys)
    if (key == 0 || key == last || !std::binary_search(removed.begin(), removed.end(), key)) keys.push_back(key);
  if (keys == run.keys) return run;
  analysis::Run measured = analysis::measure(clip, request, run.method, std::move(keys), run.time_ms, previous, options);
  measured.isodata = std::move(run.isodata);
  measured.features = std::move(run.features);
  measured.pinned = std::move(run.pinned);
  measured.key_count_asked = run.key_count_asked;
  return measured;
}

ExtractionView run_extraction_controlled(const LoadedClip& clip, const ExtractionRequest& request,
                                         const ExtractionView* previous, RunControl* control) {
  try {
    // Every core, and the previous run's features and segments: a person waits for this.
    analysis::RunOptions options{.use_clip_workers = true, .keep_reconstruction = true};
    if (control != nullptr) {
      options.cancelled = &control->cancelled;
      options.progress = &control->progress;
    }
    const analysis::Run* before = previous != nullptr ? previous->run.get() : nullptr;
    const analysis::Request asked = analysis_request(clip, request);
    analysis::Run run = analysis::run(clip, asked, before, options);
    if (!request.edits.removed.empty()) run = without_removed(clip, asked, std::move(run), request.edits.removed, before, options);
    return view_of(clip, std::make_shared<const analysis::Run>(std::move(run)));
  } catch (const std::exception& error) {
    ExtractionView view;
    view.method = request.method;
    view.error = error.what();
    return view;
  }
}

ExtractionView run_extraction(const LoadedClip& clip, const ExtractionRequest& request,
                              const ExtractionView* previous) {
  return run_extraction_controlled(clip, request, previous, nullptr);
}

}  // namespace

ClipLoader clip_file_loader(const analysis::MotionReading& reading, int background_from_frames) {
  return [reading, background_from_frames](const std::string& path) -> LoadResult {
    try {
      std::shared_ptr<LoadedClip> clip = analysis::read_clip(path, reading);
      const bool background = background_from_frames > 0 && clip->frame_count() >= background_from_frames;
      const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
      // A long clip's runs leave a core to the UI (core_sharing.hpp), below its priority.
      clip->workers = std::make_shared<base::WorkerPool>(
          background ? background_pool_threads(cores) : static_cast<int>(cores),
          [background] {
            name_this_thread("keyscope-pool");
            if (background) lower_this_thread_priority();
          });
      return {std::move(clip), ""};
    } catch (const analysis::InputError& error) {
      return {nullptr, error.what()};
    }
  };
}

LoadResult load_clip_file(const std::string& path) { return clip_file_loader()(path); }

analysis::Request analysis_request(const LoadedClip& clip, const ExtractionRequest& request) {
  analysis::Request out;
  out.method = request.method;
  out.keys = request.keys;
  out.pinned = request.edits.forced();  // KeyEdits: pinned and added keys are forced keys of the run
  if (request.max_error > 0.0) {
    analysis::Tolerance tolerance;
    tolerance.kind = request.max_error_degrees ? analysis::Tolerance::Kind::Channel : analysis::Tolerance::Kind::Position;
    tolerance.value = request.max_error;
    out.max_error = tolerance;
  }
  extract::Settings& settings = out.settings;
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
  settings.angle_difference = request.angle_difference;
  settings.distance = request.distance;
  settings.cluster_space = request.cluster_space;
  out.interpolation = request.interpolation;
  // `--tpose auto` and `--glitches auto`, extract's defaults: the Request's own.
  return out;
}

Extractor library_extractor() {
  Extractor extractor;
  // The library's registry, in its order ("isodata" first: the paper's method is the default).
  for (const extract::KeyMethod& method : extract::key_methods()) extractor.methods.emplace_back(method.name);
  extractor.run = run_extraction;
  extractor.run_controlled = [](const LoadedClip& clip, const ExtractionRequest& request,
                                const ExtractionView* previous, RunControl& control) {
    return run_extraction_controlled(clip, request, previous, &control);
  };
  extractor.preset_weights = preset_weights;
  extractor.compare = compare_methods_at;
  return extractor;
}

}  // namespace keyscope::viewer
