// `keyscope table FILE.bvh... [--method NAME] [--keys N]`: the paper's Table 1 columns for each
// file: frames, key-frames, compression ratio, time, E (ISODATA with the default settings or the
// given options; or any method of the registry, at --keys or the count ISODATA finds, as
// `keyscope extract` takes it).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "extract_support.hpp"
#include "analysis/run.hpp"
#include "keyscope/extract/methods.hpp"

namespace keyscope::cli {
namespace {

struct TableCommand {
  std::vector<std::string> paths;
  std::string method = "isodata";
  int keys = 0;
  std::string json;
  MotionOptions motion;
  ExtractOptions options;
};

}  // namespace

void register_table(CLI::App& app) {
  auto command = std::make_shared<TableCommand>();
  CLI::App* sub = app.add_subcommand("table", "The paper's Table 1 for each file: frames, key-frames, compression, time, E");
  sub->add_option("FILES", command->paths, "BVH files")->required();
  std::vector<std::string> names;
  for (const extract::KeyMethod& method : extract::key_methods()) names.emplace_back(method.name);
  sub->add_option("--method", command->method, "key-frame method")->check(CLI::IsMember(names))->default_str("isodata");
  sub->add_option("--keys", command->keys, "key count for the fixed-count methods (default: the count ISODATA finds)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", command->json, "write the rows as JSON to PATH, or - for stdout");
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::string> lines;
    for (const std::string& path : command->paths) {
      const std::shared_ptr<const analysis::LoadedClip> clip = read_clip(path, command->motion);
      analysis::Request request = request_from(command->options, *clip);
      request.method = command->method;
      request.keys = command->keys;  // 0: the count ISODATA finds
      const analysis::Run run = analysis::run(*clip, request);
      const int frames = clip->frame_count();
      const double compression = frames > 0 ? static_cast<double>(run.keys.size()) / frames : 0.0;
      char line[512];
      std::snprintf(line, sizeof line, "%-20s %8d %10zu %11.1f%% %10.3f %10s",
                    std::filesystem::path(path).filename().string().c_str(), frames, run.keys.size(),
                    100.0 * compression, run.time_ms, format_eq7(run.eq7.eq7).c_str());
      lines.emplace_back(line);
      rows.push_back({{"file", path}, {"method", run.method}, {"frames", frames}, {"key_frames", run.keys.size()},
                      {"compression", compression}, {"time_ms", run.time_ms},
                      {"eq7", std::isfinite(run.eq7.eq7) ? nlohmann::json(run.eq7.eq7) : nlohmann::json(nullptr)}});
    }
    if (command->json == "-") {
      write_json("-", rows);
      return;
    }
    std::printf("%-20s %8s %10s %12s %10s %10s\n", "Motion", "Frames", "Key-frames", "Compression", "Time (ms)", "E (Eq. 7)");
    for (const std::string& line : lines) std::printf("%s\n", line.c_str());
    std::printf("Method %s; E over the rotation channels (degrees), linear reconstruction unless --interp slerp\n",
                command->method.c_str());
    if (!command->json.empty()) write_json(command->json, rows);
  });
}

}  // namespace keyscope::cli
