// `keyscope compare FILE.bvh [--keys N] [--json PATH|-] [pipeline options]`: every key-frame
// method at the same key counts, the paper's floor(N/25) + 2 and 2%, 4% and 8% of the frames (or
// the one count of --keys), with E (Eq. 7), the world joint position error (mean and max) and
// each method's squared error (the sum inside Eq. 7's log) as a ratio to the exact optimum's at
// that count; ISODATA, which finds its own count, beside the optimum at that count. The paper's
// Figure 3, extended. `--plot PNG`: the error of every method against the key count
// (2% to 10% of the frames), drawn offscreen.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "extract_support.hpp"
#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#ifdef KEYSCOPE_HAS_VIEWER
#include "keyscope/render/image.hpp"
#include "plot.hpp"
#endif

namespace keyscope::cli {
namespace {

struct CompareCommand {
  std::string path;
  int keys = 0;
  std::string json;
  std::string plot;
  std::string plot_size = "1500x520";
  MotionOptions motion;
  ExtractOptions options;
};

// Every method that honours a count, at one count.
struct CountBlock {
  std::string label;  // "floor(N/25)+2", "2%", "4%", "8%", "--keys"
  int key_count = 0;
  std::vector<analysis::Run> runs;  // registry order; "optimal" is one of them
  double optimal_sum_squared = 0.0;
  // The second objective of the optimum: linear interpolation of the world joint
  // positions between the keys, its exact minimum at this count and the keys that reach it.
  double optimal_position_sum_squared = 0.0;
  base::KeySet optimal_position_keys;
};

int clamp_count(int count, int frames) { return std::clamp(count, std::min(2, frames), frames); }

// The counts of the table: --keys alone, or the paper's and 2%, 4%, 8% of the frames (rounded).
std::vector<CountBlock> counts_for(int frames, int keys) {
  const auto block = [](std::string label, int count) {
    CountBlock b;
    b.label = std::move(label);
    b.key_count = count;
    return b;
  };
  if (keys > 0) return {block("--keys", clamp_count(keys, frames))};
  std::vector<CountBlock> blocks{block("floor(N/25)+2", clamp_count(frames / 25 + 2, frames))};
  for (int percent : {2, 4, 8})
    blocks.push_back(block(std::to_string(percent) + "%",
                           clamp_count(static_cast<int>(std::lround(frames * percent / 100.0)), frames)));
  return blocks;
}

const analysis::Run& optimal_run(const CountBlock& block) {
  for (const analysis::Run& run : block.runs)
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

// `method` at `count` keys with the request's settings (0: the count ISODATA finds).
analysis::Run run_at(const analysis::LoadedClip& clip, analysis::Request request, const std::string& method, int count) {
  request.method = method;
  request.keys = count;
  return analysis::run(clip, request);
}

// One method's entry: `method`, `keys`, `key_count`, `compression`, `time_ms` and `error` exactly
// as `keyscope extract --json` writes them (analysis::to_json), `ratio_to_optimal`, and the world joint
// positions' chord error of its keys with its ratio to the positions' optimum.
nlohmann::json method_json(const analysis::LoadedClip& clip, const analysis::Run& run, double optimal_sum_squared,
                           const extract::ChordCost& position_chord, double optimal_position_sum_squared) {
  const nlohmann::json full = analysis::to_json(clip, run);
  nlohmann::json one;
  for (const char* field : {"method", "keys", "key_count", "compression", "time_ms", "error"}) one[field] = full[field];
  // With --pin: which keys are pinned and how (analysis::to_json writes them only then).
  for (const char* field : {"pinned", "key_count_asked", "pin_mode"})
    if (full.contains(field)) one[field] = full[field];
  one["ratio_to_optimal"] = ratio_json(run.eq7.sum_squared, optimal_sum_squared);
  const double position_sum = run.keys.empty() ? 0.0 : position_chord.key_set(run.keys);
  one["position_chord_sum_squared"] = position_sum;
  one["position_ratio_to_optimal"] = ratio_json(position_sum, optimal_position_sum_squared);
  return one;
}

void print_row(const analysis::Run& run, const nlohmann::json& entry) {
  std::printf("  %-10s %6zu %10s %14.3f %13.3f %11s %11s %10.1f\n", run.method.c_str(), run.keys.size(),
              format_eq7(run.eq7.eq7).c_str(), run.position.mean_cm(), run.position.max_cm(),
              ratio_text(entry["ratio_to_optimal"]).c_str(), ratio_text(entry["position_ratio_to_optimal"]).c_str(),
              run.time_ms);
}

void print_header() {
  std::printf("  %-10s %6s %10s %14s %13s %11s %11s %10s\n", "method", "keys", "E (Eq. 7)", "pos mean (cm)",
              "pos max (cm)", "sq/optimal", "pos sq/opt", "time (ms)");
}

#ifdef KEYSCOPE_HAS_VIEWER
// The key counts of the plot: 12 from 2% to 10% of the frames, and the table's counts.
std::vector<int> sweep_counts(int frames, const std::vector<CountBlock>& blocks) {
  std::vector<int> counts;
  for (int i = 0; i < 12; ++i)
    counts.push_back(clamp_count(static_cast<int>(std::lround(frames * (0.02 + 0.08 * i / 11.0))), frames));
  for (const CountBlock& block : blocks) counts.push_back(block.key_count);
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  return counts;
}

// Every count-honouring method at each count not yet in `runs`, on every core (each (count,
// method) pair is one job writing its own slot, so the result does not depend on the timing).
void run_counts_parallel(const analysis::LoadedClip& clip, const analysis::Request& request, const std::vector<int>& counts,
                         std::map<int, std::vector<analysis::Run>>& runs) {
  std::vector<std::string> methods;
  for (const extract::KeyMethod& method : extract::key_methods())
    if (method.honours_key_count) methods.emplace_back(method.name);
  struct Job {
    int count;
    std::size_t method;
  };
  std::vector<Job> jobs;
  for (int count : counts)
    if (runs.find(count) == runs.end()) {
      runs[count].resize(methods.size());
      for (std::size_t m = 0; m < methods.size(); ++m) jobs.push_back({count, m});
    }
  std::vector<std::exception_ptr> failures(jobs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        runs.at(jobs[j].count)[jobs[j].method] = run_at(clip, request, methods[jobs[j].method], jobs[j].count);
      } catch (...) {
        failures[j] = std::current_exception();
      }
    }
  };
  const unsigned threads = std::max(1u, std::min(std::thread::hardware_concurrency(), static_cast<unsigned>(jobs.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

// Three charts against the key count: E (Eq. 7), the mean joint position error (cm, log), the
// squared error over the optimum's (log). The optimum first (drawn darkest), ISODATA as a point.
void write_plot(const analysis::LoadedClip& clip, const std::map<int, std::vector<analysis::Run>>& runs,
                const analysis::Run& isodata, double isodata_floor, const std::string& path, int width, int height) {
  const std::vector<analysis::Run>& any = runs.begin()->second;
  std::vector<std::size_t> order;
  for (std::size_t m = 0; m < any.size(); ++m)
    if (any[m].method == "optimal") order.insert(order.begin(), m);
    else order.push_back(m);
  const std::string frames = std::to_string(clip.frame_count());
  const std::string x_label = "key-frames (of " + frames + " frames)";
  plot::Chart eq7{clip.skeleton.source_name.empty() ? "E (Eq. 7)" : std::filesystem::path(clip.skeleton.source_name).filename().string() + ": E (Eq. 7)",
                  x_label, "log10 of the mean squared rotation error (deg^2)", false, true, {}};
  plot::Chart position{"Mean joint position error", x_label, "cm, log scale", true, false, {}};
  plot::Chart ratio{"Squared error over the optimum's", x_label, "ratio, log scale (optimal = 1)", true, false, {}};
  for (std::size_t m : order) {
    plot::Series e{any[m].method, {}, {}}, p = e, r = e;
    for (const auto& [count, at] : runs) {
      const analysis::Run* optimal = nullptr;
      for (const analysis::Run& run : at)
        if (run.method == "optimal") optimal = &run;
      const analysis::Run& run = at[m];
      const double x = static_cast<double>(run.keys.size());
      e.x.push_back(x), p.x.push_back(x), r.x.push_back(x);
      e.y.push_back(run.eq7.eq7);
      p.y.push_back(run.position.mean_cm());
      r.y.push_back(optimal != nullptr && optimal->eq7.sum_squared > 0 ? run.eq7.sum_squared / optimal->eq7.sum_squared : 1.0);
    }
    eq7.series.push_back(e), position.series.push_back(p), ratio.series.push_back(r);
  }
  const double x = static_cast<double>(isodata.keys.size());
  const std::string name = "isodata (its own count)";
  eq7.series.push_back({name, {x}, {isodata.eq7.eq7}});
  position.series.push_back({name, {x}, {isodata.position.mean_cm()}});
  ratio.series.push_back({name, {x}, {isodata_floor > 0 ? isodata.eq7.sum_squared / isodata_floor : 1.0}});
  try {
    render::write_png(path, plot::draw_charts({eq7, position, ratio}, width, height));
  } catch (const std::exception& error) {
    std::cerr << "error: --plot " << path << ": " << error.what() << '\n';
    throw Exit{1};
  }
}
#endif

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
                  "position_channels, settings, counts: [{label, key_count, optimal_sum_squared, methods: [{method, keys, key_count, "
                  "compression, time_ms, error (as extract --json), ratio_to_optimal, position_chord_sum_squared, "
                  "position_ratio_to_optimal}], optimal_position_sum_squared, optimal_position_keys}], isodata: {the same "
                  "fields, optimal_sum_squared and optimal_position_sum_squared at its count}}");
  sub->add_option("--plot", command->plot,
                  "also draw PNG: E (Eq. 7), mean position error and squared error over the optimum's against the key "
                  "count (12 counts from 2% to 10% of the frames and the table's), every method a curve, ISODATA a "
                  "point; drawn offscreen (OSMesa), written atomically");
  CLI::Option* plot_size = sub->add_option("--plot-size", command->plot_size, "WIDTHxHEIGHT of the --plot picture (each 200..8192)")
                               ->default_str("1500x520");
#ifdef KEYSCOPE_HAS_VIEWER
  plot_size->check([](const std::string& text) {
    int width = 0, height = 0;
    return plot::parse_size(text, width, height, 200) ? std::string()
                                                      : "expected WIDTHxHEIGHT with each in 200..8192, found \"" + text + "\"";
  });
#else
  (void)plot_size;
#endif
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    int plot_width = 0, plot_height = 0;
    if (!command->plot.empty()) {
#ifdef KEYSCOPE_HAS_VIEWER
      if (!plot::parse_size(command->plot_size, plot_width, plot_height, 200)) {
        std::cerr << "error: --plot-size: expected WIDTHxHEIGHT with each in 200..8192, found \"" << command->plot_size
                  << "\"\n";
        throw Exit{2};
      }
#else
      std::cerr << "error: --plot: this keyscope was built without the renderer (KEYSCOPE_BUILD_VIEWER=OFF)\n";
      throw Exit{2};
#endif
    }
    const std::shared_ptr<const analysis::LoadedClip> loaded = read_clip(command->path, command->motion);
    const analysis::LoadedClip& clip = *loaded;
    const analysis::Request request = request_from(command->options, clip);
    const int frames = clip.frame_count();

    const extract::ChordCost position_chord(clip.positions);
    std::vector<CountBlock> blocks = counts_for(frames, command->keys);
    for (CountBlock& block : blocks) {
      for (const extract::KeyMethod& method : extract::key_methods())
        if (method.honours_key_count) block.runs.push_back(run_at(clip, request, std::string(method.name), block.key_count));
      block.optimal_sum_squared = optimal_run(block).eq7.sum_squared;
      const extract::OptimalResult positions = extract::optimal_keys(position_chord, block.key_count, {.pinned = request.pinned});
      block.optimal_position_sum_squared = positions.cost;
      block.optimal_position_keys = positions.keys;
    }
    // ISODATA finds its own count; the optima at that count are its floors.
    const analysis::Run isodata = run_at(clip, request, "isodata", 0);
    const int isodata_count = static_cast<int>(isodata.keys.size());
    double isodata_floor = 0.0;
    double isodata_position_floor = 0.0;
    const auto same_count = std::find_if(blocks.begin(), blocks.end(), [&](const CountBlock& b) { return b.key_count == isodata_count; });
    if (same_count != blocks.end()) {
      isodata_floor = same_count->optimal_sum_squared;
      isodata_position_floor = same_count->optimal_position_sum_squared;
    } else {
      isodata_floor = run_at(clip, request, "optimal", isodata_count).eq7.sum_squared;
      isodata_position_floor = extract::optimal_keys(position_chord, isodata_count, {.pinned = request.pinned}).cost;
    }

    nlohmann::json json;
    json["file"] = clip.skeleton.source_name;
    json["frames"] = frames;
    json["frame_time"] = clip.motion.frame_time;
    json["interpolation"] = std::string(extract::to_string(request.interpolation));
    json["position_channels"] = std::string(motion::to_string(clip.skeleton.position_channels));
    json["settings"] = analysis::to_json(clip, isodata)["settings"];
    json["counts"] = nlohmann::json::array();
    for (const CountBlock& block : blocks) {
      nlohmann::json entry{{"label", block.label},
                           {"key_count", block.key_count},
                           {"optimal_sum_squared", block.optimal_sum_squared},
                           {"optimal_position_sum_squared", block.optimal_position_sum_squared},
                           {"optimal_position_keys", block.optimal_position_keys},
                           {"methods", nlohmann::json::array()}};
      for (const analysis::Run& run : block.runs)
        entry["methods"].push_back(method_json(clip, run, block.optimal_sum_squared, position_chord,
                                               block.optimal_position_sum_squared));
      json["counts"].push_back(entry);
    }
    json["isodata"] = method_json(clip, isodata, isodata_floor, position_chord, isodata_position_floor);
    json["isodata"]["optimal_sum_squared"] = isodata_floor;
    json["isodata"]["optimal_position_sum_squared"] = isodata_position_floor;
#ifdef KEYSCOPE_HAS_VIEWER
    if (!command->plot.empty()) {
      std::map<int, std::vector<analysis::Run>> runs;
      for (const CountBlock& block : blocks) runs[block.key_count] = block.runs;
      run_counts_parallel(clip, request, sweep_counts(frames, blocks), runs);
      write_plot(clip, runs, isodata, isodata_floor, command->plot, plot_width, plot_height);
    }
#endif
    if (command->json == "-") {
      write_json("-", json);
      return;
    }

    std::printf("%s: %d frames, %s reconstruction\n", clip.skeleton.source_name.c_str(), frames,
                std::string(extract::to_string(request.interpolation)).c_str());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const CountBlock& block = blocks[b];
      std::printf("\n%d key-frames (%s)\n", block.key_count, block.label.c_str());
      print_header();
      for (std::size_t m = 0; m < block.runs.size(); ++m) print_row(block.runs[m], json["counts"][b]["methods"][m]);
    }
    std::printf("\n%d key-frames (the count ISODATA finds)\n", isodata_count);
    print_header();
    print_row(isodata, json["isodata"]);
    std::printf("\n  E: Eq. 7 over the rotation channels (log10 of the mean squared degrees per frame); position error of\n"
                "  every joint and end site by forward kinematics; sq/optimal: the squared error (the sum inside Eq. 7)\n"
                "  over the exact optimum's at the same count; pos sq/opt: the squared error of the world joint positions\n"
                "  interpolated linearly between the keys over its exact optimum's (the optimum's second objective);\n"
                "  time: the key selection alone\n");
    if (!command->json.empty()) write_json(command->json, json);
    if (!command->plot.empty())
      std::printf("  plot: %s (%dx%d)\n", std::filesystem::absolute(command->plot).string().c_str(), plot_width, plot_height);
  });
}

}  // namespace keyscope::cli
