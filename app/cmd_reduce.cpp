// `keyscope reduce FILE.bvh [--method M] [--keys N | --max-error TOL] --out OUT.bvh [--resample]`:
// a BVH of only the key-frames, with their original frame numbers in OUT.keys.json beside it;
// or, with --resample, the full-rate reconstruction from those keys as a BVH any tool opens.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "analysis/run.hpp"
#include "analysis/run_bvh.hpp"
#include "analysis/run_json.hpp"
#include "cli_common.hpp"
#include "extract_support.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "methods_support.hpp"

namespace keyscope::cli {
namespace {

struct ReduceCommand {
  std::string path;
  std::string out;
  bool resample = false;
  KeyChoice choice;
  MotionOptions motion;
  ExtractOptions options;
  int threads = 0;  // --threads (0: every core)
};

}  // namespace

void register_reduce(CLI::App& app) {
  auto command = std::make_shared<ReduceCommand>();
  CLI::App* sub = app.add_subcommand(
      "reduce", "Write a clip's key-frames as a BVH (frame numbers in OUT.keys.json), or with --resample its reconstruction");
  sub->add_option("FILE", command->path, "BVH file")->required();
  sub->add_option("--out", command->out, "the BVH to write (written atomically)")->required();
  sub->add_flag("--resample", command->resample,
                "write the full-rate reconstruction from the key-frames instead of the key-frames alone: BVH has "
                "no curves, so every frame is resampled from the --interp reconstruction (linear, slerp or cubic)");
  add_key_choice_options(*sub, command->choice);
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  add_threads_option(*sub, command->threads);
  sub->callback([command] {
    const std::shared_ptr<analysis::LoadedClip> clip = read_clip(command->path, command->motion);
    const analysis::RunOptions run_options = threads_for(*clip, command->threads);
    analysis::Request request = request_from(command->options, *clip);
    apply_choice(request, command->choice);
    const analysis::Run run = analysis::run(*clip, request, nullptr, run_options);
    const analysis::BvhContent content =
        command->resample ? analysis::BvhContent::Resampled : analysis::BvhContent::KeyFramesOnly;
    write_or_exit(command->out, [&] { analysis::write_run_bvh(command->out, *clip, run, content); });
    nlohmann::json json = analysis::to_json(*clip, run);
    json["error"].erase("per_frame_eq7");
    json["error"].erase("per_frame_position_mean");
    json["source"] = command->path;
    json["bvh"] = command->out;
    json["content"] = analysis::content_words(content);
    if (!command->choice.max_error.empty()) json["max_error"] = command->choice.max_error;
    const std::string beside = analysis::keys_json_path(command->out);
    write_json(beside, json);
    std::cout << command->out << ": " << (command->resample ? clip->frame_count() : static_cast<int>(run.keys.size()))
              << " frames (" << run.keys.size() << " key-frames of " << clip->frame_count() << ", method "
              << run.method << "), E " << format_eq7(run.eq7.eq7) << ", position max "
              << run.position.max_cm() << " cm; frame numbers in " << beside << "\n";
  });
}

}  // namespace keyscope::cli
