// `keyscope table FILE.bvh...`: the paper's Table 1 columns for each file: frames, key-frames,
// compression ratio, time, E (ISODATA with the default settings or the given options).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "extract_support.hpp"

namespace keyscope::cli {
namespace {

struct TableCommand {
  std::vector<std::string> paths;
  std::string json;
  ExtractOptions options;
};

}  // namespace

void register_table(CLI::App& app) {
  auto command = std::make_shared<TableCommand>();
  CLI::App* sub = app.add_subcommand("table", "The paper's Table 1 for each file: frames, key-frames, compression, time, E");
  sub->add_option("FILES", command->paths, "BVH files")->required();
  sub->add_option("--json", command->json, "write the rows as JSON to PATH, or - for stdout");
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::string> lines;
    for (const std::string& path : command->paths) {
      const motion::Clip clip = load_clip_or_exit(path);
      const PreparedClip prepared = prepare_clip(clip, command->options);
      const MethodRun run = run_method(prepared, "isodata", 0);
      const int frames = prepared.motion.frame_count();
      const double compression = frames > 0 ? static_cast<double>(run.keys.size()) / frames : 0.0;
      char line[512];
      std::snprintf(line, sizeof line, "%-20s %8d %10zu %11.1f%% %10.3f %10s",
                    std::filesystem::path(path).filename().string().c_str(), frames, run.keys.size(),
                    100.0 * compression, run.time_ms, format_eq7(run.eq7.eq7).c_str());
      lines.emplace_back(line);
      rows.push_back({{"file", path}, {"frames", frames}, {"key_frames", run.keys.size()},
                      {"compression", compression}, {"time_ms", run.time_ms},
                      {"eq7", std::isfinite(run.eq7.eq7) ? nlohmann::json(run.eq7.eq7) : nlohmann::json(nullptr)}});
    }
    if (command->json == "-") {
      write_json("-", rows);
      return;
    }
    std::printf("%-20s %8s %10s %12s %10s %10s\n", "Motion", "Frames", "Key-frames", "Compression", "Time (ms)", "E (Eq. 7)");
    for (const std::string& line : lines) std::printf("%s\n", line.c_str());
    std::printf("E over the rotation channels (degrees), linear reconstruction unless --interp slerp\n");
    if (!command->json.empty()) write_json(command->json, rows);
  });
}

}  // namespace keyscope::cli
