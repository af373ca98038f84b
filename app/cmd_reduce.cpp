// `keyscope reduce FILE.bvh [--method M] [--keys N | --max-error TOL] --out OUT.bvh [--resample]`:
// a BVH of only the key-frames, with their original frame numbers in OUT.keys.json beside it;
// or, with --resample, the full-rate reconstruction from those keys as a BVH any tool opens.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "cli_common.hpp"
#include "extract_support.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_writer.hpp"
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
};

// OUT.bvh -> OUT.keys.json (any other name: NAME.keys.json).
std::string keys_json_path(const std::string& out) {
  std::filesystem::path path(out);
  if (path.extension() == ".bvh" || path.extension() == ".BVH") path.replace_extension();
  return path.string() + ".keys.json";
}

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
  sub->callback([command] {
    const std::shared_ptr<const analysis::LoadedClip> clip = read_clip(command->path, command->motion);
    analysis::Request request = request_from(command->options, *clip);
    apply_choice(request, command->choice);
    const analysis::Run run = analysis::run(*clip, request);
    write_or_exit(command->out, [&] {
      if (command->resample) {
        const base::ChannelMatrix reconstruction = extract::reconstruct(clip->motion, run.keys, run.interpolation);
        motion::write_bvh_file(command->out, clip->clip_with_channels(reconstruction));
      } else {
        motion::write_bvh_file(command->out, clip->clip_with_channels(clip->motion.channels), run.keys);
      }
    });
    nlohmann::json json = analysis::to_json(*clip, run);
    json["error"].erase("per_frame_eq7");
    json["error"].erase("per_frame_position_mean");
    json["source"] = command->path;
    json["bvh"] = command->out;
    json["content"] = command->resample ? "resampled: every frame reconstructed from the keys"
                                        : "key-frames only: BVH frame k is source frame keys[k]";
    if (!command->choice.max_error.empty()) json["max_error"] = command->choice.max_error;
    const std::string beside = keys_json_path(command->out);
    write_json(beside, json);
    std::cout << command->out << ": " << (command->resample ? clip->frame_count() : static_cast<int>(run.keys.size()))
              << " frames (" << run.keys.size() << " key-frames of " << clip->frame_count() << ", method "
              << run.method << "), E " << format_eq7(run.eq7.eq7) << ", position max "
              << run.position.max_cm() << " cm; frame numbers in " << beside << "\n";
  });
}

}  // namespace keyscope::cli
