// `keyscope compare FILE.bvh [--keys N] [--json PATH|-] [pipeline options]`: every key-frame
// method at the same key counts, the paper's floor(N/25) + 2 and 2%, 4% and 8% of the frames (or
// the one count of --keys), with E (Eq. 7), the world joint position error (mean and max) and
// each method's squared error (the sum inside Eq. 7's log) as a ratio to the exact optimum's at
// that count; ISODATA, which finds its own count, beside the optimum at that count. The paper's
// Figure 3, extended (issue 5).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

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

// Every method that honours a count, at one count.
struct CountBlock {
  std::string label;  // "floor(N/25)+2", "2%", "4%", "8%", "--keys"
  int key_count = 0;
  std::vector<MethodRun> runs;  // registry order; "optimal" is one of them
  double optimal_sum_squared = 0.0;
};

int clamp_count(int count, int frames) { return std::clamp(count, std::min(2, frames), frames); }

// The counts of the table: --keys alone, or the paper's and 2%, 4%, 8% of the frames (rounded).
std::vector<CountBlock> counts_for(int frames, int keys) {
  if (keys > 0) return {{"--keys", clamp_count(keys, frames), {}, 0.0}};
  std::vector<CountBlock> blocks{{"floor(N/25)+2", clamp_count(frames / 25 + 2, frames), {}, 0.0}};
  for (int percent : {2, 4, 8})
    blocks.push_back({std::to_string(percent) + "%",
                      clamp_count(static_cast<int>(std::lround(frames * percent / 100.0)), frames), {}, 0.0});
  return blocks;
}

const MethodRun& optimal_run(const CountBlock& block) {
  for (const MethodRun& run : block.runs)
    if (run.method == "optimal") return run;
  return block.runs.front();  // unreachable: the registry has "optimal"
}

// A method's squared error over the optimum's at the same count: >= 1 for every method with
// linear reconstruction (the optimum is exact for it); 1 when both are exact; null (infinite)
// when only the optimum is.
nlohmann::json ratio_json(double sum_squared, double optimal_sum_squared) {
  if (optimal_sum_squared > 0.0) return sum_squared / optimal_sum_squared;
  return sum_squared > 0.0 ? nlohmann::json(nullptr) : nlohmann::json(1.0);
}

std::string ratio_text(const nlohmann::json& ratio) {
  if (ratio.is_null()) return "inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", ratio.get<double>());
  return buffer;
}

// One method's entry: `method`, `keys`, `key_count`, `compression`, `time_ms` and `error` exactly
// as `keyscope extract --json` writes them (run_json), and `ratio_to_optimal`.
nlohmann::json method_json(const PreparedClip& prepared, const MethodRun& run, double optimal_sum_squared) {
  const nlohmann::json full = run_json(prepared, run);
  nlohmann::json one;
  for (const char* field : {"method", "keys", "key_count", "compression", "time_ms", "error"}) one[field] = full[field];
  one["ratio_to_optimal"] = ratio_json(run.eq7.sum_squared, optimal_sum_squared);
  return one;
}

void print_row(const MethodRun& run, const nlohmann::json& ratio) {
  std::printf("  %-10s %6zu %10s %14.3f %13.3f %11s %10.1f\n", run.method.c_str(), run.keys.size(),
              format_eq7(run.eq7.eq7).c_str(), run.position.mean_cm(), run.position.max_cm(),
              ratio_text(ratio).c_str(), run.time_ms);
}

void print_header() {
  std::printf("  %-10s %6s %10s %14s %13s %11s %10s\n", "method", "keys", "E (Eq. 7)", "pos mean (cm)",
              "pos max (cm)", "sq/optimal", "time (ms)");
}

}  // namespace

