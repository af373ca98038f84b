// `keyscope extract FILE.bvh [--method NAME] [--keys N | --max-error 1cm|2deg] [--weights ...]
// [--interp linear|slerp] [...the pipeline's options] [--json PATH|-]`: key-frames of one clip
// with a short summary (frames, key-frames, compression, T and D_T, clusters, E, position error,
// time), or everything the viewer shows as JSON.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "extract_support.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "keyscope/extract/methods.hpp"
#include "methods_support.hpp"

namespace keyscope::cli {
namespace {

struct ExtractCommand {
  std::string path;
  KeyChoice choice;  // --method, --keys or --max-error, as batch and reduce take them
  std::string json;
  MotionOptions motion;
  ExtractOptions options;
  int threads = 0;  // --threads (0: every core)
};

void print_summary(const analysis::LoadedClip& clip, const analysis::Run& run) {
  const int frames = clip.frame_count();
  std::printf("%s: %d frames at %.1f Hz, method %s, %s reconstruction\n", clip.skeleton.source_name.c_str(),
              frames, clip.motion.frame_time > 0 ? 1.0 / clip.motion.frame_time : 0.0,
              run.method.c_str(), std::string(extract::to_string(run.interpolation)).c_str());
  std::printf("  key-frames   %zu (compression %.2f%%)\n", run.keys.size(),
              frames > 0 ? 100.0 * static_cast<double>(run.keys.size()) / frames : 0.0);
  if (run.isodata) {
    const extract::ExtractionResult& r = *run.isodata;
    std::printf("  threshold    T = %d, D_T = %.4f (Eq. 2, %s)%s\n", r.threshold.T, r.threshold.D_T,
                std::string(extract::to_string(run.settings.dispersion)).c_str(),
                run.settings.skip_leading_frames > 0 ? ", T-pose frame 0 skipped" : "");
    std::printf("  clusters     %zu (initial %d, K = %d, %d iterations of I = %d)\n", r.clusters.size(),
                r.initial_class_count, r.K, r.iterations_run, r.I);
  }
  std::printf("  E (Eq. 7)    %s over %zu rotation channels\n", format_eq7(run.eq7.eq7).c_str(), run.eq7.columns.size());
  std::printf("  position     mean %.3f cm, max %.3f cm (unit %s = %.3f cm)\n", run.position.mean_cm(),
              run.position.max_cm(), clip.unit_name.c_str(), clip.units_to_cm);
  std::printf("  time         %.3f ms (extraction alone)\n", run.time_ms);
}

}  // namespace

void register_extract(CLI::App& app) {
  auto command = std::make_shared<ExtractCommand>();
  CLI::App* sub = app.add_subcommand("extract", "Key-frames of a clip: the paper's ISODATA method or a baseline");
  sub->add_option("FILE", command->path, "BVH file")->required();
  add_key_choice_options(*sub, command->choice);
  sub->add_option("--json", command->json, "write the full result as JSON to PATH, or - for stdout");
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  add_threads_option(*sub, command->threads);
  sub->callback([command] {
    const std::shared_ptr<analysis::LoadedClip> clip = read_clip(command->path, command->motion);
    const analysis::RunOptions run_options = threads_for(*clip, command->threads);
    analysis::Request request = request_from(command->options, *clip);
    apply_choice(request, command->choice);
    const analysis::Run run = analysis::run(*clip, request, nullptr, run_options);
    const nlohmann::json json = analysis::to_json(*clip, run);
    if (command->json == "-") {
      write_json("-", json);
      return;
    }
    print_summary(*clip, run);
    if (request.max_error)
      std::printf("  budget       --max-error %s (the fewest keys within it)\n", command->choice.max_error.c_str());
    if (!command->json.empty()) write_json(command->json, json);
  });
}

}  // namespace keyscope::cli
