// `keyscope batch` and `keyscope reduce` end to end: the built executable on the CMU clips.
// Batch skips what is done, resumes after an interruption, survives a bad file; reduced and
// resampled clips read back with the project's reader and hold the original frames at the keys.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "analysis/clip_checks.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace fs = std::filesystem;

namespace {

using keyscope::test::cmu;
using keyscope::test::CliRun;

CliRun run_keyscope(const std::string& args) { return keyscope::test::run_keyscope(args, true); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("keyscope_cli_methods_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(CliBatch, SkipsDoneFilesResumesAndSurvivesABadFile) {
  const fs::path in = fresh_dir("batch_in");
  const fs::path out = fresh_dir("batch_out");
  fs::copy_file(cmu("01_01.bvh"), in / "walk.bvh");
  fs::copy_file(cmu("Boxing_Toes.bvh"), in / "box.bvh");
  std::ofstream(in / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n";

  CliRun first = run_keyscope("batch " + in.string() + " --out " + out.string() + " --method simplify --jobs 2");
  EXPECT_EQ(first.code, 1) << first.out;  // one clip failed
  EXPECT_NE(first.out.find("broken.bvh:4:"), std::string::npos) << first.out;  // file and line named
  ASSERT_TRUE(fs::exists(out / "walk.json"));
  ASSERT_TRUE(fs::exists(out / "box.json"));
  EXPECT_FALSE(fs::exists(out / "broken.json"));
  const nlohmann::json walk = read_json(out / "walk.json");
  EXPECT_EQ(walk["method"], "simplify");
  EXPECT_EQ(walk["frames"], 2752);
  // batch and extract share their defaults: a fixed-count method at the count ISODATA finds.
  const CliRun extract = run_keyscope("extract " + (in / "walk.bvh").string() + " --method simplify --json -");
  ASSERT_EQ(extract.code, 0);
  EXPECT_EQ(walk["key_count"], nlohmann::json::parse(extract.out)["key_count"]);
  EXPECT_EQ(walk["keys"], nlohmann::json::parse(extract.out)["keys"]);
  EXPECT_EQ(walk["key_count"], 113);
  EXPECT_EQ(walk["keys"].size(), walk["key_count"].get<size_t>());
  const std::string summary = read_text(out / "summary.csv");
  EXPECT_NE(summary.find("walk.json,done,simplify,2752,113,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("broken.json,failed,"), std::string::npos) << summary;

  // Interrupted after one clip: its JSON is gone, the rest is kept and skipped.
  fs::remove(out / "box.json");
  const auto walk_time = fs::last_write_time(out / "walk.json");
  CliRun second = run_keyscope("batch " + in.string() + " --out " + out.string() + " --method simplify");
  EXPECT_EQ(second.code, 1);
  EXPECT_NE(second.out.find("1 done, 1 skipped"), std::string::npos) << second.out;
  EXPECT_TRUE(fs::exists(out / "box.json"));
  EXPECT_EQ(fs::last_write_time(out / "walk.json"), walk_time);
  EXPECT_NE(read_text(out / "summary.csv").find("walk.json,skipped,simplify,2752,113,"), std::string::npos);

  // --force redoes them; the good files alone succeed.
  fs::remove(in / "broken.bvh");
  CliRun third = run_keyscope("batch " + in.string() + " --out " + out.string() + " --method uniform --keys 30 --force");
  EXPECT_EQ(third.code, 0) << third.out;
  EXPECT_NE(third.out.find("2 done, 0 skipped"), std::string::npos) << third.out;
  EXPECT_EQ(read_json(out / "walk.json")["key_count"], 30);
}

// A clip's JSON records the reading of its position channels; a batch under the other reading
// redoes it instead of skipping it (its position errors were measured on other positions), and so
// does a JSON without the field (made before it existed, under the add reading).
TEST(CliBatch, RedoesAClipDoneUnderTheOtherPositionChannelsReading) {
  const fs::path in = fresh_dir("batch_reading_in");
  const fs::path out = fresh_dir("batch_reading_out");
  fs::copy_file(cmu("01_01.bvh"), in / "walk.bvh");
  const std::string batch = "batch " + in.string() + " --out " + out.string() + " --method simplify";
  CliRun first = run_keyscope(batch);
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_EQ(read_json(out / "walk.json")["position_channels"], "replace");
  EXPECT_NE(run_keyscope(batch).out.find("0 done, 1 skipped"), std::string::npos);
  CliRun add = run_keyscope(batch + " --position-channels add");
  EXPECT_NE(add.out.find("1 done, 0 skipped"), std::string::npos) << add.out;
  EXPECT_EQ(read_json(out / "walk.json")["position_channels"], "add");
  nlohmann::json older = read_json(out / "walk.json");
  older.erase("position_channels");
  std::ofstream(out / "walk.json") << older.dump();
  EXPECT_NE(run_keyscope(batch + " --position-channels add").out.find("1 done, 0 skipped"), std::string::npos);
}

// The progress bar: drawn with --progress always (here into a pipe), left out with never, and
// with auto (the default) drawn only when stderr is a terminal.
namespace {

fs::path two_clip_folder(const std::string& name) {
  const fs::path in = fresh_dir(name);
  fs::copy_file(cmu("01_01.bvh"), in / "walk.bvh");
  fs::copy_file(cmu("Boxing_Toes.bvh"), in / "box.bvh");
  return in;
}

void expect_bar(const std::string& output) {
  EXPECT_NE(output.find("\r[###############...............] 1/2 "), std::string::npos) << output;
  EXPECT_NE(output.find("\r[" + std::string(30, '#') + "] 2/2 "), std::string::npos) << output;
  EXPECT_NE(output.find("2 done, 0 skipped"), std::string::npos) << output;
}

void expect_no_bar(const std::string& output) {
  EXPECT_EQ(output.find("\r"), std::string::npos) << output;
  EXPECT_EQ(output.find("] 1/2"), std::string::npos) << output;
  EXPECT_NE(output.find("2 done, 0 skipped"), std::string::npos) << output;
}

}  // namespace

TEST(CliBatch, ProgressBarAlwaysNeverAndAutoWhenPiped) {
  const fs::path in = two_clip_folder("progress_in");
  const fs::path out = fresh_dir("progress_out");
  const std::string batch = "batch " + in.string() + " --out " + out.string() + " --method uniform --jobs 1 --force";
  const CliRun always = run_keyscope(batch + " --progress always");
  EXPECT_EQ(always.code, 0) << always.out;
  expect_bar(always.out);
  const CliRun never = run_keyscope(batch + " --progress never");
  EXPECT_EQ(never.code, 0) << never.out;
  expect_no_bar(never.out);
  const CliRun piped = run_keyscope(batch);  // auto, and stderr is a pipe
  EXPECT_EQ(piped.code, 0) << piped.out;
  expect_no_bar(piped.out);
  EXPECT_EQ(run_keyscope(batch + " --progress sometimes").code, 2);
}

// auto on a real terminal: under `script` (util-linux, in Debian's essential bsdutils) the batch
// runs on a pseudo-terminal. A machine without pseudo-terminals (no devpts mounted, as in a bare
// chroot) cannot show this, and says so.
TEST(CliBatch, ProgressBarAutoOnATerminal) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) GTEST_SKIP() << "no pseudo-terminal on this machine (posix_openpt failed)";
  close(master);
  const fs::path in = two_clip_folder("progress_tty_in");
  const fs::path out = fresh_dir("progress_tty_out");
  const std::string batch = std::string(KEYSCOPE_BINARY_DIR) + "/app/keyscope batch " + in.string() + " --out " +
                            out.string() + " --method uniform --jobs 1";
  std::string terminal;
  FILE* pipe = popen(("script -qec '" + batch + "' /dev/null 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) terminal.append(buffer.data(), n);
  EXPECT_EQ(pclose(pipe), 0) << terminal;
  expect_bar(terminal);
}

TEST(CliExtract, ErrorBudgetMeetsItsTolerance) {
  for (const char* tolerance : {"2cm", "15mm"}) {
    const CliRun run = keyscope::test::run_keyscope("extract " + cmu("01_01.bvh") + " --max-error " + tolerance + " --json -", false);
    ASSERT_EQ(run.code, 0) << run.out;
    const nlohmann::json json = nlohmann::json::parse(run.out);
    EXPECT_EQ(json["method"], "budget");
    const auto keys = json["keys"].get<std::vector<int>>();
    ASSERT_GE(keys.size(), 2u);
    EXPECT_EQ(keys.front(), 0);
    EXPECT_EQ(keys.back(), 2751);
    EXPECT_LE(json["error"]["position_max_cm"].get<double>(), std::string(tolerance) == "2cm" ? 2.0 : 1.5) << tolerance;
  }
  const CliRun loose = keyscope::test::run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 4cm --json -", false);
  const CliRun tight = keyscope::test::run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 1cm --json -", false);
  ASSERT_EQ(loose.code, 0);
  ASSERT_EQ(tight.code, 0);
  EXPECT_LT(nlohmann::json::parse(loose.out)["key_count"].get<int>(), nlohmann::json::parse(tight.out)["key_count"].get<int>());
  const CliRun text = run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 3deg");
  EXPECT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("method budget"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("--max-error 3deg"), std::string::npos) << text.out;
  // A budget is instead of a method and count; a bad one is a usage error.
  EXPECT_EQ(run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 1cm --keys 30").code, 2);
  EXPECT_EQ(run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 1cm --method uniform").code, 2);
  EXPECT_EQ(run_keyscope("extract " + cmu("01_01.bvh") + " --max-error 1parsec").code, 2);
}

// The real-data sweep: per clip T, where the count came from, glitches, wraps, flips and the
// errors; the total in total.json and printed at the end. The default method is extract's.
TEST(CliBatch, SweepReportsThresholdCountSourceGlitchesWrapsFlipsAndATotal) {
  const fs::path in = fresh_dir("sweep_in");
  const fs::path out = fresh_dir("sweep_out");
  fs::copy_file(cmu("01_03.bvh"), in / "play.bvh");
  fs::copy_file(cmu("Boxing_Toes.bvh"), in / "box.bvh");
  const CliRun run = run_keyscope("batch " + in.string() + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  const CliRun info = run_keyscope("info " + (in / "play.bvh").string() + " --json");
  const nlohmann::json play_info = nlohmann::json::parse(info.out);
  const nlohmann::json play = read_json(out / "play.json");
  const CliRun extract = run_keyscope("extract " + (in / "play.bvh").string() + " --json -");
  EXPECT_EQ(play["keys"], nlohmann::json::parse(extract.out)["keys"]);  // extract's defaults: ISODATA
  EXPECT_EQ(play["method"], "isodata");
  const std::string summary = read_text(out / "summary.csv");
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "file,json,status,method,frames,keys,eq7,position_mean_cm,position_max_cm,time_ms,T,count_source,glitches,"
            "wraps,flips,message");
  // play.bvh's row: T, rules, and the glitches, wraps and flips info reports.
  const std::string row = summary.substr(summary.find("play.json"));
  const std::string expected_tail = "," + std::to_string(play["threshold"]["T"].get<int>()) + ",rules," +
                                    std::to_string(play_info["glitches"].size()) + "," +
                                    std::to_string(play_info["continuous_angles"]["wraps_removed"].get<long long>()) +
                                    "," + std::to_string(play_info["continuous_angles"]["flips_removed"].get<long long>()) +
                                    ",\n";
  EXPECT_NE(row.substr(0, row.find('\n') + 1).find(expected_tail), std::string::npos) << row << " vs " << expected_tail;
  EXPECT_GT(play_info["glitches"].size(), 0u);
  EXPECT_GT(play_info["continuous_angles"]["wraps_removed"].get<long long>(), 0);
  const nlohmann::json total = read_json(out / "total.json");
  const nlohmann::json box = read_json(out / "box.json");
  EXPECT_EQ(total["clips"], 2);
  EXPECT_EQ(total["frames"], play["frames"].get<int>() + box["frames"].get<int>());
  EXPECT_EQ(total["glitches"], play["glitches"].size() + box["glitches"].size());
  EXPECT_EQ(total["wraps"], play["continuous_angles"]["wraps_removed"].get<long long>() +
                                box["continuous_angles"]["wraps_removed"].get<long long>());
  EXPECT_EQ(total["counts_from_band"], 0);
  EXPECT_EQ(total["lowest_T"], std::min(play["threshold"]["T"].get<int>(), box["threshold"]["T"].get<int>()));
  EXPECT_NE(run.out.find("total: 2 clips"), std::string::npos) << run.out;
}

TEST(CliBatch, BadOptionsAndMissingInputsExitTwo) {
  EXPECT_EQ(run_keyscope("batch /no/such/folder --out /tmp/x").code, 2);
  EXPECT_EQ(run_keyscope("batch " + cmu("01_01.bvh") + " --method nonsense").code, 2);
  EXPECT_EQ(run_keyscope("batch " + cmu("01_01.bvh") + " --max-error 3parsecs").code, 2);
}

TEST(CliReduce, KeyFramesReadBackWithTheirFrameNumbers) {
  const fs::path dir = fresh_dir("reduce");
  const fs::path out = dir / "keys.bvh";
  CliRun run = run_keyscope("reduce " + cmu("01_03.bvh") + " --method optimal --keys 40 --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  const keyscope::motion::BvhReadResult original = keyscope::motion::read_bvh_file(cmu("01_03.bvh"));
  const keyscope::motion::BvhReadResult reduced = keyscope::motion::read_bvh_file(out);
  ASSERT_TRUE(original.ok() && reduced.ok());
  ASSERT_EQ(reduced.clip->frame_count, 40);
  // reduce writes the continuous angles (the Euler filter every command reads a clip with): the
  // filtered clip's numbers at the keys, the file's poses.
  keyscope::motion::Clip continuous = *original.clip;
  const keyscope::base::AngleContinuity filtered = keyscope::analysis::make_angles_continuous(continuous);
  EXPECT_GT(filtered.wraps + filtered.flips, 0);  // 01_03 has both: the comparison below is not the file's
  const nlohmann::json keys = read_json(dir / "keys.keys.json");
  ASSERT_EQ(keys["keys"].size(), 40u);
  EXPECT_EQ(keys["keys"].front(), 0);
  EXPECT_EQ(keys["keys"].back(), 4510);
  for (int k = 0; k < 40; ++k) {
    const int frame = keys["keys"][k].get<int>();
    for (int c = 0; c < original.clip->channel_count; ++c)
      EXPECT_NEAR(reduced.clip->value(k, c), continuous.value(frame, c), 1e-4) << k << " " << c;
    const std::vector<Eigen::Vector3d> file_pose = keyscope::motion::world_positions(*original.clip, frame);
    const std::vector<Eigen::Vector3d> written_pose = keyscope::motion::world_positions(*reduced.clip, k);
    for (std::size_t p = 0; p < file_pose.size(); ++p)
      EXPECT_LT((file_pose[p] - written_pose[p]).norm(), 1e-3) << k << " point " << p;
  }
}

TEST(CliReduce, ResampledClipIsFullRateAndExactAtTheKeys) {
  const fs::path dir = fresh_dir("resample");
  const fs::path out = dir / "full.bvh";
  CliRun run = run_keyscope("reduce " + cmu("01_01.bvh") + " --max-error 2cm --resample --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  const keyscope::motion::BvhReadResult original = keyscope::motion::read_bvh_file(cmu("01_01.bvh"));
  const keyscope::motion::BvhReadResult full = keyscope::motion::read_bvh_file(out);
  ASSERT_TRUE(original.ok() && full.ok());
  ASSERT_EQ(full.clip->frame_count, original.clip->frame_count);
  EXPECT_EQ(full.clip->channel_count, original.clip->channel_count);
  const nlohmann::json info = read_json(dir / "full.keys.json");
  EXPECT_EQ(info["method"], "budget");
  EXPECT_LE(info["error"]["position_max_cm"].get<double>(), 2.0);
  keyscope::motion::Clip continuous = *original.clip;  // reduce writes the continuous angles
  keyscope::analysis::make_angles_continuous(continuous);
  for (const auto& key : info["keys"]) {
    for (int c = 0; c < original.clip->channel_count; ++c)
      EXPECT_NEAR(full.clip->value(key.get<int>(), c), continuous.value(key.get<int>(), c), 1e-4);
    const std::vector<Eigen::Vector3d> file_pose = keyscope::motion::world_positions(*original.clip, key.get<int>());
    const std::vector<Eigen::Vector3d> written_pose = keyscope::motion::world_positions(*full.clip, key.get<int>());
    for (std::size_t p = 0; p < file_pose.size(); ++p) EXPECT_LT((file_pose[p] - written_pose[p]).norm(), 1e-3);
  }
}

// The clip KeyScope ships (assets/clips/fallback.bvh, made by assets/clips/make_fallback.py):
// every channel is piecewise linear with breakpoints at 0, 30, 75, 110, 160, 200, 239, so the
// exact optimum at 7 keys is those frames and reconstructs the clip (to the file's 6 decimals).
TEST(ShippedClip, TheOptimumFindsItsBreakpointsExactly) {
  const std::string clip = std::string(KEYSCOPE_SOURCE_DIR) + "/assets/clips/fallback.bvh";
  const CliRun run = keyscope::test::run_keyscope("extract " + clip + " --method optimal --keys 7 --json -", false);
  ASSERT_EQ(run.code, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["keys"], nlohmann::json({0, 30, 75, 110, 160, 200, 239}));
  EXPECT_LT(json["error"]["eq7"].get<double>(), -10.0);  // the rounding of 6 decimals, nothing more
  EXPECT_LT(json["error"]["position_max_cm"].get<double>(), 1e-3);
  // One key fewer cannot be exact.
  const CliRun fewer = keyscope::test::run_keyscope("extract " + clip + " --method optimal --keys 6 --json -", false);
  ASSERT_EQ(fewer.code, 0);
  EXPECT_GT(nlohmann::json::parse(fewer.out)["error"]["eq7"].get<double>(), 0.0);
}