void register_compare(CLI::App& app) {
  auto command = std::make_shared<CompareCommand>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Every key-frame method at the paper's count floor(N/25)+2 and at 2%, 4% and 8% of the frames (or --keys): "
      "E (Eq. 7), position mean and max, squared error as a ratio to the exact optimum's; ISODATA at its own count");
  sub->add_option("FILE", command->path, "BVH file")->required();
  sub->add_option("--keys", command->keys, "one key count instead of the four (clamped to the clip)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", command->json,
                  "write the comparison as JSON to PATH, or - for stdout: {file, frames, frame_time, interpolation, "
                  "settings, counts: [{label, key_count, optimal_sum_squared, methods: [{method, keys, key_count, "
                  "compression, time_ms, error (as extract --json), ratio_to_optimal}]}], isodata: {the same fields, "
                  "optimal_sum_squared at its count}}");
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    const motion::Clip clip = load_clip_or_exit(command->path);
    const PreparedClip prepared = prepare_clip(clip, command->options);
    const int frames = prepared.motion.frame_count();

    std::vector<CountBlock> blocks = counts_for(frames, command->keys);
    for (CountBlock& block : blocks) {
      for (const extract::KeyMethod& method : extract::key_methods())
        if (method.honours_key_count) block.runs.push_back(run_method(prepared, std::string(method.name), block.key_count));
      block.optimal_sum_squared = optimal_run(block).eq7.sum_squared;
    }
    // ISODATA finds its own count; the optimum at that count is its floor.
    const MethodRun isodata = run_method(prepared, "isodata", 0);
    const int isodata_count = static_cast<int>(isodata.keys.size());
    double isodata_floor = 0.0;
    for (const CountBlock& block : blocks)
      if (block.key_count == isodata_count) isodata_floor = block.optimal_sum_squared;
    if (std::none_of(blocks.begin(), blocks.end(), [&](const CountBlock& b) { return b.key_count == isodata_count; }))
      isodata_floor = run_method(prepared, "optimal", isodata_count).eq7.sum_squared;

    nlohmann::json json;
    json["file"] = clip.source_name;
    json["frames"] = frames;
    json["frame_time"] = prepared.motion.frame_time;
    json["interpolation"] = std::string(extract::to_string(prepared.interpolation));
    json["settings"] = run_json(prepared, isodata)["settings"];
    json["counts"] = nlohmann::json::array();
    for (const CountBlock& block : blocks) {
      nlohmann::json entry{{"label", block.label}, {"key_count", block.key_count},
                           {"optimal_sum_squared", block.optimal_sum_squared}, {"methods", nlohmann::json::array()}};
      for (const MethodRun& run : block.runs) entry["methods"].push_back(method_json(prepared, run, block.optimal_sum_squared));
      json["counts"].push_back(entry);
    }
    json["isodata"] = method_json(prepared, isodata, isodata_floor);
    json["isodata"]["optimal_sum_squared"] = isodata_floor;
    if (command->json == "-") {
      write_json("-", json);
      return;
    }

    std::printf("%s: %d frames, %s reconstruction\n", clip.source_name.c_str(), frames,
                std::string(extract::to_string(prepared.interpolation)).c_str());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const CountBlock& block = blocks[b];
      std::printf("\n%d key-frames (%s)\n", block.key_count, block.label.c_str());
      print_header();
      for (std::size_t m = 0; m < block.runs.size(); ++m) print_row(block.runs[m], json["counts"][b]["methods"][m]["ratio_to_optimal"]);
    }
    std::printf("\n%d key-frames (the count ISODATA finds)\n", isodata_count);
    print_header();
    print_row(isodata, json["isodata"]["ratio_to_optimal"]);
    std::printf("\n  E: Eq. 7 over the rotation channels (log10 of the mean squared degrees per frame); position error of\n"
                "  every joint and end site by forward kinematics; sq/optimal: the squared error (the sum inside Eq. 7)\n"
                "  over the exact optimum's at the same count; time: the key selection alone\n");
    if (!command->json.empty()) write_json(command->json, json);
  });
}

}  // namespace keyscope::cli
