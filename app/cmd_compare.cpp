// `keyscope compare FILE.bvh [--keys N] [--json PATH|-]`: every key-frame method at the same key
// count (ISODATA's own count unless --keys is given), Eq. 7 and the world joint position error
// side by side: the paper's Figure 3.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "extract_support.hpp"
#include "keyscope/extract/methods.hpp"

namespace keyscope::cli {
namespace {

struct CompareCommand {
  std::string path;
  int keys = 0;
  std::string json;
  ExtractOptions options;
};

}  // namespace

void register_compare(CLI::App& app) {
  auto command = std::make_shared<CompareCommand>();
  CLI::App* sub = app.add_subcommand("compare", "Every key-frame method at the same key count: E and position error (the paper's Figure 3)");
  sub->add_option("FILE", command->path, "BVH file")->required();
  sub->add_option("--keys", command->keys, "key count (default: the count ISODATA finds)")->check(CLI::PositiveNumber);
  sub->add_option("--json", command->json, "write every method's keys and error as JSON to PATH, or - for stdout");
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    const motion::Clip clip = load_clip_or_exit(command->path);
    const PreparedClip prepared = prepare_clip(clip, command->options);
    std::vector<MethodRun> runs;
    runs.push_back(run_method(prepared, "isodata", 0));
    const int keys = command->keys > 0 ? command->keys : static_cast<int>(runs.front().keys.size());
    for (const extract::KeyMethod& method : extract::key_methods())
      if (method.name != "isodata" && method.honours_key_count) runs.push_back(run_method(prepared, std::string(method.name), keys));

    nlohmann::json json;
    json["file"] = clip.source_name;
    json["frames"] = prepared.motion.frame_count();
    json["frame_time"] = prepared.motion.frame_time;
    json["key_count"] = keys;
    json["interpolation"] = std::string(extract::to_string(prepared.interpolation));
    json["methods"] = nlohmann::json::array();
    for (const MethodRun& run : runs) {
      nlohmann::json one = run_json(prepared, run);
      one["error"].erase("per_frame_eq7");
      one["error"].erase("per_frame_position_mean");
      for (const char* heavy : {"dif", "clusters", "threshold", "initial_classes", "cluster_summary", "joint_weights"})
        one.erase(heavy);
      one.erase("file");
      one.erase("frames");
      one.erase("frame_time");
      json["methods"].push_back(one);
    }
    if (command->json == "-") {
      write_json("-", json);
      return;
    }
    std::printf("%s: %d frames, %d key-frames (%s), %s reconstruction\n", clip.source_name.c_str(),
                prepared.motion.frame_count(), keys, command->keys > 0 ? "--keys" : "ISODATA's count",
                std::string(extract::to_string(prepared.interpolation)).c_str());
    std::printf("  %-10s %6s %10s %14s %14s %10s\n", "method", "keys", "E (Eq. 7)", "pos mean (cm)", "pos max (cm)", "time (ms)");
    for (const MethodRun& run : runs)
      std::printf("  %-10s %6zu %10s %14.3f %14.3f %10.3f\n", run.method.c_str(), run.keys.size(),
                  format_eq7(run.eq7.eq7).c_str(), run.position.mean_cm(), run.position.max_cm(), run.time_ms);
    std::printf("  E over the rotation channels (degrees); position error of every joint and end site, by forward kinematics\n");
    if (!command->json.empty()) write_json(command->json, json);
  });
}

}  // namespace keyscope::cli
