// `keyscope extract`, `compare` and `table` end to end: the built executable on the CMU clips,
// exit codes, and the JSON fields docs/cli.md names.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

using keyscope::test::cmu;
using keyscope::test::CliRun;

// Runs the keyscope binary with `args` (stderr dropped unless asked), capturing stdout.
CliRun keyscope(const std::string& args, bool merge_stderr = false) {
  return keyscope::test::run_keyscope(args, merge_stderr);
}

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() / ("keyscope_cli_extract_" + name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(CliExtract, JsonHasEveryNamedField) {
  const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " --json -");
  ASSERT_EQ(run.code, 0);
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["frames"], 2752);
  EXPECT_NEAR(json["frame_time"].get<double>(), 1.0 / 120.0, 1e-6);
  EXPECT_EQ(json["method"], "isodata");
  const auto keys = json["keys"].get<std::vector<int>>();
  ASSERT_GE(keys.size(), 2u);
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), 2751);
  EXPECT_EQ(json["clusters"].size(), 2752u);
  EXPECT_GT(json["threshold"]["T"].get<int>(), 1);
  EXPECT_GT(json["threshold"]["D_T"].get<double>(), 0.0);
  EXPECT_EQ(json["threshold"]["curve"].size(), 2749u);  // T-pose frame skipped: 2750 Dif values
  EXPECT_TRUE(json["error"]["eq7"].is_number());
  EXPECT_GT(json["error"]["position_max"].get<double>(), json["error"]["position_mean"].get<double>());
  EXPECT_GE(json["time_ms"].get<double>(), 0.0);
}

// `--threads`: the run's threads change no number. ISODATA, the optimum under the linear and the
// cubic reconstruction (its segment costs and check run on the threads), with a pin, on one
// thread and on three, give the same JSON but the time; a negative count is refused (exit 2).
TEST(CliExtract, TheThreadCountChangesNoNumber) {
  for (const std::string method : {"", " --method optimal", " --method optimal --interp cubic --pin 500"}) {
    std::string outputs[2];
    for (int t = 0; t < 2; ++t) {
      const CliRun run = keyscope("extract " + cmu("01_01.bvh") + method + " --json - --threads " + (t == 0 ? "1" : "3"));
      ASSERT_EQ(run.code, 0) << method;
      nlohmann::json json = nlohmann::json::parse(run.out);
      json.erase("time_ms");
      outputs[t] = json.dump();
    }
    EXPECT_EQ(outputs[0], outputs[1]) << method;
  }
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --threads -2").code, 2);
}

TEST(CliExtract, BaselinesTakeIsodatasCountOrTheGivenOne) {
  const auto isodata = nlohmann::json::parse(keyscope("extract " + cmu("Boxing_Toes.bvh") + " --json -").out);
  const CliRun uniform = keyscope("extract " + cmu("Boxing_Toes.bvh") + " --method uniform --json -");
  ASSERT_EQ(uniform.code, 0);
  EXPECT_EQ(nlohmann::json::parse(uniform.out)["keys"].size(), isodata["keys"].size());
  const CliRun saliency = keyscope("extract " + cmu("Boxing_Toes.bvh") + " --method saliency --keys 40 --interp slerp --json -");
  ASSERT_EQ(saliency.code, 0);
  const auto json = nlohmann::json::parse(saliency.out);
  EXPECT_EQ(json["keys"].size(), 40u);
  EXPECT_TRUE(json["clusters"].is_null());
  EXPECT_EQ(json["interpolation"], "slerp");
}

TEST(CliExtract, SummaryAndJsonFile) {
  const auto path = std::filesystem::temp_directory_path() / "keyscope_cli_extract_out.json";
  std::filesystem::remove(path);
  const CliRun run = keyscope("extract " + cmu("01_03.bvh") + " --json " + path.string());
  ASSERT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("key-frames"), std::string::npos);
  EXPECT_NE(run.out.find("D_T"), std::string::npos);
  EXPECT_NE(run.out.find("E (Eq. 7)"), std::string::npos);
  std::ifstream in(path);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["frames"], 4511);
}

TEST(CliExtract, BadInputAndBadOptionsExitTwo) {
  EXPECT_EQ(keyscope("extract /nonexistent/clip.bvh").code, 2);
  const auto broken = temp_file("broken.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n");
  const CliRun bad = keyscope("extract " + broken.string(), true);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find(broken.string() + ":4:"), std::string::npos) << bad.out;
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --method nope").code, 2);
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --keys -3").code, 2);
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --interp bezier").code, 2);
  EXPECT_EQ(keyscope("extract").code, 2);
  EXPECT_EQ(keyscope("compare " + cmu("01_01.bvh") + " --dispersion nope").code, 2);
  EXPECT_EQ(keyscope("table").code, 2);
}

TEST(CliExtract, BadOptionPrintsOneLineAndExits2) {
  const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " --no-such-flag", true);
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.out, "keyscope extract: unknown option or extra argument: --no-such-flag "
                     "(keyscope extract --help lists the options)\n");  // what was wrong, where to read on
}

