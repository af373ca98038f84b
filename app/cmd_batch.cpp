// `keyscope batch DIR|FILES... [--method M] [--keys N | --max-error TOL] [--out DIR] [--force]
// [--jobs N]`: key-frames of many clips on every core, with extract's defaults (ISODATA; a
// fixed-count method at ISODATA's count). One JSON per clip (what `extract --json` writes),
// summary.csv and total.json in the output folder, the total printed at the end (the real-data
// sweep: T, rules or band, glitches, wraps, flips, errors); a progress bar on a terminal; clips
// whose JSON exists already (made with the same --position-channels) are skipped unless --force
// (so an interrupted batch resumes); a clip that fails is reported and the rest carry on (exit
// code 1 at the end).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "analysis/run.hpp"
#include "analysis/run_json.hpp"
#include "extract_support.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "methods_support.hpp"

namespace keyscope::cli {
namespace {

namespace fs = std::filesystem;

struct BatchCommand {
  std::vector<std::string> inputs;
  std::string out = "keyscope-batch";
  bool force = false;
  int jobs = 0;
  std::string progress = "auto";  // auto: a bar when stderr is a terminal; always; never
  KeyChoice choice;
  MotionOptions motion;
  ExtractOptions options;
};

struct Job {
  fs::path input;
  fs::path json;
  // Filled by the worker:
  std::string status;  // done | skipped | failed
  std::string message;
  nlohmann::json summary;  // frames, key_count, eq7, position_mean_cm, position_max_cm, time_ms
};

bool is_bvh(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bvh";
}

// Every input file in a stable order: a folder gives its .bvh files (recursively, sorted by
// path); a file is taken as given. Output names are the file stems, made unique with -2, -3...
std::vector<Job> collect(const BatchCommand& command) {
  std::vector<fs::path> files;
  for (const std::string& input : command.inputs) {
    std::error_code error;
    if (fs::is_directory(input, error)) {
      std::vector<fs::path> found;
      for (const auto& entry : fs::recursive_directory_iterator(input, fs::directory_options::skip_permission_denied, error))
        if (entry.is_regular_file(error) && is_bvh(entry.path())) found.push_back(entry.path());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(input, error)) {
      files.emplace_back(input);
    } else {
      std::cerr << "error: " << input << ": no such file or folder\n";
      throw Exit{2};
    }
  }
  std::map<std::string, int> used;
  std::vector<Job> jobs;
  for (const fs::path& file : files) {
    std::string name = file.stem().string();
    const int seen = ++used[name];
    if (seen > 1) name += "-" + std::to_string(seen);
    jobs.push_back({file, fs::path(command.out) / (name + ".json"), "", "", {}});
  }
  return jobs;
}

// What summary.csv and the total take of a clip's JSON (a run of `extract --json`): the figures of
// the real-data sweep (Eq. 2's T and where the count came from, the glitches, wraps and flips,
// the errors). ISODATA's fields are null for the other methods.
nlohmann::json summary_of(const nlohmann::json& run) {
  const nlohmann::json& error = run.at("error");
  const nlohmann::json& angles = run.at("continuous_angles");
  const bool isodata = run.at("threshold").is_object();
  return {{"frames", run.at("frames")},
          {"key_count", run.at("key_count")},
          {"eq7", error.at("eq7")},
          {"position_mean_cm", error.at("position_mean_cm")},
          {"position_max_cm", error.at("position_max_cm")},
          {"time_ms", run.at("time_ms")},
          {"method", run.at("method")},
          {"T", isodata ? run.at("threshold").at("T") : nlohmann::json(nullptr)},
          {"count_source", isodata ? run.at("count_source") : nlohmann::json(nullptr)},
          {"glitches", run.at("glitches").size()},
          {"wraps", angles.at("wraps_removed")},
          {"flips", angles.at("flips_removed")}};
}

void run_job(const BatchCommand& command, Job& job) {
  std::error_code exists_error;
  if (!command.force && fs::exists(job.json, exists_error)) {
    // Done by an earlier run: keep it, and take its figures for the summary.
    try {
      std::ifstream in(job.json);
      const nlohmann::json done = nlohmann::json::parse(in);
      // Positions measured under the other reading of the position channels (or before the
      // JSON said which: the add reading then) are not this run's: do it again.
      if (done.value("position_channels", std::string()) == command.motion.position_channels) {
        job.summary = summary_of(done);
        job.status = "skipped";
        return;
      }
    } catch (const std::exception&) {
      // Unreadable (an older format, or damaged): do it again.
    }
  }
  try {
    const std::shared_ptr<const analysis::LoadedClip> clip = analysis::read_clip(job.input, reading_of(command.motion));
    analysis::Request request = request_from(command.options, *clip);
    apply_choice(request, command.choice);
    const analysis::Run run = analysis::run(*clip, request);
    nlohmann::json json = analysis::to_json(*clip, run);
    if (!command.choice.max_error.empty()) json["max_error"] = command.choice.max_error;
    io::write_file_atomic(job.json, json.dump(2) + "\n");
    job.summary = summary_of(json);
    job.status = "done";
  } catch (const std::exception& error) {
    job.status = "failed";
    job.message = error.what();
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_number(const nlohmann::json& value) {
  if (value.is_null()) return "";
  std::ostringstream out;
  out << value.get<double>();
  return out.str();
}

std::string csv_text(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return csv_field(value.get<std::string>());
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  return csv_number(value);
}

// The columns of summary.csv after file, json and status: summary_of's fields and their headers.
struct SummaryColumn {
  const char* field;
  const char* header;
};
constexpr SummaryColumn kSummaryColumns[] = {
    {"method", "method"}, {"frames", "frames"}, {"key_count", "keys"}, {"eq7", "eq7"},
    {"position_mean_cm", "position_mean_cm"}, {"position_max_cm", "position_max_cm"}, {"time_ms", "time_ms"},
    {"T", "T"}, {"count_source", "count_source"}, {"glitches", "glitches"}, {"wraps", "wraps"}, {"flips", "flips"}};

std::string summary_csv(const std::vector<Job>& jobs) {
  std::string csv = "file,json,status";
  for (const SummaryColumn& column : kSummaryColumns) {
    csv += ',';
    csv += column.header;
  }
  csv += ",message\n";
  for (const Job& job : jobs) {
    const nlohmann::json& s = job.summary;
    csv += csv_field(job.input.string()) + "," + csv_field(job.json.filename().string()) + "," + job.status;
    for (const SummaryColumn& column : kSummaryColumns) {
      csv += ',';
      if (s.is_object() && s.contains(column.field)) csv += csv_text(s.at(column.field));
    }
    csv += "," + csv_field(job.message) + "\n";
  }
  return csv;
}

// The sweep's total over the clips done or skipped: clips, frames, the glitches, wraps and flips
// removed, how many counts came from the band step, the lowest T, and the frame-weighted mean of
// Eq. 7 and of the mean position error.
nlohmann::json total_of(const std::vector<Job>& jobs) {
  long long clips = 0, frames = 0, glitches = 0, wraps = 0, flips = 0, band = 0;
  double eq7_weighted = 0.0, position_weighted = 0.0;
  long long eq7_frames = 0;
  nlohmann::json lowest_T = nullptr;
  for (const Job& job : jobs) {
    const nlohmann::json& s = job.summary;
    if (!s.is_object()) continue;
    const long long n = s.at("frames").get<long long>();
    ++clips;
    frames += n;
    glitches += s.at("glitches").get<long long>();
    wraps += s.at("wraps").get<long long>();
    flips += s.at("flips").get<long long>();
    if (s.at("count_source") == "band") ++band;
    if (s.at("T").is_number() && (lowest_T.is_null() || s.at("T").get<int>() < lowest_T.get<int>())) lowest_T = s.at("T");
    if (s.at("eq7").is_number()) {
      eq7_weighted += s.at("eq7").get<double>() * static_cast<double>(n);
      eq7_frames += n;
    }
    position_weighted += s.at("position_mean_cm").get<double>() * static_cast<double>(n);
  }
  return {{"clips", clips},
          {"frames", frames},
          {"glitches", glitches},
          {"wraps", wraps},
          {"flips", flips},
          {"counts_from_band", band},
          {"lowest_T", lowest_T},
          {"eq7_mean", eq7_frames > 0 ? nlohmann::json(eq7_weighted / static_cast<double>(eq7_frames)) : nlohmann::json(nullptr)},
          {"position_mean_cm", frames > 0 ? nlohmann::json(position_weighted / static_cast<double>(frames)) : nlohmann::json(nullptr)}};
}

}  // namespace

void register_batch(CLI::App& app) {
  auto command = std::make_shared<BatchCommand>();
  CLI::App* sub = app.add_subcommand(
      "batch",
      "Key-frames of many clips on every core, with the defaults of `extract`: one JSON each (as extract --json), "
      "summary.csv (per clip: method, frames, keys, Eq. 7, position errors, time, Eq. 2's T, count_source rules|band, "
      "glitches, wraps, flips) and total.json; the total is printed at the end; done clips skipped");
  sub->add_option("INPUTS", command->inputs, "BVH files, or folders searched for *.bvh")->required();
  sub->add_option("--out", command->out, "output folder (created)")->default_str("keyscope-batch");
  sub->add_flag("--force", command->force,
                "redo clips whose JSON exists already (one made under another --position-channels is redone anyway)");
  sub->add_option("--jobs", command->jobs, "worker threads (default: every core)")->check(CLI::PositiveNumber);
  sub->add_option("--progress", command->progress,
                  "progress bar on stderr: auto (when stderr is a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->default_str("auto");
  add_key_choice_options(*sub, command->choice);
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  sub->callback([command] {
    std::vector<Job> jobs = collect(*command);
    std::error_code error;
    fs::create_directories(command->out, error);
    if (error || !fs::is_directory(command->out)) {
      std::cerr << "error: " << command->out << ": cannot create the output folder\n";
      throw Exit{1};
    }
    const int workers = std::max(1, std::min<int>(command->jobs > 0 ? command->jobs
                                                                    : static_cast<int>(std::thread::hardware_concurrency()),
                                                  static_cast<int>(jobs.size())));
    const bool terminal = command->progress == "always" ||
                          (command->progress == "auto" && isatty(fileno(stderr)) != 0);
    std::atomic<size_t> next{0};
    std::mutex report;
    size_t finished = 0;
    auto progress = [&](const Job& job) {
      std::lock_guard<std::mutex> lock(report);
      ++finished;
      if (job.status == "failed") {
        if (terminal) std::cerr << "\r\033[K";
        std::cerr << "failed: " << job.input.string() << ": " << job.message << "\n";
      }
      if (terminal) {
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(kWidth * finished / std::max<size_t>(1, jobs.size()));
        std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << finished << "/"
                  << jobs.size() << " " << job.input.filename().string() << "\033[K" << std::flush;
      }
    };
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        for (size_t index = next++; index < jobs.size(); index = next++) {
          run_job(*command, jobs[index]);
          progress(jobs[index]);
        }
      });
    for (std::thread& thread : pool) thread.join();
    if (terminal) std::cerr << "\r\033[K";

    const fs::path summary = fs::path(command->out) / "summary.csv";
    write_file_or_exit(summary.string(), summary_csv(jobs));
    const nlohmann::json total = total_of(jobs);
    write_file_or_exit((fs::path(command->out) / "total.json").string(), total.dump(1) + "\n");
    int done = 0, skipped = 0, failed = 0;
    for (const Job& job : jobs) (job.status == "done" ? done : job.status == "skipped" ? skipped : failed)++;
    std::cout << jobs.size() << " clips: " << done << " done, " << skipped << " skipped (already done), " << failed
              << " failed; " << summary.string() << "\n";
    const auto number = [](const nlohmann::json& value) {
      if (value.is_null()) return std::string("-");
      if (value.is_number_integer()) return value.dump();
      char text[32];
      std::snprintf(text, sizeof text, "%.3f", value.get<double>());
      return std::string(text);
    };
    std::cout << "total: " << total["clips"] << " clips, " << total["frames"] << " frames; " << total["glitches"]
              << " glitches, " << total["wraps"] << " wraps and " << total["flips"] << " flips removed; lowest T "
              << number(total["lowest_T"]) << ", " << total["counts_from_band"] << " counts from the band step; "
              << "Eq. 7 " << number(total["eq7_mean"]) << ", mean position error " << number(total["position_mean_cm"])
              << " cm (frame-weighted means)\n";
    if (failed > 0) throw Exit{1};
  });
}

}  // namespace keyscope::cli