// A first word that is no command and no file: one line that names the commands, exit 2.
TEST(CliExtract, AnUnknownCommandPrintsOneLineNamingTheCommands) {
  const CliRun run = keyscope("nosuch", true);
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  EXPECT_EQ(run.out.rfind("keyscope: \"nosuch\" is neither a command nor a file (commands: ", 0), 0u) << run.out;
  for (const char* command : {"extract", "compare", "batch", "reduce", "export", "view"})
    EXPECT_NE(run.out.find(command), std::string::npos) << command;
}

TEST(CliExtract, WeightsFile) {
  const auto good = temp_file("good.weights", "# joint weight\nHips 4\nLeftUpLeg 0.5\n\n");
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --weights " + good.string()).code, 0);
  const auto bad = temp_file("bad.weights", "Hips 1\nNoSuchJoint 2\n");
  const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " --weights " + bad.string(), true);
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.out.find(bad.string() + ":2:"), std::string::npos) << run.out;
  const auto junk = temp_file("junk.weights", "Hips heavy\n");
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --weights " + junk.string()).code, 2);
}

// --distance euler|rotation (Eq. 1's per-joint term): in the JSON settings, another Dif, the
// library's keys; a bad word exits 2; compare and table take it too.
TEST(CliExtract, DistanceOption) {
  const auto run_json = [](const std::string& args) {
    const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " " + args + " --json -");
    EXPECT_EQ(run.code, 0) << args;
    return run.code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json{};
  };
  const auto euler = run_json("");
  EXPECT_EQ(euler["settings"]["distance"], "euler");
  EXPECT_EQ(run_json("--distance euler")["keys"], euler["keys"]);
  const auto rotation = run_json("--distance rotation");
  EXPECT_EQ(rotation["settings"]["distance"], "rotation");
  EXPECT_NE(rotation["dif"], euler["dif"]);
  EXPECT_EQ(rotation["settings"]["angles"], "wrapped");
  EXPECT_EQ(keyscope("extract " + cmu("01_01.bvh") + " --distance quaternion").code, 2);
  const CliRun help = keyscope("extract --help");
  EXPECT_NE(help.out.find("--distance"), std::string::npos) << help.out;
  EXPECT_EQ(keyscope("table " + cmu("01_01.bvh") + " --distance rotation --json -").code, 0);
}

TEST(CliExtract, PoseWindowOption) {
  const auto run_json = [](const std::string& args) {
    const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " " + args + " --json -");
    EXPECT_EQ(run.code, 0) << args;
    return run.code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json{};
  };
  const auto pose_default = run_json("--clusters pose");
  EXPECT_EQ(pose_default["settings"]["pose_window_seconds"], 0.5);
  const auto pose_half = run_json("--clusters pose --pose-window 0.5");
  EXPECT_EQ(pose_half["keys"], pose_default["keys"]);
  // Every cluster a candidate (classic ISODATA): another clustering of 01_01 (E 2.853 against 2.719).
  const auto pose_all = run_json("--clusters pose --pose-window inf");
  EXPECT_TRUE(pose_all["settings"]["pose_window_seconds"].is_null());
  EXPECT_NE(pose_all["clusters"], pose_default["clusters"]);
  EXPECT_GT(pose_all["error"]["eq7"].get<double>(), pose_default["error"]["eq7"].get<double>());
  // A window as long as the clip (2752 frames at 120 Hz = 22.93 s) is the same as inf.
  EXPECT_EQ(run_json("--clusters pose --pose-window 23")["clusters"], pose_all["clusters"]);
  // Runs of frames do not look at the window.
  EXPECT_EQ(run_json("--pose-window 0.01")["clusters"], run_json("")["clusters"]);
  // table shares the option.
  const CliRun table = keyscope("table " + cmu("01_01.bvh") + " --clusters pose --pose-window inf --json -");
  ASSERT_EQ(table.code, 0);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(table.out)[0]["eq7"].get<double>(), pose_all["error"]["eq7"].get<double>());
  // Bad windows, numbers or not: what the option takes, exit 2.
  for (const char* bad : {"0", "-1", "nan", "wide"}) {
    const CliRun run = keyscope("extract " + cmu("01_01.bvh") + " --clusters pose --pose-window " + bad, true);
    EXPECT_EQ(run.code, 2) << bad;
    EXPECT_NE(run.out.find("--pose-window: expected a number of seconds greater than 0, or inf"), std::string::npos)
        << run.out;
  }
  const CliRun help = keyscope("extract --help");
  EXPECT_NE(help.out.find("--pose-window SECONDS"), std::string::npos) << help.out;
}

TEST(CliTable, OneRowPerFile) {
  const CliRun run = keyscope("table " + cmu("01_01.bvh") + " " + cmu("01_03.bvh") + " " + cmu("Boxing_Toes.bvh"));
  ASSERT_EQ(run.code, 0);
  for (const char* frames : {" 2752 ", " 4511 ", " 3069 "}) EXPECT_NE(run.out.find(frames), std::string::npos) << frames;
  EXPECT_NE(run.out.find("Compression"), std::string::npos);
  const auto json = nlohmann::json::parse(keyscope("table " + cmu("01_01.bvh") + " --json -").out);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["frames"], 2752);
}

}  // namespace
